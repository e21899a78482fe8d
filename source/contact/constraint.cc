#include <dualcontact/contact/constraint.h>

namespace dualcontact
{
  ContactConstraint make_contact_constraint(const std::vector<Point<3>> &points,
                                            const std::vector<Tensor<1, 3>> &normals,
                                            const Stamp &stamp, const double depth,
                                            const Condition condition)
  {
    ContactConstraint constraint;
    constraint.direction.resize(points.size());
    constraint.gap.reinit(points.size());
    constraint.normal_only = true;
    for (unsigned int k = 0; k < points.size(); ++k)
      {
        if (condition == Condition::normal_gap)
          {
            constraint.direction[k] = normals[k];
            constraint.gap[k]       = stamp.distance_along(points[k], normals[k], depth);
          }
        else
          {
            const Tensor<1, 3> grad = stamp.level_set_gradient(points[k], depth);
            const double       norm = grad.norm();
            constraint.direction[k] = -grad / norm;
            constraint.gap[k]       = stamp.level_set(points[k], depth) / norm;
          }
        const Tensor<1, 3> &c = constraint.direction[k];
        constraint.normal_only &= (c[0] == 0 && c[1] == 0 && c[2] == -1);
      }
    return constraint;
  }

  ContactConstraint make_contact_constraint(const std::vector<Point<2>> &surface_points,
                                            const Stamp &stamp, const double depth,
                                            const Condition condition)
  {
    std::vector<Point<3>>     points;
    std::vector<Tensor<1, 3>> normals(surface_points.size());
    for (const auto &p : surface_points)
      points.emplace_back(p[0], p[1], 0.);
    for (auto &n : normals)
      n[2] = -1.;
    return make_contact_constraint(points, normals, stamp, depth, condition);
  }

  std::array<Tensor<1, 3>, 3> contact_frame(const Tensor<1, 3> &c)
  {
    Tensor<1, 3> axis;
    axis[std::abs(c[0]) > 0.9 ? 1 : 0] = 1.;
    Tensor<1, 3> t1 = axis - (axis * c) * c;
    t1 /= t1.norm();
    return {{c, t1, cross_product_3d(c, t1)}};
  }

  double total_normal_force(const SurfaceField &traction, const ContactConstraint &constraint,
                            const Vector<double> &areas, const double symmetry)
  {
    double force = 0;
    for (unsigned int k = 0; k < traction.n_points(); ++k)
      force += symmetry * traction(k, 0) * constraint.direction[k][2] * areas[k];
    return force;
  }

  Tensor<1, 3> tangential_force(const SurfaceField &traction, const ContactConstraint &constraint,
                                const Vector<double> &areas, const double symmetry)
  {
    Tensor<1, 3> force;
    if (traction.n_components() < 3)
      return force;
    for (unsigned int k = 0; k < traction.n_points(); ++k)
      {
        const auto frame = contact_frame(constraint.direction[k]);
        for (unsigned int j = 0; j < 3; ++j)
          force += symmetry * areas[k] * traction(k, j) * frame[j];
      }
    force[2] = 0; // the normal force is total_normal_force's
    return force;
  }

  std::vector<unsigned int> ContactConstraint::within(const double limit) const
  {
    std::vector<unsigned int> kept;
    for (unsigned int k = 0; k < gap.size(); ++k)
      if (gap[k] < limit)
        kept.push_back(k);
    return kept;
  }
} // namespace dualcontact
