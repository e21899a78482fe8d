/**
 * @file
 * @brief The dualcontact executable: command line, scene, run, and one clear
 * message with a distinct exit status when anything goes wrong, on every rank.
 */

#include <dualcontact/parameters/command_line.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/base/version.h>
#include <dualcontact/output/files.h>

#include <deal.II/base/mpi.h>

#include <iostream>

int main(int argc, char **argv)
{
  using namespace dualcontact;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm comm = MPI_COMM_WORLD;
  const bool     root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  remove_temporaries_on_signals();

  // Every rank reads the same input and so fails in the same way: each one
  // returns the same status, and only rank 0 speaks.
  try
    {
      const CommandLine cl = parse_command_line(argc, argv);
      if (cl.help)
        {
          if (root)
            std::cout << usage();
          return ExitCode::converged;
        }
      if (cl.version)
        {
          if (root)
            std::cout << version_line() << "\n";
          return ExitCode::converged;
        }
      ParameterHandler prm;
      SceneParameters  scene;
      if (!cl.print_parameters.empty() && cl.scene_file.empty())
        {
          SceneParameters::declare(prm);
          if (root)
            prm.print_parameters(std::cout, cl.print_parameters == "json" ?
                                              ParameterHandler::JSON :
                                              ParameterHandler::PRM);
          return ExitCode::converged;
        }
      const EntryLocator locate = read_scene(cl, prm, scene);
      if (!cl.print_parameters.empty())
        {
          if (root)
            prm.print_parameters(std::cout, cl.print_parameters == "json" ?
                                              ParameterHandler::JSON :
                                              ParameterHandler::PRM);
          return ExitCode::converged;
        }
      if (cl.check_only)
        {
          if (root)
            std::cout << "dualcontact: " << cl.scene_file << ": the scene is valid\n";
          return ExitCode::converged;
        }
      return run_scene(cl, scene, prm, locate, comm);
    }
  catch (const InputError &e)
    {
      if (root)
        std::cerr << "dualcontact: error: " << e.what() << std::endl;
      return ExitCode::bad_input;
    }
  catch (const std::exception &e)
    {
      // Not the user's fault: say so, and stop every rank.
      std::cerr << "dualcontact: internal error on rank "
                << dealii::Utilities::MPI::this_mpi_process(comm) << ": " << e.what()
                << std::endl;
      MPI_Abort(comm, ExitCode::internal_error);
      return ExitCode::internal_error;
    }
}
