#include <dualcontact/contact_condition.h>

namespace dualcontact
{
  ContactConstraint make_contact_constraint(const std::vector<Point<2>> &points,
                                            const Stamp &stamp, const double depth,
                                            const std::string &condition)
  {
    ContactConstraint constraint;
    constraint.direction.resize(points.size());
    constraint.gap.reinit(points.size());
    constraint.normal_only = (condition == "normal gap");
    for (unsigned int k = 0; k < points.size(); ++k)
      if (constraint.normal_only)
        {
          constraint.direction[k][2] = -1.;
          constraint.gap[k]          = stamp.height(points[k]) - depth;
        }
      else
        {
          const Tensor<1, 3> grad = stamp.level_set_gradient(points[k], depth);
          const double       norm = grad.norm();
          constraint.direction[k] = -grad / norm;
          constraint.gap[k]       = stamp.level_set(points[k], depth) / norm;
        }
    return constraint;
  }
} // namespace dualcontact
