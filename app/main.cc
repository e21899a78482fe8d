/**
 * @file
 * @brief The dualcontact executable: command line, scene, run, and one clear
 * message with a distinct exit status when anything goes wrong, on every rank.
 */

#include <dualcontact/parameters/command_line.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/app/failure_record.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/base/version.h>
#include <dualcontact/engine/fem/mesh.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/summary_schema.h>

#include <deal.II/base/mpi.h>

#include <iomanip>
#include <iostream>
#include <new>

namespace
{
  /**
   * --check: the scene parsed, and a finite body's mesh made (an imported
   * one read) and checked, its size estimated: what fails before the solve
   * fails here. Throws an InputError.
   */
  void check_scene(const dualcontact::CommandLine &cl, const dualcontact::SceneParameters &scene,
                   const dualcontact::EntryLocator &locate, MPI_Comm comm)
  {
    using namespace dualcontact;
    const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    if (scene.body.engine == Engine::finite_element)
      {
        const auto            &fe = scene.body.fe;
        const MeshContext      context = mesh_context(scene, cl.scene_file, locate);
        const BodySizeEstimate e = fe.dimension == 2 ? check_body_mesh<2>(fe, context, comm) :
                                                       check_body_mesh<3>(fe, context, comm);
        if (root)
          std::cout << std::setprecision(3) << "dualcontact: the body: about " << e.cells << " cells, "
                    << e.dofs << " dofs and " << std::fixed << std::setprecision(0) << e.megabytes
                    << " MB (estimated)\n";
      }
    if (root)
      std::cout << "dualcontact: " << cl.scene_file << ": the scene is valid\n";
  }

  /** Bad input: every rank got the same, rank 0 says so and records it. */
  int refuse(const std::string &message, const dualcontact::CommandLine &cl,
             dealii::ParameterHandler &prm, const bool root)
  {
    using namespace dualcontact;
    if (root)
      {
        std::cerr << "dualcontact: error: " << message << std::endl;
        write_failure_record(directory_of_failed_run(cl, prm), cl, ExitCode::bad_input, message);
      }
    return ExitCode::bad_input;
  }

  /** Any rank may run out of memory: it speaks for itself and stops the others. */
  int out_of_memory(const dualcontact::CommandLine &cl, dealii::ParameterHandler &prm, MPI_Comm comm)
  {
    using namespace dualcontact;
    const std::string message = "out of memory on rank " +
                                std::to_string(dealii::Utilities::MPI::this_mpi_process(comm)) +
                                ": the run needed more than the machine (or ulimit -v) gives; "
                                "use a coarser grid or mesh";
    std::cerr << "dualcontact: error: " << message << std::endl;
    write_failure_record(directory_of_failed_run(cl, prm), cl, ExitCode::out_of_memory, message);
    if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
      MPI_Abort(comm, ExitCode::out_of_memory);
    return ExitCode::out_of_memory;
  }
} // namespace

int main(int argc, char **argv)
{
  using namespace dualcontact;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm comm = MPI_COMM_WORLD;
  const bool     root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  remove_temporaries_on_signals();

  // Every rank reads the same input and so fails in the same way: each one
  // returns the same status, and only rank 0 speaks.
  CommandLine      cl;
  ParameterHandler prm;
  try
    {
      cl = parse_command_line(argc, argv);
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
      if (cl.summary_schema)
        {
          if (root)
            print_summary_schema(std::cout);
          return ExitCode::converged;
        }
      SceneParameters scene;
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
          check_scene(cl, scene, locate, comm);
          return ExitCode::converged;
        }
      return run_scene(cl, scene, prm, locate, comm);
    }
  catch (const InputError &e)
    {
      return refuse(e.what(), cl, prm, root);
    }
  catch (const std::bad_alloc &)
    {
      return out_of_memory(cl, prm, comm);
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
