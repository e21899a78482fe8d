#pragma once

/**
 * @file
 * @brief A body model as the run of a scene sees it: its SurfaceOperator,
 * where its contact points are, how to read the centre and the diameter off
 * a surface field, and how to write its fields. One implementation for the
 * half-space grid (engine/halfspace/), one for finite-element bodies
 * (engine/fem/).
 */

#include <dualcontact/contact/constraint.h>
#include <dualcontact/contact/surface_state.h>
#include <dualcontact/engine/surface_operator.h>
#include <dualcontact/loading/rolling.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/summary.h>
#include <dualcontact/output/summary_schema.h>
#include <dualcontact/parameters/scene.h>

#include <deal.II/base/timer.h>

#include <mpi.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace dualcontact
{
  /**
   * @brief What a run reads off a body model once it has an answer: values
   * and profiles of its surface fields, its field files, its warnings and
   * its summary entries. The postprocessors reach it through
   * ContactEngine::output().
   */
  class EngineOutput
  {
  public:
    virtual ~EngineOutput() = default;

    /** @brief The value of a contact-point field at the stamp axis. */
    virtual double at_centre(const Vector<double> &field) const = 0;

    /** @brief Columns along the diameter x2 = 0, x1 increasing. */
    virtual Columns profile(const SurfaceState &state, const ContactConstraint &constraint) = 0;

    /**
     * @brief Columns along x2 at x1 = 0, x2 increasing (the paper's Fig. 5
     * line x1 = 0.5); empty where the engine has none.
     */
    virtual Columns cross_profile(const SurfaceState &, const ContactConstraint &) { return {}; }

    /**
     * @brief Field files for ParaView (rank 0 or all ranks, as the engine
     * needs): the final fields, or with a @p label (field_label_of_iteration(),
     * field_label_of_sweep_point()) those of that iterate or sweep point,
     * named after it. Returns the name, within @p directory, of the file ParaView
     * opens (the .vtu, or the .pvtu record of the pieces), for fields.pvd.
     * Field names are the same in both engines: pressure, initial_gap,
     * contact, displacement (a vector where all its components are known).
     */
    virtual std::string write_fields(const std::string &directory, const SurfaceState &state,
                                     const ContactConstraint &constraint,
                                     const std::string &label = "") = 0;

    /** @brief True when every rank writes its piece of the fields. */
    virtual bool fields_on_every_rank() const { return false; }

    /**
     * @brief A warning if the contact reaches the edge of the modelled
     * surface, where the answer is cut (empty if not, or if the engine
     * cannot tell).
     */
    virtual std::pair<std::string, std::string> edge_warning(const ContactSets &) const { return {}; }

    /** @brief Engine-specific entries of summary.json. */
    virtual void add_to_summary(Summary &summary) const = 0;

    /** @brief One line of timings for the screen. */
    virtual std::string timing_line() const = 0;
  };

  class ContactEngine
  {
  public:
    virtual ~ContactEngine() = default;

    /** @brief "half-space" or "fem". */
    virtual std::string name() const = 0;
    /** @brief One line for the screen: the discretisation. */
    virtual std::string describe() const = 0;

    virtual SurfaceOperator &body() = 0;

    /**
     * @brief The constraint c . u <= g at the contact points for the stamp at
     * approach @p depth; also hands the directions c to the body.
     */
    virtual ContactConstraint constraint_at(double depth) = 0;

    /** @brief Forces and areas of a symmetric part model times this are the whole body's. */
    virtual double symmetry_factor() const { return 1; }

    /** @brief True for a 2D (plane strain) body: areas are lengths. */
    virtual bool plane_strain() const { return false; }

    /** @brief Radius of curvature of the body's own contact surface (0: flat). */
    virtual double contact_surface_radius() const { return 0; }

    /**
     * @brief The points' positions and upstream neighbours for rolling along
     * -x1 (loading/rolling.h); only engines that roll provide it (the scene
     * checks refuse rolling elsewhere).
     */
    virtual RollingPath rolling_path() const
    {
      throw std::logic_error("the " + name() + " engine does not roll");
    }

    /** @brief What the postprocessors read of the body and write of its fields. */
    virtual EngineOutput &output() = 0;
  };

  /** @brief Everything an engine is made from. */
  struct EngineContext
  {
    const SceneParameters &scene;
    const std::string     &scene_file;
    const Stamp           &stamp;
    MPI_Comm               communicator;
    const EntryLocator    &locate;
    dealii::TimerOutput   &timer;
  };

  std::unique_ptr<ContactEngine> make_halfspace_engine(const EngineContext &context);
  /** @brief The keys each engine's EngineOutput::add_to_summary writes: its part of summary.json's schema. */
  std::vector<SummaryKey> halfspace_summary_keys();
  std::vector<SummaryKey> fem_summary_keys();
  std::unique_ptr<ContactEngine> make_fem_engine(const EngineContext &context);

  /** @brief The engine the scene's Body/Model asks for. */
  std::unique_ptr<ContactEngine> make_engine(const EngineContext &context);

  /** @brief Seconds spent so far in the timer section @p name (0 if never entered). */
  double section_seconds(const dealii::TimerOutput &timer, const std::string &name);
} // namespace dualcontact
