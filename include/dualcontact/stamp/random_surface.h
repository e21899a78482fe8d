#pragma once

/**
 * @file
 * @brief A self-affine random surface made from its power spectrum: the
 * heights of Stamp/Shape = random surface (doc/halfspace.md).
 *
 * The surface is periodic on a square of side L, sampled at N x N cell
 * centres. Its isotropic power spectrum is flat up to the roll-off
 * wavenumber q_r = 2 pi / lambda_r, falls as q^(-2 (1 + H)) from there to
 * the short cut-off q_s = 2 pi / lambda_s, and is zero beyond (H the Hurst
 * exponent). Each Fourier coefficient is a complex Gaussian of that
 * variance; the heights are then scaled to the rms height or the rms slope
 * asked for. Each coefficient's random numbers are a hash (SplitMix64) of
 * the seed and its frequency, made Gaussian here: a seed gives the same
 * surface on every machine and at every number of points (the tables of
 * any N sample one surface, for the waves they hold).
 */

#include <dualcontact/stamp/height_table.h>

#include <cstdint>

namespace dualcontact
{
  struct RandomSurfaceSettings
  {
    double        size               = 1; ///< L [L], the period
    unsigned int  points             = 64; ///< N per side
    double        hurst              = 0.8; ///< H, in (0, 1)
    double        rms_height         = 0; ///< [L]; exactly one of the two is > 0
    double        rms_slope          = 0; ///< [-]
    double        rolloff_wavelength = 0; ///< lambda_r [L]; 0: L (no roll-off)
    double        short_wavelength   = 0; ///< lambda_s [L]; 0: 2 L / N (the grid's shortest)
    std::uint64_t seed               = 1;

    /** @brief Refuses a setting out of range (InputError naming the Stamp/Random surface entry). */
    void check() const;
  };

  /** @brief rms height and rms slope |grad h| of a periodic table on a square of side @p size (spectral). */
  struct SurfaceStatistics
  {
    double rms_height, rms_slope;
  };
  SurfaceStatistics periodic_statistics(const HeightTable &table, double size);

  /** @brief The surface the settings describe (zero mean). */
  HeightTable generate_random_surface(const RandomSurfaceSettings &settings);
} // namespace dualcontact
