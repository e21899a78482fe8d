#pragma once

/**
 * @file
 * @brief A finite elastic body meshed with finite elements, as a
 * SurfaceOperator on the nodes of its candidate contact surface S_c.
 *
 * - stiffness (the dual iteration's step 2, (2.3)): the displacement
 *   component w_k = c_k . u(x_k) is prescribed at every contact node by an
 *   affine constraint, the tangential traction left zero; the consistent
 *   reaction forces r = K u at the node, turned into a pressure with the
 *   lumped surface mass A_k, give p_k = (c_k . r_k) / A_k.
 * - compliance (the primal iteration with an implicit Green's operator):
 *   nodal forces A_k p_k c_k, solve, read w_k = c_k . u(x_k); with
 *   friction all three components in the contact frame (c_k, t1, t2):
 *   forces A_k sum_j p_kj e_j, displacements e_j . u(x_k). The same
 *   matrix and AMG: the right-hand side alone carries the tangential load.
 * Both use the same lumped surface mass, so they are exact inverses of each
 * other. Which dofs are constrained never changes, only the values: each
 * system's matrix and preconditioner is built once and reused.
 * The stiffness maps the normal component (the dual form is frictionless),
 * the compliance one or three (max_components() = 3).
 */

#include <dualcontact/engine/fem/constraints.h>
#include <dualcontact/engine/fem/elastic_solver.h>
#include <dualcontact/engine/fem/field_output.h>
#include <dualcontact/engine/fem/halfspace_compliance.h>
#include <dualcontact/engine/fem/surface_cells.h>
#include <dualcontact/engine/fem/surface_mass.h>
#include <dualcontact/engine/surface_operator.h>

namespace dualcontact
{
  template <int dim>
  class FemSurfaceOperator : public SurfaceOperator
  {
  public:
    FemSurfaceOperator(const FiniteElementParameters &parameters, const MeshContext &context,
                       MPI_Comm communicator, double shear_modulus, double poisson_ratio,
                       dealii::TimerOutput &timer);

    const ContactSurface<dim> &surface() const { return contact_surface; }

    /** @brief Keep only the contact nodes @p keep (indices into the current list). */
    void restrict_contact_points(const std::vector<unsigned int> &keep, const std::vector<bool> &beyond_stamp);

    /** @brief The constraint directions c_k; the dual system is rebuilt if they change. */
    void set_directions(const std::vector<dealii::Tensor<1, 3>> &directions);

    unsigned int          n_points() const override { return contact_surface.size(); }
    unsigned int          max_components() const override { return 3; }
    void                  compliance(const SurfaceField &p, SurfaceField &w) override;
    void                  stiffness(const SurfaceField &w, SurfaceField &p) override;
    /**
     * @brief The active-set step as one elastic solve: the held nodes'
     * lines c_k . u = gap_k, the other nodes free of traction. Its system
     * keeps one matrix and one AMG for every set: the cells at the nodes
     * whose line changed are assembled again (ElasticSystem::change_constraints).
     */
    void solve_with_contact_set(const std::vector<bool> &held, const Vector<double> &gap,
                                SurfaceField &p, SurfaceField &w, double relative_tolerance) override;
    /**
     * @brief The half-space's compliance on the S_c nodes (HalfSpaceCompliance),
     * the dual's preconditioner; 3D bodies only (the plane-strain kernel is
     * a logarithm, not positive).
     */
    bool                  approximate_compliance(const SurfaceField &t, SurfaceField &u) override;
    /** @brief The preconditioner's fitted self-term factor (0 before it is made). */
    double green_self_factor() const { return self_factor; }
    const Vector<double> &point_areas() const override { return contact_surface.areas(); }
    Vector<double>        pointwise_pressure(const Vector<double> &nodal) const override;

    /** @brief Volume fields of the last solve, and @p fields and @p vectors on S_c, as @p stem.pvtu and its pieces. */
    void write_fields(const std::string &directory, const std::string &stem,
                      const ContactPointFields &fields, const ContactPointVectors &vectors) const;

    dealii::types::global_dof_index n_dofs() const { return space.dof_handler.n_dofs(); }
    const SolveStatistics          &statistics() const { return stats; }
    /** @brief "P1 tetrahedra", "Q2 hexahedra", ...: what the body is meshed with. */
    std::string element_name() const;

  private:
    const FiniteElementParameters            &parameters;
    const double                              shear_modulus, poisson_ratio;
    dealii::TimerOutput                      &timer;
    FemDiscretization<dim>                    space;
    BodyConstraints<dim>                      constraints;
    ContactSurface<dim>                       contact_surface;
    std::vector<dealii::Tensor<1, 3>>         directions;
    std::unique_ptr<SurfaceCells<dim>>        surface_cells;
    std::unique_ptr<SurfaceMass<dim>>         mass; ///< quadratic simplices only
    std::unique_ptr<HalfSpaceCompliance>      green; ///< made on first use, for these nodes
    double                                    self_factor = 0; ///< green's, as fitted (0: not made)
    std::unique_ptr<ElasticSystem<dim>>       dual, primal, held; ///< held: the contact-set solves'
    std::vector<bool>                         held_nodes; ///< the held system's set
    dealii::TrilinosWrappers::MPI::Vector     last_solution; ///< ghosted
    SolveStatistics                           stats;
    double                                    load_scale = 0; ///< the largest right-hand side solved

    /**
     * @brief Solve to @p relative_tolerance times the right-hand side, or
     * with 0 to the linear tolerance times the largest one so far.
     */
    void solve(ElasticSystem<dim> &system, const dealii::TrilinosWrappers::MPI::Vector &rhs,
               double relative_tolerance);
    /** @brief stiffness(), its solve to @p relative_tolerance (0: the run's, see solve()). */
    void prescribe_displacement(const SurfaceField &w, SurfaceField &p, double relative_tolerance);
    void make_green();
    /** @brief c_k . (K u)_k / A_k at every node, from the last solution's reactions. */
    Vector<double> normal_reactions() const;
    /** @brief The last solution's displacement at the nodes, @p n_components of the contact frame. */
    void surface_displacement(unsigned int n_components, SurfaceField &w) const;
  };
} // namespace dualcontact
