#include <dualcontact/iteration/scheme.h>

namespace dualcontact
{
  namespace
  {
    /** x^{N+1} = P(x^N - rho r(x^N)): explicit Euler for p' = P{Phi}, (1.3)/(2.4). */
    class FirstOrder : public Scheme
    {
    public:
      /** What it can do, registered with it. */
      static SchemeTraits traits()
      {
        SchemeTraits t;
        t.monotone = true;
        t.handles_unsymmetric = true;
        return t;
      }

      FirstOrder()
        : Scheme(traits())
      {}

      void   start(const SurfaceField &) override {}
      void   advance(Formulation &form, const double rho, const SurfaceField &r,
                     SurfaceField &x) override
      {
        projected_step(form, rho, x, r, next);
        x = next;
      }

    private:
      SurfaceField next;
    };
  } // namespace

  void register_first_order(SchemeRegistry &registry)
  {
    registry.add({"first order",
                  "the paper's update, the simplest difference scheme, stable "
                  "for rho < 2/lambda_max",
                  [] { return std::make_unique<FirstOrder>(); },
                  {}}, FirstOrder::traits());
  }
} // namespace dualcontact
