#pragma once

/**
 * @file
 * @brief What run_scene needs from a body model beyond its SurfaceOperator:
 * where its contact points are, how to read the centre and the diameter off
 * a surface field, and how to write its fields. One implementation for the
 * half-space grid, one for finite-element bodies.
 */

#include <dualcontact/contact_condition.h>
#include <dualcontact/contact_problem.h>
#include <dualcontact/output_files.h>
#include <dualcontact/parameters.h>
#include <dualcontact/stamp.h>

#include <mpi.h>

#include <memory>
#include <string>

namespace dualcontact
{
  /** @brief A body model driven by run_scene. */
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

    /** @brief The value of a contact-point field at the stamp axis. */
    virtual double at_centre(const Vector<double> &field) const = 0;

    /** @brief Columns along the diameter x2 = 0, x1 increasing. */
    virtual Columns profile(const SurfaceState &state, const ContactConstraint &constraint) = 0;

    /** @brief Field files for ParaView (rank 0 or all ranks, as the engine needs). */
    virtual void write_fields(const std::string &directory, const SurfaceState &state,
                              const ContactConstraint &constraint) = 0;

    /** @brief Engine-specific entries of summary.json. */
    virtual void add_to_summary(Summary &summary) const = 0;

    /** @brief One line of timings for the screen. */
    virtual std::string timing_line() const = 0;
  };

  std::unique_ptr<ContactEngine> make_halfspace_engine(const SceneParameters &scene,
                                                       const Stamp &stamp);

  std::unique_ptr<ContactEngine> make_fem_engine(const SceneParameters &scene,
                                                 const std::string &scene_file,
                                                 const Stamp &stamp, MPI_Comm communicator,
                                                 const EntryLocator &locate);
} // namespace dualcontact
