#include <dualcontact/contact_problem.h>

#include <algorithm>

namespace dualcontact
{
  ContactProblem::ContactProblem(SurfaceOperator &body, const Vector<double> &gap)
    : surface(body)
    , gap(gap)
    , zero(gap.size())
  {}

  void PrimalProblem::initial_iterate(const double pressure, Vector<double> &x)
  {
    x.reinit(surface.n_points());
    x = -pressure; // the paper's p^0 = 1, compressive
  }

  void PrimalProblem::evaluate(const Vector<double> &p, Vector<double> &r)
  {
    current.pressure = p;
    surface.compliance(p, current.displacement);
    r = current.displacement;
    r -= gap;
    current.contact.reinit(p.size());
    for (unsigned int k = 0; k < p.size(); ++k)
      current.contact[k] = (p[k] < 0 ? 1. : 0.);
  }

  void PrimalProblem::apply_linear(const Vector<double> &v, Vector<double> &out)
  {
    surface.compliance(v, out);
  }

  void DualProblem::initial_iterate(double, Vector<double> &x)
  {
    // The stamp's own surface where it overlaps the undeformed body, zero
    // elsewhere: admissible, and it needs no solve (nor the primal system).
    x.reinit(surface.n_points());
    for (unsigned int k = 0; k < x.size(); ++k)
      x[k] = std::min(gap[k], 0.);
  }

  void DualProblem::evaluate(const Vector<double> &w, Vector<double> &r)
  {
    current.displacement = w;
    if (warm_start.size() != w.size())
      warm_start.reinit(w.size());
    surface.stiffness(w, warm_start);
    current.pressure = warm_start;
    r                = warm_start;
    current.contact.reinit(w.size());
    for (unsigned int k = 0; k < w.size(); ++k)
      current.contact[k] = (w[k] >= gap[k] ? 1. : 0.);
  }

  void DualProblem::apply_linear(const Vector<double> &v, Vector<double> &out)
  {
    out.reinit(v.size());
    surface.stiffness(v, out);
  }

  std::unique_ptr<ContactProblem> make_contact_problem(const std::string &algorithm,
                                                       SurfaceOperator &body,
                                                       const Vector<double> &gap)
  {
    if (algorithm == "dual")
      return std::make_unique<DualProblem>(body, gap);
    return std::make_unique<PrimalProblem>(body, gap);
  }
} // namespace dualcontact
