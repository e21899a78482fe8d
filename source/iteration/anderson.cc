#include <dualcontact/iteration/scheme.h>

#include <deal.II/lac/full_matrix.h>

#include <deque>
#include <utility>

namespace dualcontact
{
  namespace
  {
    /**
     * Anderson acceleration of the paper's projected step g(x) = P(x - rho r(x)):
     * the next iterate combines the last few g values with the weights that
     * make the combination of their fixed-point residuals f = g(x) - x
     * smallest in least squares,
     *
     *   x^{N+1} = P(g_N - sum_i gamma_i (g_i+1 - g_i)),
     *   gamma = argmin |f_N - sum_i gamma_i (f_i+1 - f_i)|,
     *
     * (Walker and Ni, 2011; a multisecant method). It asks nothing of the
     * operator's symmetry, so it serves steady rolling solved directly (the
     * x1 difference makes that operator unsymmetric), where momentum and
     * conjugate directions fail. The history is dropped when the points in
     * contact or in stick change, where g has a kink and old secants mislead.
     */
    class Anderson : public Scheme
    {
    public:
      /** What it can do, registered with it. */
      static SchemeTraits traits()
      {
        SchemeTraits t;
        t.handles_unsymmetric = true;
        t.values_per_point    = 52; // its history of iterates and residuals
        return t;
      }

      Anderson()
        : Scheme(traits())
      {}


      void start(const SurfaceField &) override
      {
        dg.clear();
        df.clear();
        have_previous = false;
      }

      void advance(Formulation &form, const double rho, const SurfaceField &r,
                   SurfaceField &x) override
      {
        projected_step(form, rho, x, r, g);
        Vector<double> f = g.values();
        f -= x.values();
        const auto &sets    = form.state().sets;
        const auto  contact = std::make_pair(sets.n_in_contact(), sets.stick.n_elements());
        if (have_previous && contact != previous_contact)
          dg.clear(), df.clear();
        else if (have_previous)
          {
            dg.push_back(g.values()), dg.back() -= previous_g;
            df.push_back(f), df.back() -= previous_f;
            if (dg.size() > depth)
              dg.pop_front(), df.pop_front();
          }
        previous_g       = g.values();
        previous_f       = f;
        previous_contact = contact;
        have_previous    = true;
        x                = g;
        if (df.empty())
          return;
        const auto gamma = least_squares(f);
        for (unsigned int i = 0; i < gamma.size(); ++i)
          x.values().add(-gamma[i], dg[i]);
        form.project(x);
      }

    private:
      static constexpr unsigned int depth = 8; // secants kept
      SurfaceField                  g;
      std::deque<Vector<double>>    dg, df;
      Vector<double>                previous_g, previous_f;
      std::pair<unsigned int, unsigned int> previous_contact{0, 0};
      bool                          have_previous    = false;

      /** gamma minimising |f - DF gamma|, by the normal equations, lightly regularised. */
      std::vector<double> least_squares(const Vector<double> &f) const
      {
        const unsigned int       m = df.size();
        dealii::FullMatrix<double> A(m, m);
        dealii::Vector<double>   b(m), gamma(m);
        double                   trace = 0;
        for (unsigned int i = 0; i < m; ++i)
          {
            b[i] = df[i] * f;
            for (unsigned int j = 0; j < m; ++j)
              A(i, j) = df[i] * df[j];
            trace += A(i, i);
          }
        for (unsigned int i = 0; i < m; ++i)
          A(i, i) += 1e-12 * trace; // nearly parallel secants stay solvable
        A.gauss_jordan();
        A.vmult(gamma, b);
        return {gamma.begin(), gamma.end()};
      }
    };
  } // namespace

  void register_anderson(SchemeRegistry &registry)
  {
    registry.add({"anderson",
                  "Anderson acceleration of the first-order step (8 secants, "
                  "dropped when the contact set changes), for symmetric and "
                  "unsymmetric operators alike (steady rolling), stable where "
                  "the first-order step is",
                  [] { return std::make_unique<Anderson>(); },
                  {}}, Anderson::traits());
  }
} // namespace dualcontact
