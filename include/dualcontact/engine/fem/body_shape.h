#pragma once

/**
 * @file
 * @brief The shape of a finite body: its coarse mesh with the boundary parts
 * named by BoundaryId, its manifolds, and its own parameters (a subsection
 * of Body/Finite element). Each shape is one file in source/engine/fem/bodies/,
 * registered in register.cc; mesh.h refines and distributes what it makes.
 */

#include <dualcontact/base/input_error.h>
#include <dualcontact/base/registry.h>
#include <dualcontact/engine/fem/parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <limits>
#include <string>

namespace dualcontact
{
  /** @brief The boundary parts every body mesh is given. */
  namespace BoundaryId
  {
    constexpr unsigned int contact    = 0; ///< S_c, the candidate contact surface
    constexpr unsigned int fixed      = 1; ///< S_u, u = 0
    constexpr unsigned int free       = 2; ///< traction-free
    constexpr unsigned int symmetry_x = 3; ///< the plane x1 = 0: u1 = 0
    constexpr unsigned int symmetry_y = 4; ///< the plane x2 = 0: u2 = 0
    /** A side held in the contact plane: u1 = u2 = 0 (u1 in 2d), u3 free (deal.II's step-42). */
    constexpr unsigned int side_in_plane = 5;
  } // namespace BoundaryId

  /** @brief What a shape may need to know to make its mesh. */
  struct MeshContext
  {
    std::string  scene_file; ///< relative mesh files are found from its folder
    EntryLocator locate; ///< for messages naming the shape's entries
    Symmetry     symmetry;
    /** The stamp's prescribed depth (Loading/Depth), which must be less than the body's extent along x3; -inf: none (force control). */
    double depth = -std::numeric_limits<double>::infinity();
  };

  class BodyShape
  {
  public:
    virtual ~BodyShape() = default;

    /**
     * @brief True when the mesh is read whole on every rank and partitioned by
     * METIS (an imported mesh); false when a coarse mesh goes to p4est.
     */
    virtual bool imported() const { return false; }

    virtual void make_coarse_mesh(dealii::Triangulation<2> &tria, const MeshContext &c) const = 0;
    virtual void make_coarse_mesh(dealii::Triangulation<3> &tria, const MeshContext &c) const = 0;

    /** @brief The curved boundary's manifold (a copied mesh loses it). */
    virtual void attach_manifolds(dealii::Triangulation<2> &) const {}
    virtual void attach_manifolds(dealii::Triangulation<3> &) const {}

    /** @brief Degree of the geometry mapping for elements of @p degree. */
    virtual unsigned int mapping_degree(unsigned int /*degree*/) const { return 1; }

    /** @brief Radius of curvature of S_c at the first contact point; 0 where it is flat. */
    virtual double contact_surface_radius() const { return 0; }

    virtual bool supports_symmetry_planes() const { return false; }
    virtual bool supports_dimension(unsigned int /*dim*/) const { return true; }
  };

  /** @brief Shapes are made from their own entries, inside Body/Finite element. */
  using BodyShapeRegistry = Registry<BodyShape, dealii::ParameterHandler &, const EntryLocator &>;

  const BodyShapeRegistry &body_shape_registry();
} // namespace dualcontact
