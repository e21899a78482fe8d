#pragma once

/**
 * @file
 * @brief Body/Half-space: the square grid that carries [B].
 */

#include <dualcontact/base/choice.h>
#include <dualcontact/base/input_error.h>

#include <dualcontact/engine/halfspace/influence_operator.h>

#include <deal.II/base/parameter_handler.h>

namespace dualcontact
{
  enum class InfluenceApplication
  {
    automatic, ///< dense for M <= 8, fft otherwise
    dense,
    fft
  };
  inline const Choices<InfluenceApplication> influence_application_choices{
    {{"automatic", InfluenceApplication::automatic},
     {"dense", InfluenceApplication::dense},
     {"fft", InfluenceApplication::fft}}};

  struct HalfSpaceParameters
  {
    double               grid_side; ///< l [L]
    unsigned int         grid_cells; ///< M
    InfluenceApplication influence_application;
    FftPlanning          fft_planning;
    unsigned int         fft_threads; ///< FFTW threads per transform
    /** Boundary = periodic: the grid is one period of a surface repeating in x1 and x2. */
    bool                 periodic = false;

    /** @brief Whether [B] is applied by FFT on this grid (always on a periodic one). */
    bool use_fft() const
    {
      return periodic || influence_application == InfluenceApplication::fft ||
             (influence_application == InfluenceApplication::automatic && grid_cells > 8);
    }

    /** @brief Declared inside subsection Body. */
    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm, const EntryLocator &locate);
  };
} // namespace dualcontact
