#pragma once

/**
 * @file
 * @brief Solve a scene and write its results: what the executable does after
 * the command line and the parameter file have been read.
 */

#include <dualcontact/parameters/command_line.h>

#include <mpi.h>

namespace dualcontact
{
  /**
   * @brief Run @p scene, writing into the output directory; returns the exit
   * status (base/input_error.h, ExitCode). Throws InputError for an output
   * directory that cannot be written.
   */
  int run_scene(const CommandLine &command_line, const SceneParameters &scene,
                const ParameterHandler &prm, const EntryLocator &locate,
                MPI_Comm communicator);

  /**
   * @brief The directory results go to: --output, else @p scene_directory
   * (the scene's Output/Directory), else output/<scene name>.
   */
  std::string output_directory(const CommandLine &command_line, const std::string &scene_directory);
} // namespace dualcontact
