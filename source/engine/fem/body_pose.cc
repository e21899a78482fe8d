#include <dualcontact/engine/fem/body_pose.h>

#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_tools.h>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    Tensor<1, 3> vector_entry(const ParameterHandler &prm, const std::string &name)
    {
      const auto   parts = Utilities::split_string_list(prm.get(name));
      Tensor<1, 3> v;
      for (unsigned d = 0; d < 3; ++d)
        v[d] = Utilities::string_to_double(parts[d]);
      return v;
    }

    /** The rotation taking the unit vector @p d to @p e (both unit, 3d). */
    Tensor<2, 3> rotation_onto(const Tensor<1, 3> &d, const Tensor<1, 3> &e)
    {
      Tensor<2, 3> r = unit_symmetric_tensor<3>();
      const double c = d * e;
      if (c > 1 - 1e-14)
        return r;
      if (c < -1 + 1e-14)
        {
          // Half a turn about an axis normal to e.
          Tensor<1, 3> axis;
          axis[std::abs(e[0]) < 0.9 ? 0 : 1] = 1;
          axis -= (axis * e) * e;
          axis /= axis.norm();
          return 2 * outer_product(axis, axis) - r;
        }
      const Tensor<1, 3> v = cross_product_3d(d, e);
      Tensor<2, 3>       k; // the cross-product matrix of v
      k[0][1] = -v[2], k[0][2] = v[1], k[1][0] = v[2], k[1][2] = -v[0], k[2][0] = -v[1], k[2][1] = v[0];
      return r + k + (k * k) / (1 + c);
    }
  } // namespace

  void BodyPose::declare(ParameterHandler &prm)
  {
    const Patterns::List three(Patterns::Double(), 3, 3);
    prm.declare_entry("First contact point", "0, 0, 0", three,
                      "[L] The point of the mesh the stamp touches first, in the "
                      "mesh's own coordinates (2d: x, y, 0). The mesh is moved so "
                      "that it is the origin.");
    prm.declare_entry("Contact direction", "0, 0, 1", three,
                      "[-] The direction the stamp moves into the body at that "
                      "point (the inward normal), in the mesh's coordinates; the "
                      "mesh is turned so that it is +x3 (+x2 in 2d). Results are "
                      "reported in the turned frame.");
  }

  void BodyPose::parse(const ParameterHandler &prm, const EntryLocator &locate,
                       const std::string &subsection)
  {
    section   = subsection;
    point     = vector_entry(prm, "First contact point");
    direction = vector_entry(prm, "Contact direction");
    require(direction.norm() > 0, locate, section + "Contact direction", "must not be zero");
    direction /= direction.norm();
  }

  bool BodyPose::identity() const
  {
    return point.norm() == 0 && direction[2] == 1;
  }

  template <int dim>
  void BodyPose::apply(Triangulation<dim> &tria, const EntryLocator &locate) const
  {
    // The default means "already in the scene's frame", in 2d too.
    if (identity())
      return;
    if (dim == 2)
      require(point[2] == 0 && direction[2] == 0, locate,
              section + (point[2] != 0 ? "First contact point" : "Contact direction"),
              "a 2d mesh lies in the x, y plane: the third component must be 0");
    Tensor<1, 3> depth_axis;
    depth_axis[dim - 1]        = 1;
    const Tensor<2, 3> turn    = rotation_onto(direction, depth_axis);
    GridTools::transform(
      [&](const Point<dim> &x) {
        Tensor<1, 3> y;
        for (unsigned d = 0; d < dim; ++d)
          y[d] = x[d] - point[d];
        const Tensor<1, 3> z = turn * y;
        Point<dim>         moved;
        for (unsigned d = 0; d < dim; ++d)
          moved[d] = z[d];
        return moved;
      },
      tria);
  }

  template void BodyPose::apply<2>(Triangulation<2> &, const EntryLocator &) const;
  template void BodyPose::apply<3>(Triangulation<3> &, const EntryLocator &) const;
} // namespace dualcontact
