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
 *   nodal forces A_k p_k c_k, solve, read w_k = c_k . u(x_k).
 * Both use the same lumped surface mass, so they are exact inverses of each
 * other. Which dofs are constrained never changes, only the values: each
 * system's matrix and preconditioner is built once and reused, and each
 * solve starts from the previous solution.
 *
 * Surface vectors are replicated on every rank, numbered in one global order
 * (by the dof index of the node's first component).
 */

#include <dualcontact/fem_mesh.h>
#include <dualcontact/surface_operator.h>

#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <map>
#include <memory>

class Epetra_MultiVector;

namespace dualcontact
{
  using dealii::Tensor;

  /** @brief Counters and timers of the FEM engine (summary.json). */
  struct FemStatistics
  {
    double       setup_seconds = 0; ///< mesh, dofs, normals, areas
    double       assembly_seconds = 0; ///< matrices and preconditioners
    double       solve_seconds = 0; ///< all elastic solves of the iteration
    double       first_solve_seconds = 0; ///< the first solve, from zero: a cold solve
    unsigned int n_solves = 0;
    unsigned int linear_iterations = 0;
  };

  template <int dim>
  class FemBody : public SurfaceOperator
  {
  public:
    FemBody(const SceneParameters &scene, const std::string &scene_file,
            MPI_Comm communicator, const EntryLocator &locate);
    ~FemBody() override;

    /** @brief The contact nodes (as 3D points: in 2D (x1, 0, x2)) and outward normals. */
    const std::vector<dealii::Point<3>> &contact_points() const { return points; }
    const std::vector<Tensor<1, 3>>     &contact_normals() const { return normals; }

    /** @brief Keep only the contact nodes @p keep (indices into the current list). */
    void restrict_contact_points(const std::vector<unsigned int> &keep);

    /** @brief The constraint directions c_k; the dual system is rebuilt if they change. */
    void set_directions(const std::vector<Tensor<1, 3>> &directions);

    unsigned int          n_points() const override { return points.size(); }
    void                  compliance(const Vector<double> &p, Vector<double> &w) override;
    void                  stiffness(const Vector<double> &w, Vector<double> &p) override;
    const Vector<double> &point_areas() const override { return areas; }

    /** @brief Volume and surface fields of the last solve as pvtu. */
    void write_fields(const std::string &directory, const Vector<double> &pressure,
                      const Vector<double> &gap, const Vector<double> &contact) const;

    dealii::types::global_dof_index n_dofs() const { return dof_handler.n_dofs(); }
    const FemStatistics &statistics() const { return stats; }

  private:
    struct Node
    {
      std::array<dealii::types::global_dof_index, dim> dofs;
      unsigned int                                     component; ///< the one the constraint solves for
    };
    struct LinearSystem;

    MPI_Comm                                                  comm;
    const SceneParameters                                    &scene;
    std::unique_ptr<dealii::parallel::TriangulationBase<dim>> tria;
    dealii::FESystem<dim>                                     fe;
    dealii::MappingQ<dim>                                     mapping;
    dealii::DoFHandler<dim>                                   dof_handler;
    dealii::IndexSet                                          owned, relevant;
    dealii::AffineConstraints<double>                         base_constraints;
    dealii::AffineConstraints<double>                         hanging_constraints;
    std::vector<std::vector<double>>                          rigid_body_modes;

    std::vector<dealii::Point<3>> points;
    std::vector<Tensor<1, 3>>     normals, directions;
    Vector<double>                areas;
    /** Locally relevant contact nodes: their global index. */
    std::map<unsigned int, Node> relevant_nodes;
    std::vector<unsigned int>    owned_points; ///< global indices owned here

    /** Owned cells with a dof on S_c, and their element matrices. */
    std::vector<typename dealii::DoFHandler<dim>::active_cell_iterator> surface_cells;
    std::vector<dealii::FullMatrix<double>>                             surface_cell_matrices;

    std::unique_ptr<LinearSystem> dual, primal;
    mutable dealii::TrilinosWrappers::MPI::Vector last_solution; ///< ghosted
    FemStatistics stats;

    void setup_contact_nodes();
    void setup_surface_cells();
    /** Hanging nodes, S_u, symmetry planes and, @p with_contact, the lines c_k . u = w_k. */
    void make_constraints(dealii::AffineConstraints<double> &c, const Vector<double> *w,
                          bool with_contact) const;
    void add_contact_lines(dealii::AffineConstraints<double> &c, const Vector<double> *w) const;
    std::unique_ptr<LinearSystem> make_system(const dealii::AffineConstraints<double> &c);
    void solve(LinearSystem &system, const dealii::TrilinosWrappers::MPI::Vector &rhs);
    Vector<double> gather(const Vector<double> &owned_values) const;
  };
} // namespace dualcontact
