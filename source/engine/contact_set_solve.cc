#include <dualcontact/engine/surface_operator.h>

#include <cmath>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** sum_k A_k a_k b_k over the points @p on: the product the compliance is symmetric in. */
    double area_product(const Vector<double> &areas, const std::vector<bool> &on,
                        const Vector<double> &a, const Vector<double> &b)
    {
      double sum = 0;
      for (unsigned int k = 0; k < a.size(); ++k)
        sum += on[k] ? areas[k] * a[k] * b[k] : 0.;
      return sum;
    }
  } // namespace

  void SurfaceOperator::solve_with_contact_set(const std::vector<bool> &held, const Vector<double> &gap,
                                               SurfaceField &p, SurfaceField &w,
                                               const double relative_tolerance)
  {
    // C_HH p_H = gap_H by conjugate gradients, C the compliance and H the
    // held points, from the last such solve's pressure (the sets of
    // successive active-set steps differ at a few points). w = C p is
    // carried along by the same recurrence as the residual, so the whole
    // field costs no extra application.
    const unsigned int    n     = n_points();
    const Vector<double> &areas = point_areas();
    if (held_pressure.size() != n)
      held_pressure.reinit(n);
    p.reinit(n, 1);
    for (unsigned int k = 0; k < n; ++k)
      p(k, 0) = held[k] ? held_pressure[k] : 0.;
    compliance(p, w);
    Vector<double> residual(n);
    for (unsigned int k = 0; k < n; ++k)
      residual[k] = held[k] ? gap[k] - w(k, 0) : 0.;
    const double target = (relative_tolerance > 0 ? relative_tolerance : 1e-10) *
                          std::sqrt(area_product(areas, held, gap, gap));
    SurfaceField direction(n, 1), image(n, 1);
    double       norm = area_product(areas, held, residual, residual), previous = 0;
    unsigned int step = 0;
    for (; std::sqrt(norm) > target; ++step)
      {
        if (step == 10 * n + 100)
          {
            std::ostringstream message;
            message << "the contact-set solve (conjugate gradients on the compliance's block) did not "
                       "converge in "
                    << step << " steps";
            throw LinearSolverFailure(message.str());
          }
        Vector<double> &d = direction.values();
        d.sadd(step == 0 ? 0. : norm / previous, residual);
        {
          DirectionImage marked(*this);
          compliance(direction, image);
        }
        const double alpha = norm / area_product(areas, held, d, image.values());
        p.values().add(alpha, d);
        w.values().add(alpha, image.values());
        for (unsigned int k = 0; k < n; ++k)
          residual[k] -= held[k] ? alpha * image(k, 0) : 0.;
        previous = norm;
        norm     = area_product(areas, held, residual, residual);
      }
    held_pressure = p.values();
  }
} // namespace dualcontact
