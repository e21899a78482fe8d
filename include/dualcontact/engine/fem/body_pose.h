#pragma once

/**
 * @file
 * @brief Where an imported body meets the stamp: the mesh's own point of
 * first contact and the direction the stamp moves into the body there. The
 * mesh is moved rigidly so that this point is the origin and this direction
 * is +x3 (+x2 in 2d), the frame every scene is written in
 * (doc/conventions.md); results are reported in that frame.
 */

#include <dualcontact/base/input_error.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>

namespace dualcontact
{
  struct BodyPose
  {
    dealii::Tensor<1, 3> point;     ///< first contact point, mesh coordinates
    dealii::Tensor<1, 3> direction; ///< unit, into the body

    /** @brief Declared in the current subsection. */
    static void declare(dealii::ParameterHandler &prm);
    /** @brief Reads the entries of the current subsection @p section (for messages). */
    void parse(const dealii::ParameterHandler &prm, const EntryLocator &locate,
               const std::string &section);
    /** @brief True when the mesh is already in the scene's frame. */
    bool identity() const;
    /** @brief Moves @p tria into the scene's frame; @p locate names the entries if it cannot. */
    template <int dim>
    void apply(dealii::Triangulation<dim> &tria, const EntryLocator &locate) const;

  private:
    std::string section;
  };
} // namespace dualcontact
