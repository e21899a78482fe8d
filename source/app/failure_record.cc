#include <dualcontact/app/failure_record.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/base/version.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/summary.h>

#include <filesystem>

namespace dualcontact
{
  std::string directory_of_failed_run(const CommandLine &cl, ParameterHandler &prm)
  {
    if (cl.scene_file.empty() || cl.check_only || !cl.print_parameters.empty() ||
        !cl.resume_directory.empty())
      return "";
    std::string scene_directory;
    try
      {
        prm.enter_subsection("Output");
        scene_directory = prm.get("Directory");
        prm.leave_subsection();
      }
    catch (...)
      {
        // Not declared yet: the scene failed before its entries were.
      }
    return output_directory(cl, scene_directory);
  }

  void write_failure_record(const std::string &directory, const CommandLine &cl, const int status,
                            const std::string &message)
  {
    if (directory.empty())
      return;
    try
      {
        std::error_code error;
        std::filesystem::create_directories(directory, error);
        lock_output_directory(directory);
        Summary          summary;
        const BuildInfo &build = build_info();
        summary.add("version", build.version);
        summary.add("git_revision", build.git_revision);
        summary.add("command_line", cl.invocation);
        summary.add("scene_file", std::filesystem::absolute(cl.scene_file).string());
        summary.add("converged", false);
        summary.add("exit_status", long(status));
        summary.add("stop_reason", status == ExitCode::bad_input ? "refused: bad input" : "out of memory");
        summary.add("error", message);
        write_file_atomically(directory + "/summary.json", [&](std::ostream &o) { summary.write_json(o); });
      }
    catch (const std::exception &)
      {
        // Held by another run, or not writable: nothing more to be done.
      }
  }
} // namespace dualcontact
