#pragma once

/**
 * @file
 * @brief The CAD surfaces of a gmsh geometry made with its OpenCASCADE
 * kernel, as the manifold of an imported 3d mesh's boundary: every node a
 * refinement adds on the boundary is put on the closest point of the CAD
 * model, so a hole, a fillet or a cylinder refined near the contact stays
 * round instead of staying the polygon gmsh first meshed.
 */

#include <deal.II/grid/tria.h>

#include <filesystem>
#include <memory>

class TopoDS_Shape;

namespace dualcontact
{
  class CadBoundary
  {
  public:
    /**
     * @brief The CAD model gmsh has open now, written by gmsh as STEP into
     * @p scratch (removed afterwards) and read by deal.II's OpenCASCADE.
     * Throws std::runtime_error when the model has no CAD shapes.
     */
    static CadBoundary from_open_gmsh_model(const std::filesystem::path &scratch);

    /** @brief Marks every boundary face as on the CAD model (3d; nothing in 2d). */
    template <int dim>
    void mark_boundary(dealii::Triangulation<dim> &tria) const;
    /** @brief Attaches the projection onto the CAD model to the marked faces. */
    template <int dim>
    void attach(dealii::Triangulation<dim> &tria) const;

    static constexpr dealii::types::manifold_id manifold = 7;

  private:
    std::shared_ptr<const TopoDS_Shape> shape;
  };
} // namespace dualcontact
