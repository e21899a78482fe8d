#include <dualcontact/base/input_error.h>
#include <dualcontact/stamp/random_surface.h>

#include <fftw3.h>

#include <cmath>
#include <memory>

namespace dualcontact
{
  namespace
  {
    const std::string section = "Stamp/Random surface/";

    /** FFTW's complex array, freed with it. */
    struct Spectrum
    {
      explicit Spectrum(const std::size_t n)
        : data(fftw_alloc_complex(n))
      {
        if (data == nullptr)
          throw std::bad_alloc();
        for (std::size_t q = 0; q < n; ++q)
          data[q][0] = data[q][1] = 0;
      }
      ~Spectrum() { fftw_free(data); }
      fftw_complex *data;
    };

    /** The signed index of frequency row j of n (FFTW's order: 0 ... n/2, then negative). */
    double signed_index(const unsigned int j, const unsigned int n)
    {
      return j <= n / 2 ? double(j) : double(j) - n;
    }

    /** SplitMix64's output function (Steele, Lea and Flood, 2014): a well-mixed 64-bit hash. */
    std::uint64_t mix(std::uint64_t x)
    {
      x += 0x9e3779b97f4a7c15ULL;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
      return x ^ (x >> 31);
    }

    /**
     * Two standard normal deviates (Box and Muller) for the frequency
     * (k1, k2), from the seed and the frequency alone: the same seed gives
     * the same coefficient at any number of points.
     */
    std::pair<double, double> gaussian_pair(const std::uint64_t seed, const long k1, const long k2)
    {
      const std::uint64_t key = mix(mix(mix(seed) ^ std::uint64_t(k1)) ^ std::uint64_t(k2));
      const auto uniform = [](const std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }; // [0, 1)
      const double u1 = 1 - uniform(mix(key)), u2 = uniform(mix(key + 1)); // u1 in (0, 1]
      const double r  = std::sqrt(-2 * std::log(u1));
      return {r * std::cos(2 * M_PI * u2), r * std::sin(2 * M_PI * u2)};
    }
  } // namespace

  void RandomSurfaceSettings::check() const
  {
    const auto require = [](const bool ok, const std::string &entry, const std::string &what) {
      if (!ok)
        throw InputError(section + entry + ": " + what);
    };
    require(size > 0, "Size", "must be > 0");
    require(points >= 4, "Points per side", "must be at least 4");
    require(hurst > 0 && hurst < 1, "Hurst exponent", "must lie strictly between 0 and 1 (a self-affine surface)");
    require(rms_height >= 0 && rms_slope >= 0, rms_height < 0 ? "RMS height" : "RMS slope", "must be >= 0");
    require((rms_height > 0) != (rms_slope > 0), "RMS height",
            "give exactly one of RMS height and RMS slope a value > 0 (the other 0): they set "
            "the same amplitude");
    const double shortest = 2 * size / points, lambda_r = rolloff_wavelength > 0 ? rolloff_wavelength : size;
    const double lambda_s = short_wavelength > 0 ? short_wavelength : shortest;
    require(rolloff_wavelength >= 0 && rolloff_wavelength <= size, "Roll-off wavelength",
            "must lie between 0 (the size) and Size: a period holds no longer wave");
    require(short_wavelength == 0 || short_wavelength >= shortest * (1 - 1e-12), "Short cut-off wavelength",
            "must be at least 2 Size / Points per side = " + std::to_string(shortest) +
              " (two points per wave), or 0 for that");
    require(lambda_s < lambda_r, "Short cut-off wavelength",
            "must be shorter than the roll-off wavelength (" + std::to_string(lambda_r) + ")");
  }

