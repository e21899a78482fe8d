// The self-affine random surface (include/dualcontact/stamp/random_surface.h):
// - periodic_statistics against closed forms: h = A cos(q . x + phase) has
//   rms height A / sqrt 2 and rms slope A |q| / sqrt 2;
// - a seed gives the same surface, bit for bit, another seed another one;
//   and the same surface at another number of points: 192 points per side
//   sample the 64-point surface at its cell centres;
// - the rms height or rms slope asked for is what the surface has;
// - its power spectrum falls as q^(-2 (1 + H)) between the roll-off and the
//   short cut-off (a least-squares fit over radial bins), is flat below the
//   roll-off and empty beyond the cut-off;
// - settings out of range are refused, naming the entry.

#include <dualcontact/base/input_error.h>
#include <dualcontact/stamp/random_surface.h>

#include "../check.h"

#include <fftw3.h>

#include <cmath>
#include <iostream>

using namespace dualcontact;

namespace
{
  /** Radially binned mean power of the table's spectrum, bins of width q0; bin b: b q0 <= |q| < (b + 1) q0. */
  std::vector<double> radial_power(const HeightTable &t)
  {
    const unsigned int  n = t.nx, columns = n / 2 + 1;
    std::vector<double> in = t.values;
    fftw_complex       *out  = fftw_alloc_complex(std::size_t(n) * columns);
    const fftw_plan     plan = fftw_plan_dft_r2c_2d(n, n, in.data(), out, FFTW_ESTIMATE);
    fftw_execute(plan);
    std::vector<double> sum(n, 0.), count(n, 0.);
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < columns; ++i)
        {
          const double k2 = j <= n / 2 ? double(j) : double(j) - n;
          const auto   bin = static_cast<unsigned int>(std::hypot(double(i), k2));
          const auto  &c   = out[std::size_t(j) * columns + i];
          sum[bin] += c[0] * c[0] + c[1] * c[1], count[bin] += 1;
        }
    fftw_destroy_plan(plan);
    fftw_free(out);
    for (unsigned int b = 0; b < n; ++b)
      sum[b] = count[b] > 0 ? sum[b] / count[b] : 0.;
    return sum;
  }

  void check_statistics()
  {
    const unsigned int n = 32;
    const double       size = 2, amplitude = 0.3;
    HeightTable        t{n, n, std::vector<double>(n * n)};
    const double       q1 = 2 * M_PI * 3 / size, q2 = 2 * M_PI * 2 / size;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
        t.values[j * n + i] = amplitude * std::cos(q1 * (i + 0.5) * size / n + q2 * (j + 0.5) * size / n + 0.7);
    const SurfaceStatistics s = periodic_statistics(t, size);
    CHECK_CLOSE(s.rms_height, amplitude / std::sqrt(2.), 1e-13);
    CHECK_CLOSE(s.rms_slope, amplitude * std::hypot(q1, q2) / std::sqrt(2.), 1e-12);
  }

  void check_generator()
  {
    RandomSurfaceSettings s;
    s.size = 1, s.points = 256, s.hurst = 0.7, s.rms_height = 1e-3;
    s.rolloff_wavelength = 0.25, s.short_wavelength = 1. / 64, s.seed = 7;
    const HeightTable a = generate_random_surface(s), b = generate_random_surface(s);
    CHECK(a.values == b.values);
    RandomSurfaceSettings other = s;
    other.seed                  = 8;
    CHECK(generate_random_surface(other).values != a.values);
    CHECK_CLOSE(periodic_statistics(a, s.size).rms_height, 1e-3, 1e-15);
    {
      RandomSurfaceSettings coarse = s;
      coarse.points = 64, coarse.short_wavelength = 1. / 16;
      RandomSurfaceSettings fine = coarse;
      fine.points                = 192;
      const HeightTable c = generate_random_surface(coarse), f = generate_random_surface(fine);
      double            worst = 0;
      for (unsigned int j = 0; j < 64; ++j)
        for (unsigned int i = 0; i < 64; ++i)
          worst = std::max(worst, std::abs(f.values[(3 * j + 1) * 192 + 3 * i + 1] - c.values[j * 64 + i]));
      std::cout << "64 and 192 points: largest difference " << worst << " at rms height 1e-3" << std::endl;
      CHECK(worst < 1e-15);
    }
    double mean = 0;
    for (const double v : a.values)
      mean += v / a.values.size();
    CHECK(std::abs(mean) < 1e-15);

    RandomSurfaceSettings sloped = s;
    sloped.rms_height = 0, sloped.rms_slope = 0.1;
    CHECK_CLOSE(periodic_statistics(generate_random_surface(sloped), s.size).rms_slope, 0.1, 1e-14);

    // The spectrum: bins of |k| = |q| L / 2 pi. Roll-off at k = 4, cut-off at k = 64.
    const std::vector<double> power = radial_power(a);
    double sx = 0, sy = 0, sxx = 0, sxy = 0, count = 0;
    for (unsigned int k = 8; k < 60; ++k)
      {
        const double x = std::log(k + 0.5), y = std::log(power[k]);
        sx += x, sy += y, sxx += x * x, sxy += x * y, count += 1;
      }
    const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
    std::cout << "spectrum slope " << slope << " (expected " << -2 * (1 + s.hurst) << ")" << std::endl;
    CHECK_CLOSE(slope, -2 * (1 + s.hurst), 0.15);
    // Flat plateau: the bins below the roll-off within a factor of the
    // scatter of a few samples; nothing beyond the cut-off (bin 65 and up:
    // |k| > 64 only there).
    CHECK(power[1] > 0.2 * power[3] && power[1] < 5 * power[3]);
    double beyond = 0;
    for (unsigned int k = 65; k < power.size(); ++k)
      beyond = std::max(beyond, power[k]);
    CHECK(beyond < 1e-24 * power[8]);
  }

  /** Whether the settings are refused with a message naming @p entry. */
  bool refused(const RandomSurfaceSettings &s, const std::string &entry)
  {
    try
      {
        s.check();
      }
    catch (const InputError &e)
      {
        const bool named = std::string(e.what()).find("Stamp/Random surface/" + entry + ":") != std::string::npos;
        if (!named)
          std::cout << "message: " << e.what() << std::endl;
        return named;
      }
    return false;
  }

  void check_refusals()
  {
    RandomSurfaceSettings good;
    good.rms_height = 1;
    CHECK(!refused(good, "Size"));
    auto with = [&](auto change) {
      RandomSurfaceSettings s = good;
      change(s);
      return s;
    };
    CHECK(refused(with([](auto &s) { s.hurst = 1; }), "Hurst exponent"));
    CHECK(refused(with([](auto &s) { s.hurst = 0; }), "Hurst exponent"));
    CHECK(refused(with([](auto &s) { s.size = 0; }), "Size"));
    CHECK(refused(with([](auto &s) { s.points = 2; }), "Points per side"));
    CHECK(refused(with([](auto &s) { s.rms_slope = 0.1; }), "RMS height")); // both given
    CHECK(refused(with([](auto &s) { s.rms_height = 0; }), "RMS height")); // neither
    CHECK(refused(with([](auto &s) { s.rms_height = -1; }), "RMS height"));
    CHECK(refused(with([](auto &s) { s.rolloff_wavelength = 2; }), "Roll-off wavelength"));
    CHECK(refused(with([](auto &s) { s.short_wavelength = 1. / 64; }), "Short cut-off wavelength")); // 64 points: 1/32 at least
    CHECK(refused(with([](auto &s) { s.rolloff_wavelength = 0.05, s.short_wavelength = 0.1; }),
                  "Short cut-off wavelength"));
  }
} // namespace

int main()
{
  check_statistics();
  check_generator();
  check_refusals();
  return test::finish();
}
