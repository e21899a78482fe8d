#include <dualcontact/base/input_error.h>
#include <dualcontact/output/files.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <unistd.h>

namespace dualcontact
{
  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write)
  {
    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    {
      std::ofstream out(temporary);
      if (!out)
        throw std::runtime_error("cannot write '" + temporary + "'");
      write(out);
      out.flush();
      if (!out)
        throw std::runtime_error("writing '" + temporary + "' failed");
    }
    std::filesystem::rename(temporary, path);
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

  void write_csv(const std::string &path, const Columns &columns)
  {
    write_file_atomically(path, [&](std::ostream &out) {
      for (unsigned int c = 0; c < columns.size(); ++c)
        out << columns[c].first << (c + 1 < columns.size() ? "," : "\n");
      const std::size_t rows = columns.empty() ? 0 : columns[0].second.size();
      out << std::setprecision(10);
      for (std::size_t r = 0; r < rows; ++r)
        for (unsigned int c = 0; c < columns.size(); ++c)
          out << columns[c].second[r] << (c + 1 < columns.size() ? "," : "\n");
    });
  }

} // namespace dualcontact
