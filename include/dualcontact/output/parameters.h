#pragma once

/**
 * @file
 * @brief The Output subsection: where results go and which are written.
 */

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace dualcontact
{
  struct OutputParameters
  {
    std::string               directory; ///< empty: output/<scene name>
    std::vector<unsigned int> profile_iterations; ///< iterations whose profiles are kept
    std::vector<unsigned int> field_iterations; ///< iterations whose VTU fields are kept
    bool                      write_vtu;
    bool                      print_timings;
    double                    progress_interval; ///< [s] between progress lines
    unsigned int              spectrum_steps; ///< Lanczos steps of the spectrum measure; 0 none
    double                    checkpoint_interval; ///< [s] between checkpoints; 0 every iteration, < 0 never


    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace dualcontact
