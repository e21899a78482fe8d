#include <dualcontact/iteration/spectrum.h>

#include <cmath>

namespace dualcontact
{
  double largest_eigenvalue(Formulation &form, const unsigned int n_steps)
  {
    SurfaceField    v(form.n_points(), form.n_components()), w;
    Vector<double> &values = v.values();
    // A start vector with components along every eigenvector of a
    // grid-symmetric operator: not symmetric itself.
    for (unsigned int k = 0; k < values.size(); ++k)
      values[k] = 1. + 0.37 * std::sin(1. + 7.3 * k);
    values /= values.l2_norm();
    double lambda = 0;
    for (unsigned int s = 0; s < n_steps; ++s)
      {
        form.apply_linear(v, w);
        lambda            = values * w.values();
        const double norm = w.values().l2_norm();
        if (!(norm > 0))
          break;
        v = w;
        v.values() /= norm;
      }
    return lambda;
  }

  double stable_step_limit(Formulation &form, const unsigned int n_steps)
  {
    return 2. / (1.02 * largest_eigenvalue(form, n_steps));
  }
} // namespace dualcontact
