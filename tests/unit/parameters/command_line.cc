// The command line: --print-parameters takes "prm" and "json" as formats
// even in a folder that holds a directory of that name (the project's top,
// with its prm/ scenes), reads a scene file after it as the scene, and
// refuses another bare word as an unknown format.

#include <dualcontact/base/input_error.h>
#include <dualcontact/parameters/command_line.h>

#include <filesystem>
#include <vector>

#include "../check.h"

using namespace dualcontact;

namespace
{
  CommandLine parse(std::vector<std::string> words)
  {
    words.insert(words.begin(), "dualcontact");
    std::vector<char *> argv;
    for (auto &w : words)
      argv.push_back(w.data());
    return parse_command_line(int(argv.size()), argv.data());
  }
} // namespace

int main()
{
  const auto top = std::filesystem::temp_directory_path() / "dualcontact_command_line_test";
  std::filesystem::create_directories(top / "prm");
  std::filesystem::create_directories(top / "json");
  std::filesystem::current_path(top);

  const CommandLine prm = parse({"--print-parameters", "prm"});
  CHECK(prm.print_parameters == "prm" && prm.scene_file.empty());
  const CommandLine json = parse({"--print-parameters", "json"});
  CHECK(json.print_parameters == "json" && json.scene_file.empty());
  const CommandLine scene = parse({"--print-parameters", "prm/ball.prm"});
  CHECK(scene.print_parameters == "prm" && scene.scene_file == "prm/ball.prm");
  const CommandLine bare = parse({"--print-parameters"});
  CHECK(bare.print_parameters == "prm" && bare.scene_file.empty());

  bool refused = false;
  try
    {
      parse({"--print-parameters", "yaml"});
    }
  catch (const InputError &e)
    {
      refused = std::string(e.what()).find("unknown format") != std::string::npos;
    }
  CHECK(refused);

  std::filesystem::current_path(std::filesystem::temp_directory_path());
  std::filesystem::remove_all(top);
  return test::finish();
}
