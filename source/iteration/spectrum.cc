#include <dualcontact/iteration/spectrum.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include <algorithm>
#include <cmath>

namespace dualcontact
{
  double largest_eigenvalue(Formulation &form, const unsigned int n_steps,
                            const PowerStepObserver &observe)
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
        if (observe)
          observe(s + 1);
      }
    return lambda;
  }

  double stable_step_limit(Formulation &form, const unsigned int n_steps,
                           const PowerStepObserver &observe)
  {
    return 2. / (1.02 * largest_eigenvalue(form, n_steps, observe));
  }

  namespace
  {
    /** Zero every component of the points that do not move. */
    void restrict_to(const std::vector<bool> &moves, SurfaceField &v)
    {
      for (unsigned int k = 0; k < v.n_points(); ++k)
        if (!moves[k])
          for (unsigned int j = 0; j < v.n_components(); ++j)
            v(k, j) = 0;
    }

    std::pair<double, double> tridiagonal_extremes(const std::vector<double> &alpha,
                                                   const std::vector<double> &beta)
    {
      const unsigned int               n = alpha.size();
      dealii::LAPACKFullMatrix<double> t(n, n);
      for (unsigned int i = 0; i < n; ++i)
        {
          t(i, i) = alpha[i];
          if (i + 1 < n)
            t(i, i + 1) = t(i + 1, i) = beta[i];
        }
      t.compute_eigenvalues();
      double low = t.eigenvalue(0).real(), high = low;
      for (unsigned int i = 1; i < n; ++i)
        {
          low  = std::min(low, t.eigenvalue(i).real());
          high = std::max(high, t.eigenvalue(i).real());
        }
      return {low, high};
    }
  } // namespace

  ExtremeEigenvalues extreme_eigenvalues(Formulation &form, const std::vector<bool> &moves,
                                         const Vector<double> &weights, const unsigned int n_steps)
  {
    ExtremeEigenvalues result;
    SurfaceField       v(form.n_points(), form.n_components()), w;
    // The inner product sum_k A_k x_k . y_k, in which both linear parts are
    // symmetric: the compliance is S A and the stiffness A^{-1} K, S and K
    // symmetric and A the points' areas (one value per point, every component).
    const auto dot = [&](const SurfaceField &x, const SurfaceField &y) {
      double sum = 0;
      for (unsigned int j = 0; j < x.n_components(); ++j)
        for (unsigned int k = 0; k < x.n_points(); ++k)
          sum += weights[k] * x(k, j) * y(k, j);
      return sum;
    };
    for (unsigned int k = 0; k < v.values().size(); ++k)
      v.values()[k] = 1. + 0.37 * std::sin(1. + 7.3 * k); // as in largest_eigenvalue
    restrict_to(moves, v);
    const double start_norm = std::sqrt(dot(v, v));
    if (!(start_norm > 0))
      return result;
    v.values() /= start_norm;
    std::vector<SurfaceField> basis;
    std::vector<double>       alpha, beta;
    for (unsigned int s = 0; s < n_steps; ++s)
      {
        basis.push_back(v);
        form.apply_linear(v, w);
        restrict_to(moves, w);
        alpha.push_back(dot(w, basis.back()));
        // Full reorthogonalization, twice: without it the Ritz values
        // repeat once an end has converged and the basis loses rank.
        for (unsigned int pass = 0; pass < 2; ++pass)
          for (const auto &q : basis)
            w.values().add(-dot(w, q), q.values());
        const double norm = std::sqrt(dot(w, w));
        if (!(norm > 1e-12 * std::abs(alpha.back())))
          break; // an invariant subspace: its eigenvalues are exact
        beta.push_back(norm);
        v = w;
        v.values() /= norm;
      }
    const auto [low, high] = tridiagonal_extremes(alpha, beta);
    result.lambda_min      = low;
    result.lambda_max      = high;
    result.steps           = alpha.size();
    return result;
  }
} // namespace dualcontact
