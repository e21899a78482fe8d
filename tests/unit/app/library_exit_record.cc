// A library that calls exit() in the middle of a run (ML does when an
// allocation fails) still leaves summary.json. Each case runs in a child
// process: with the record armed and the address space all but used up,
// exit(1) ends the child with status 7 and a summary saying out of memory;
// armed with memory to spare, with status 1 and "ended by a library"; once
// the record is gone (the run returned), exit(0) stays 0 and writes nothing.

#include "../check.h"

#include <dualcontact/app/failure_record.h>
#include <dualcontact/base/input_error.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

using namespace dualcontact;

namespace
{
  enum class Case { exhausted, spare, disarmed };

  /** Use up the address space but for a few megabytes: allocations until one fails. */
  void exhaust_memory()
  {
    rlimit limit{};
    getrlimit(RLIMIT_AS, &limit);
    limit.rlim_cur = 1536ul << 20; // 1.5 GB, of which the test uses all it can
    setrlimit(RLIMIT_AS, &limit);
    std::vector<void *> held;
    held.reserve(4096);
    for (std::size_t chunk = 64ul << 20; chunk >= (1ul << 20);)
      if (void *p = std::malloc(chunk))
        held.push_back(p);
      else
        chunk /= 2;
    // As a large request that failed leaves room behind it: a few megabytes
    // for the record to be written in.
    for (int i = 0; i < 8 && !held.empty(); ++i)
      std::free(held.back()), held.pop_back();
  }

  /** The child's exit status and its directory's summary.json ("" if none). */
  std::pair<int, std::string> run_child(const Case c, const std::string &directory)
  {
    std::filesystem::remove_all(directory);
    const pid_t pid = fork();
    if (pid == 0)
      {
        CommandLine cl;
        cl.scene_file = "scene.prm";
        {
          const LibraryExitRecord record(directory, cl);
          if (c == Case::exhausted)
            exhaust_memory();
          if (c != Case::disarmed)
            std::exit(1); // as ML's allocation failure does
        }
        std::exit(0);
      }
    int status = 0;
    waitpid(pid, &status, 0);
    std::ifstream      in(directory + "/summary.json");
    std::ostringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
  }
} // namespace

int main()
{
  const std::string dir = std::filesystem::temp_directory_path() / ("library_exit_" + std::to_string(getpid()));

  const auto [exhausted, summary_exhausted] = run_child(Case::exhausted, dir + "/a");
  CHECK(exhausted == ExitCode::out_of_memory);
  CHECK(summary_exhausted.find("\"exit_status\": 7") != std::string::npos);
  CHECK(summary_exhausted.find("out of memory inside a library") != std::string::npos);

  const auto [spare, summary_spare] = run_child(Case::spare, dir + "/b");
  CHECK(spare == ExitCode::internal_error);
  CHECK(summary_spare.find("\"exit_status\": 1") != std::string::npos);
  CHECK(summary_spare.find("ended by a library") != std::string::npos);

  const auto [disarmed, summary_disarmed] = run_child(Case::disarmed, dir + "/c");
  CHECK(disarmed == 0);
  CHECK(summary_disarmed.empty());

  std::filesystem::remove_all(dir);
  return test::finish();
}