  SurfaceStatistics periodic_statistics(const HeightTable &table, const double size)
  {
    const unsigned int n = table.nx, columns = n / 2 + 1;
    std::vector<double> heights = table.values; // FFTW may use its input as scratch
    Spectrum            h(std::size_t(n) * columns);
    const fftw_plan     plan = fftw_plan_dft_r2c_2d(n, n, heights.data(), h.data, FFTW_ESTIMATE);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    // Parseval on the half spectrum: the columns 0 < i < n/2 stand for two frequencies.
    double height = 0, slope = 0;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < columns; ++i)
        {
          const double power = h.data[std::size_t(j) * columns + i][0] * h.data[std::size_t(j) * columns + i][0] +
                               h.data[std::size_t(j) * columns + i][1] * h.data[std::size_t(j) * columns + i][1];
          const double twice = (i == 0 || 2 * i == n) ? 1. : 2.;
          const double q     = 2 * M_PI / size * std::hypot(double(i), signed_index(j, n));
          height += twice * power, slope += twice * q * q * power;
        }
    const double cells = double(n) * n;
    return {std::sqrt(height) / cells, std::sqrt(slope) / cells};
  }

  HeightTable generate_random_surface(const RandomSurfaceSettings &s)
  {
    s.check();
    const unsigned int n = s.points, columns = n / 2 + 1;
    const double       q0 = 2 * M_PI / s.size;
    const double       q_r = 2 * M_PI / (s.rolloff_wavelength > 0 ? s.rolloff_wavelength : s.size);
    const double       q_s = 2 * M_PI / (s.short_wavelength > 0 ? s.short_wavelength : 2 * s.size / n);
    Spectrum           h(std::size_t(n) * columns);
    // Entry (k1, k2) of the table's transform is the surface's coefficient
    // times the phase of the first cell centre, x = -L/2 + L/(2N) along each
    // axis: the tables of any N sample the one surface the seed defines.
    const double first_centre = -0.5 * s.size + 0.5 * s.size / n;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < columns; ++i)
        {
          const double k2 = signed_index(j, n);
          const double q  = q0 * std::hypot(double(i), k2);
          // No mean, no Nyquist rows or columns (their derivative is not defined), nothing beyond q_s.
          if (q == 0 || 2 * i == n || 2 * std::abs(k2) == n || q > q_s * (1 + 1e-12))
            continue;
          const auto   [a, b]    = gaussian_pair(s.seed, long(i), long(k2));
          const double amplitude = std::pow(std::max(q, q_r) / q_r, -(1 + s.hurst)); // sqrt of C(q)
          const double phase     = q0 * (double(i) + k2) * first_centre;
          const double c = std::cos(phase), sn = std::sin(phase);
          h.data[std::size_t(j) * columns + i][0] = amplitude * (a * c - b * sn);
          h.data[std::size_t(j) * columns + i][1] = amplitude * (a * sn + b * c);
        }
    // Column 0 holds k1 = 0: Hermitian in k2 for the heights to be real.
    for (unsigned int j = n / 2 + 1; j < n; ++j)
      {
        h.data[std::size_t(j) * columns][0] = h.data[std::size_t(n - j) * columns][0];
        h.data[std::size_t(j) * columns][1] = -h.data[std::size_t(n - j) * columns][1];
      }
    HeightTable table{n, n, std::vector<double>(std::size_t(n) * n)};
    const fftw_plan plan = fftw_plan_dft_c2r_2d(n, n, h.data, table.values.data(), FFTW_ESTIMATE);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    const SurfaceStatistics statistics = periodic_statistics(table, s.size);
    const double scale = s.rms_height > 0 ? s.rms_height / statistics.rms_height : s.rms_slope / statistics.rms_slope;
    for (double &v : table.values)
      v *= scale;
    return table;
  }

  void register_random_surface(StampRegistry &registry)
  {
    registry.add({"random surface",
                  "a self-affine random surface made from its power spectrum (Stamp/Random surface)",
                  [](const StampParameters &, ParameterHandler &prm) {
                    prm.enter_subsection("Random surface");
                    RandomSurfaceSettings s;
                    s.size               = prm.get_double("Size");
                    s.points             = prm.get_integer("Points per side");
                    s.hurst              = prm.get_double("Hurst exponent");
                    s.rms_height         = prm.get_double("RMS height");
                    s.rms_slope          = prm.get_double("RMS slope");
                    s.rolloff_wavelength = prm.get_double("Roll-off wavelength");
                    s.short_wavelength   = prm.get_double("Short cut-off wavelength");
                    s.seed               = prm.get_integer("Seed");
                    prm.leave_subsection();
                    return make_height_table_stamp(generate_random_surface(s), s.size, s.size, "Stamp/Shape");
                  },
                  [](ParameterHandler &prm) {
                    using dealii::Patterns::Double;
                    prm.enter_subsection("Random surface");
                    prm.declare_entry("Size", "1", Double(),
                                      "[L] The side L of the square the surface covers, centred on "
                                      "the axis: one period of it (on a periodic half-space make it "
                                      "Body/Half-space/Grid side length).");
                    prm.declare_entry("Points per side", "64", dealii::Patterns::Integer(1, 16384),
                                      "[-] N: the heights are made at the centres of N x N equal "
                                      "cells (as many as the half-space grid's: taken as they are).");
                    prm.declare_entry("Hurst exponent", "0.8", Double(),
                                      "[-] H, between 0 and 1: the power spectrum falls as "
                                      "q^(-2 (1 + H)) between the roll-off and the short cut-off.");
                    prm.declare_entry("RMS height", "0", Double(),
                                      "[L] The heights' root-mean-square about their mean; give "
                                      "this or RMS slope, the other 0.");
                    prm.declare_entry("RMS slope", "0", Double(),
                                      "[-] The root-mean-square of |grad h| (spectral); give this "
                                      "or RMS height, the other 0.");
                    prm.declare_entry("Roll-off wavelength", "0", Double(),
                                      "[L] Longer waves than this have the spectrum's plateau; 0: "
                                      "Size (no plateau).");
                    prm.declare_entry("Short cut-off wavelength", "0", Double(),
                                      "[L] No shorter waves than this; 0: 2 Size / Points per side, "
                                      "the shortest the points hold.");
                    prm.declare_entry("Seed", "1", dealii::Patterns::Integer(0),
                                      "The random numbers' seed: a seed gives the same surface on "
                                      "every machine (parameters.prm keeps it, so a run repeats).");
                    prm.leave_subsection();
                  }});
  }
} // namespace dualcontact
