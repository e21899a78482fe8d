#include <dualcontact/engine/halfspace/kernels.h>

#include <cmath>
#include <stdexcept>

namespace dualcontact
{
  namespace HalfSpaceKernels
  {
    namespace
    {
      // Antiderivatives g(X, Y) with d^2 g / dX dY equal to the point kernel
      // shape, X = x - xi, Y = y - eta. Terms whose prefactor is zero are
      // dropped explicitly: they are 0 * infinity in floating point.

      /** X asinh(Y/|X|): its mixed derivative is Y^2 / r^3. */
      double x_asinh_y_over_x(const double X, const double Y)
      {
        return X == 0. ? 0. : X * std::asinh(Y / std::abs(X));
      }

      /** 1/r = (X^2 + Y^2)/r^3: the Boussinesq shape. */
      double inverse_distance(const double X, const double Y)
      {
        return x_asinh_y_over_x(X, Y) + x_asinh_y_over_x(Y, X);
      }

      /** X / r^2: 0.5 Y ln r^2 + X atan(Y/X) (its linear term drops out). */
      double x_over_r2(const double X, const double Y)
      {
        const double r2 = X * X + Y * Y;
        return (Y == 0. ? 0. : 0.5 * Y * std::log(r2)) +
               (X == 0. ? 0. : X * std::atan(Y / X));
      }

      /** X Y / r^3: -r. */
      double xy_over_r3(const double X, const double Y)
      {
        return -std::sqrt(X * X + Y * Y);
      }

      /** The corner sum S[g] of doc/theory.md section 2. */
      template <typename G>
      double corner_sum(const G &g, const double x, const double y,
                        const double a, const double b)
      {
        return g(x + a, y + b) - g(x + a, y - b) - g(x - a, y + b) +
               g(x - a, y - b);
      }

      void check_components(const unsigned int alpha, const unsigned int beta)
      {
        if (alpha > 2 || beta > 2)
          throw std::invalid_argument("half-space kernel component out of range");
      }
    } // namespace

    double point_load(const unsigned int alpha, const unsigned int beta,
                      const double x, const double y, const double G,
                      const double nu)
    {
      check_components(alpha, beta);
      const double r2 = x * x + y * y, r = std::sqrt(r2), r3 = r2 * r;
      const double pi = M_PI;
      const double d[2] = {x, y};

      if (alpha == 2 && beta == 2) // Boussinesq, normal
        return (1 - nu) / (2 * pi * G * r);
      if (beta == 2) // tangential displacement from a normal load: towards it
        return -(1 - 2 * nu) / (4 * pi * G) * d[alpha] / r2;
      if (alpha == 2) // normal displacement from a tangential load (Betti)
        return (1 - 2 * nu) / (4 * pi * G) * d[beta] / r2;
      // Cerruti, tangential from tangential
      return 1. / (2 * pi * G) *
             ((alpha == beta ? (1 - nu) / r : 0.) + nu * d[alpha] * d[beta] / r3);
    }

    double rectangle_load(const unsigned int alpha, const unsigned int beta,
                          const double x, const double y, const double a,
                          const double b, const double G, const double nu)
    {
      check_components(alpha, beta);
      const double pi = M_PI;
      // The y-direction kernels are the x-direction ones with the roles of
      // the coordinates swapped.
      auto swapped = [](auto g) {
        return [g](const double X, const double Y) { return g(Y, X); };
      };

      if (alpha == 2 && beta == 2)
        return (1 - nu) / (2 * pi * G) * corner_sum(inverse_distance, x, y, a, b);
      if (beta == 2 || alpha == 2)
        {
          const unsigned int t    = (beta == 2 ? alpha : beta);
          const double       sign = (beta == 2 ? -1. : 1.);
          const double       s    = (t == 0 ? corner_sum(x_over_r2, x, y, a, b) :
                                         corner_sum(swapped(x_over_r2), x, y, a, b));
          return sign * (1 - 2 * nu) / (4 * pi * G) * s;
        }
      if (alpha != beta)
        return nu / (2 * pi * G) * corner_sum(xy_over_r3, x, y, a, b);
      // (1 - nu)/r + nu d^2/r^3 with 1/r = X^2/r^3 + Y^2/r^3:
      //   = (1 - nu) (other)^2/r^3 + d^2/r^3.
      const double own   = (alpha == 0 ? corner_sum(swapped(x_asinh_y_over_x), x, y, a, b) :
                                         corner_sum(x_asinh_y_over_x, x, y, a, b));
      const double other = (alpha == 0 ? corner_sum(x_asinh_y_over_x, x, y, a, b) :
                                         corner_sum(swapped(x_asinh_y_over_x), x, y, a, b));
      return 1. / (2 * pi * G) * ((1 - nu) * other + own);
    }
  } // namespace HalfSpaceKernels
} // namespace dualcontact
