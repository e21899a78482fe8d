#include <dualcontact/iteration/scheme.h>

namespace dualcontact
{
  namespace
  {
    /**
     * A second-order scheme in the spirit of Section 3: the projected step is
     * taken from an extrapolation of the last two (Nesterov's momentum).
     *
     * The momentum is dropped when a step goes uphill (O'Donoghue-Candes) and
     * when the steps start to shrink (Su-Boyd-Candes): the uphill test alone
     * almost never fires here, and Nesterov without restarts loses the linear
     * rate of a strongly convex problem (a flat punch then needed more
     * iterations than the first-order scheme). The shrink test waits 50
     * steps for the momentum to build up first (the counts it gives:
     * benchmarks/halfspace/README.md).
     */
    class Accelerated : public Scheme
    {
    public:
      /** What it can do, registered with it. */
      static SchemeTraits traits()
      {
        SchemeTraits t;
        t.stable_step_factor = 0.5;
        return t;
      }

      Accelerated()
        : Scheme(traits())
      {}


      void start(const SurfaceField &x) override
      {
        step_point = previous_step_point = x;
        momentum_age                     = 0;
        previous_speed                   = 0;
      }

      void advance(Formulation &form, const double rho, const SurfaceField &r,
                   SurfaceField &x) override
      {
        projected_step(form, rho, x, r, step_point);
        const Vector<double> &y = step_point.values(), &y_old = previous_step_point.values();
        double                uphill = 0, speed = 0;
        for (unsigned int i = 0; i < y.size(); ++i)
          {
            const double step_i = y[i] - y_old[i];
            uphill += r.values()[i] * step_i;
            speed += step_i * step_i;
          }
        const bool slowing = momentum_age > momentum_build_up && speed < previous_speed;
        previous_speed     = speed;
        momentum_age       = (uphill > 0 || slowing) ? 1 : momentum_age + 1;
        const double theta = (momentum_age - 1.) / (momentum_age + 2.);
        Vector<double> &v  = x.values();
        for (unsigned int i = 0; i < y.size(); ++i)
          v[i] = y[i] + theta * (y[i] - y_old[i]);
        form.project(x);
        previous_step_point = step_point;
      }

    private:
      static constexpr unsigned int momentum_build_up = 50;
      SurfaceField                  step_point, previous_step_point;
      unsigned int                  momentum_age   = 0;
      double                        previous_speed = 0;
    };
  } // namespace

  void register_accelerated(SchemeRegistry &registry)
  {
    registry.add({"accelerated",
                  "a second-order scheme, the projected step taken from an "
                  "extrapolation of the last two (Nesterov momentum, restarted "
                  "when a step goes uphill or the steps shrink), stable for "
                  "rho <= 1/lambda_max",
                  [] { return std::make_unique<Accelerated>(); },
                  {}}, Accelerated::traits());
  }
} // namespace dualcontact
