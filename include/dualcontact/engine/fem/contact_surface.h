#pragma once

/**
 * @file
 * @brief The nodes of the candidate contact surface S_c: where they are,
 * their area-weighted outward normals and lumped areas, and their dofs.
 *
 * Surface vectors are replicated on every rank, numbered in one global order
 * (by the dof index of the node's first component); each rank knows the dofs
 * of its locally relevant nodes and which nodes it owns.
 */

#include <dualcontact/engine/fem/discretization.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace dualcontact
{
  /**
   * @brief The displacement component a contact node's constraint c . u = w
   * is solved for: the largest component of the node's normal @p n.
   */
  template <int dim>
  unsigned int dominant_component(const dealii::Tensor<1, 3> &n)
  {
    unsigned int m = 0;
    for (unsigned d = 1; d < dim; ++d)
      if (std::abs(component_3d<dim>(n, d)) > std::abs(component_3d<dim>(n, m)))
        m = d;
    return m;
  }

  /**
   * @brief Whether c . u = w can be solved for that component: not when the
   * direction @p c is nearly tangential to the body (|c_m| < 0.2, within
   * about 12 degrees of the surface), where the constraint would amplify
   * the prescribed value five times or more.
   */
  template <int dim>
  bool solvable_direction(const dealii::Tensor<1, 3> &normal, const dealii::Tensor<1, 3> &c)
  {
    return std::abs(component_3d<dim>(c, dominant_component<dim>(normal))) >= 0.2;
  }

  template <int dim>
  class ContactSurface
  {
  public:
    struct Node
    {
      std::array<dealii::types::global_dof_index, dim> dofs;
      unsigned int component; ///< the one the contact constraint solves for
    };

    /** @brief The free nodes of S_c: those @p held (fixed, hanging) are left out. */
    ContactSurface(const FemDiscretization<dim> &space, const dealii::AffineConstraints<double> &held);

    /**
     * @brief Keep only the nodes @p keep (indices into the current list). A
     * kept node beside one left out becomes a rim node, unless the one left
     * out is @p beyond_stamp (the stamp's face ends before it: no contact
     * there is cut).
     */
    void restrict_to(const std::vector<unsigned int> &keep, const std::vector<bool> &beyond_stamp);

    unsigned int                         size() const { return point_list.size(); }
    const std::vector<dealii::Point<3>> &points() const { return point_list; }
    const std::vector<dealii::Tensor<1, 3>> &normals() const { return normal_list; }
    const dealii::Vector<double>            &areas() const { return area_list; }
    const std::map<unsigned int, Node>      &relevant_nodes() const { return nodes; }
    const std::vector<unsigned int>         &owned_points() const { return owned; }

    /**
     * @brief Whether node @p k is on the rim of S_c: on the body's free or
     * fixed boundary too, next to a node held there, or next to a node
     * restrict_to() left out within the stamp's reach. Contact there is cut
     * by the end of S_c.
     * Symmetry planes are no rim: the body goes on beyond them.
     */
    bool on_rim(const unsigned int k) const { return rim[k]; }

    /** @brief The surface vector each rank filled at its owned points, summed over ranks. */
    dealii::Vector<double> gather(const dealii::Vector<double> &owned_values) const;

  private:
    MPI_Comm                          comm;
    std::vector<dealii::Point<3>>     point_list;
    std::vector<dealii::Tensor<1, 3>> normal_list;
    dealii::Vector<double>            area_list;
    std::map<unsigned int, Node>      nodes;
    std::vector<unsigned int>         owned;
    std::vector<std::vector<unsigned int>> neighbours; ///< nodes sharing an S_c face, replicated
    std::vector<bool>                      rim;

    void find_neighbours_and_rim(const FemDiscretization<dim> &space,
                                 const std::map<dealii::types::global_dof_index, unsigned int> &index_of);

    void add_ghost_nodes(const FemDiscretization<dim> &space,
                         const std::map<dealii::types::global_dof_index, unsigned int> &index_of);
  };
} // namespace dualcontact
