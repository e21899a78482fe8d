// A program of one's own on dualcontact's library: it reads a scene as the
// dualcontact executable does, then solves it at half its depth and at its
// depth, each run into its own folder with the usual results.
#include <dualcontact/app/run_scene.h>
#include <dualcontact/parameters/command_line.h>

#include <deal.II/base/mpi.h>

#include <algorithm>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dualcontact::CommandLine                 command_line = dualcontact::parse_command_line(argc, argv);
  dealii::ParameterHandler                 prm;
  dualcontact::SceneParameters             scene;
  const auto locate = dualcontact::read_scene(command_line, prm, scene);
  const double depth = scene.loading.depth;
  int          status = 0;
  for (const double fraction : {0.5, 1.})
    {
      scene.loading.depth           = fraction * depth;
      command_line.output_directory = "depth_study_" + std::to_string(int(100 * fraction));
      status = std::max(status, dualcontact::run_scene(command_line, scene, prm, locate, MPI_COMM_WORLD));
    }
  return status;
}
