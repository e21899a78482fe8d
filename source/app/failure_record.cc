#include <dualcontact/app/failure_record.h>
#include <dualcontact/app/run_scene.h>
#include <dualcontact/base/memory.h>
#include <dualcontact/base/version.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/summary.h>
#include <dualcontact/output/summary_schema.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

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
        summary.add("stop_reason", status == ExitCode::bad_input     ? "refused: bad input" :
                                   status == ExitCode::out_of_memory ? "out of memory" :
                                                                       "ended by a library");
        summary.add("error", message);
        write_file_atomically(directory + "/summary.json", [&](std::ostream &o) { summary.write_json(o); });
      }
    catch (const std::exception &)
      {
        // Held by another run, or not writable: nothing more to be done.
      }
  }

  namespace
  {
    /** The armed record (one run per process); empty when disarmed. */
    struct ArmedRecord
    {
      bool        armed = false;
      std::string directory;
      CommandLine command_line;
    };

    ArmedRecord &armed_record()
    {
      static ArmedRecord record;
      return record;
    }

    extern "C" void record_library_exit()
    {
      ArmedRecord &record = armed_record();
      if (!record.armed)
        return;
      record.armed      = false;
      const bool memory = memory_nearly_exhausted();
      const int  status = memory ? ExitCode::out_of_memory : ExitCode::internal_error;
      const std::string message =
        memory ? "out of memory inside a library (Trilinos), which ended the process (its own "
                 "message is above): use a coarser mesh, or more memory" :
                 "a library (Trilinos) ended the process during the run (its own message is above)";
      std::cerr << "dualcontact: error: " << message << std::endl;
      write_failure_record(record.directory, record.command_line, status, message);
      std::_Exit(status);
    }
  } // namespace

  LibraryExitRecord::LibraryExitRecord(const std::string &directory, const CommandLine &cl)
  {
    // exit() destroys the function-local statics made after a handler was
    // registered before it calls that handler: make those the record uses first.
    armed_record();
    build_info();
    summary_schema(), summary_sections(), summary_warning_codes();
    static const bool registered = std::atexit(record_library_exit) == 0;
    armed_record() = {registered, directory, cl};
  }

  LibraryExitRecord::~LibraryExitRecord()
  {
    armed_record().armed = false;
  }
} // namespace dualcontact
