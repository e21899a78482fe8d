#include <dualcontact/base/input_error.h>
#include <dualcontact/output/files.h>

#include <deal.II/base/data_out_base.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <csignal>
#include <cstring>
#include <cerrno>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace dualcontact
{
  namespace
  {
    // The temporary being written, for the signal handler: a plain buffer,
    // since unlink() of it is all a handler may safely do.
    char temporary_in_progress[4096] = "";

    extern "C" void remove_temporary_and_reraise(const int signal)
    {
      if (temporary_in_progress[0] != '\0')
        ::unlink(temporary_in_progress);
      std::signal(signal, SIG_DFL);
      std::raise(signal);
    }
  } // namespace

  void remove_temporaries_on_signals()
  {
    for (const int signal : {SIGTERM, SIGINT, SIGHUP})
      std::signal(signal, remove_temporary_and_reraise);
  }

  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write)
  {
    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    std::strncpy(temporary_in_progress, temporary.c_str(), sizeof(temporary_in_progress) - 1);
    std::string problem;
    try
      {
        std::ofstream out(temporary);
        if (!out)
          problem = "cannot be created";
        else
          {
            write(out);
            out.flush();
            if (!out)
              problem = "could not be written whole (disk full?)";
          }
      }
    catch (const std::exception &)
      {
        // The writer's own exception (deal.II's spans a screen, with a stack
        // trace) says no more than this.
        problem = "could not be written whole (disk full?)";
      }
    std::error_code ignored;
    if (problem.empty())
      {
        std::filesystem::rename(temporary, path, ignored);
        if (ignored)
          problem = "could not be renamed into place (" + ignored.message() + ")";
      }
    if (!problem.empty())
      std::filesystem::remove(temporary, ignored);
    temporary_in_progress[0] = '\0';
    if (!problem.empty())
      throw OutputError("'" + path + "' " + problem);
  }

  void prepare_output_directory(const std::string &directory, const std::string &origin)
  {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    const std::string probe = directory + "/.dualcontact-write-test";
    std::ofstream     out(probe);
    if (error || !out)
      throw InputError(origin + ": output directory '" + directory +
                       "' cannot be created or written" +
                       (error ? " (" + error.message() + ")" : std::string()));
    out.close();
    std::filesystem::remove(probe, error);
  }

  void lock_output_directory(const std::string &directory)
  {
    // flock: the kernel lets go when the process ends, however it ends, so a
    // killed run leaves no lock that must be removed by hand. The descriptor
    // stays open for the life of the process, and a second call for the
    // same directory (a failure record after the run began) keeps it.
    static std::vector<std::filesystem::path> held;
    std::error_code                           ignored;
    const auto canonical = std::filesystem::weakly_canonical(directory, ignored);
    if (std::find(held.begin(), held.end(), canonical) != held.end())
      return;
    const std::string path = directory + "/" + lock_file_name();
    const int         fd   = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError("output directory '" + directory + "': cannot create " + lock_file_name() +
                       " (" + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
      {
        char       holder[32] = "";
        const auto n          = ::pread(fd, holder, sizeof(holder) - 1, 0);
        holder[n > 0 ? n : 0] = '\0';
        ::close(fd);
        throw InputError("output directory '" + directory +
                         "' is in use by another dualcontact run (process id " +
                         std::string(n > 0 ? holder : "unknown") +
                         "); wait for it to end, or give another --output");
      }
    held.push_back(canonical);
    const std::string pid = std::to_string(::getpid());
    // The process id is for the message of a run refused; the lock holds without it.
    [[maybe_unused]] const bool written =
      ::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.c_str(), pid.size(), 0) == ssize_t(pid.size());
  }

  const char *lock_file_name()
  {
    return ".dualcontact.lock";
  }

  unsigned int remove_earlier_results(const std::string &directory)
  {
    static const std::regex ours(
      "(history\\.csv|log\\.txt|parameters\\.prm|input\\.(prm|json)|summary\\.json|"
      "profile_(final|across|iteration_[0-9]+)\\.csv|surface(_points\\.csv|\\.vt[iu])|"
      "surface_(iteration|point)_[0-9]+\\.vt[iu]|fields\\.pvd|checkpoint\\.txt|sweep\\.(csv|svg)|"
      "volume_(iteration_|point_)?[0-9]+(\\.[0-9]+\\.vtu|\\.pvtu))");
    unsigned int    removed = 0;
    std::error_code error;
    for (const auto &entry : std::filesystem::directory_iterator(directory, error))
      if (entry.is_regular_file(error) &&
          std::regex_match(entry.path().filename().string(), ours) &&
          std::filesystem::remove(entry.path(), error))
        ++removed;
    return removed;
  }

  namespace
  {
    std::string numbered(const std::string &word, const unsigned int n)
    {
      std::ostringstream name;
      name << word << "_" << std::setw(4) << std::setfill('0') << n;
      return name.str();
    }
  } // namespace

  std::string iteration_stem(const std::string &prefix, const unsigned int n)
  {
    return prefix + "_" + field_label_of_iteration(n);
  }

  std::string field_label_of_iteration(const unsigned int n)
  {
    return numbered("iteration", n);
  }

  std::string field_label_of_sweep_point(const unsigned int n)
  {
    return numbered("point", n);
  }

  void write_pvd_record(const std::string &path, const std::vector<std::pair<double, std::string>> &files)
  {
    write_file_atomically(path, [&](std::ostream &out) { dealii::DataOutBase::write_pvd_record(out, files); });
  }

  void write_csv(const std::string &path, const Columns &columns)
  {
    write_file_atomically(path, [&](std::ostream &out) {
      for (unsigned int c = 0; c < columns.size(); ++c)
        out << columns[c].first << (c + 1 < columns.size() ? "," : "\n");
      const std::size_t rows = columns.empty() ? 0 : columns[0].second.size();
      out << std::setprecision(10);
      // A signed zero would read as "-0": written as 0.
      for (std::size_t r = 0; r < rows; ++r)
        for (unsigned int c = 0; c < columns.size(); ++c)
          out << (columns[c].second[r] == 0 ? 0. : columns[c].second[r]) << (c + 1 < columns.size() ? "," : "\n");
    });
  }

} // namespace dualcontact
