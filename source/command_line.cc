#include <dualcontact/command_line.h>
#include <dualcontact/input_error.h>

#include <fstream>
#include <set>

namespace dualcontact
{
  std::string usage()
  {
    return "Usage: dualcontact [options] SCENE.prm\n"
           "\n"
           "Solve the contact problem the scene file describes.\n"
           "\n"
           "Options:\n"
           "  --output DIR                 write results into DIR (default: the\n"
           "                               scene's Output/Directory, else\n"
           "                               output/<scene name>)\n"
           "  --set \"Subsection/Entry=value\"\n"
           "                               override an entry of the scene file;\n"
           "                               repeatable, applied in order\n"
           "  --print-parameters [prm|json]\n"
           "                               print every entry with its default,\n"
           "                               unit, allowed values and description\n"
           "  --check                      validate the scene and exit\n"
           "  --help                       this text\n"
           "\n"
           "Exit status: 0 converged, 2 bad input, 3 not converged within the\n"
           "iteration cap, 4 diverged, 5 a linear solve failed, 1 internal error.\n";
  }

  CommandLine parse_command_line(int argc, char **argv)
  {
    CommandLine cl;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        auto              next = [&](const std::string &what) {
          if (i + 1 >= argc)
            throw InputError("command line: option '" + arg + "' needs " + what);
          return std::string(argv[++i]);
        };
        if (arg == "--help" || arg == "-h")
          cl.help = true;
        else if (arg == "--check")
          cl.check_only = true;
        else if (arg == "--output")
          cl.output_directory = next("a directory");
        else if (arg == "--set")
          {
            const std::string assignment = next("\"Subsection/Entry=value\"");
            const auto        eq         = assignment.find('=');
            if (eq == std::string::npos || eq == 0)
              throw InputError("command line: --set '" + assignment +
                               "' is not of the form \"Subsection/Entry=value\"");
            auto trim = [](std::string s) {
              const auto b = s.find_first_not_of(" \t");
              const auto e = s.find_last_not_of(" \t");
              return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
            };
            cl.overrides.emplace_back(trim(assignment.substr(0, eq)),
                                      trim(assignment.substr(eq + 1)));
          }
        else if (arg == "--print-parameters")
          {
            cl.print_parameters = "prm";
            if (i + 1 < argc &&
                (std::string(argv[i + 1]) == "prm" || std::string(argv[i + 1]) == "json"))
              cl.print_parameters = argv[++i];
          }
        else if (!arg.empty() && arg[0] == '-')
          throw InputError("command line: unknown option '" + arg + "' (see --help)");
        else if (cl.scene_file.empty())
          cl.scene_file = arg;
        else
          throw InputError("command line: more than one scene file ('" +
                           cl.scene_file + "', '" + arg + "')");
      }
    if (cl.scene_file.empty() && !cl.help && cl.print_parameters.empty())
      throw InputError("command line: no scene file given (see --help)");
    return cl;
  }

  namespace
  {
    /** Split "A/B/Entry" into its subsections and the entry name. */
    std::pair<std::vector<std::string>, std::string>
    split_path(const std::string &path)
    {
      std::vector<std::string> parts;
      for (std::size_t start = 0;;)
        {
          const auto slash = path.find('/', start);
          parts.push_back(path.substr(start, slash - start));
          if (slash == std::string::npos)
            break;
          start = slash + 1;
        }
      const std::string entry = parts.back();
      parts.pop_back();
      return {parts, entry};
    }
  } // namespace

  void read_scene(const CommandLine &cl, ParameterHandler &prm,
                  SceneParameters &scene)
  {
    SceneParameters::declare(prm);

    {
      std::ifstream probe(cl.scene_file);
      if (!probe)
        throw InputError(cl.scene_file + ": cannot open the scene file for reading");
    }
    try
      {
        prm.parse_input(cl.scene_file, "", /*skip_undefined=*/false,
                        /*assert_mandatory_entries_are_found=*/false);
      }
    catch (const std::exception &e)
      {
        throw InputError(describe_parse_error(cl.scene_file, e));
      }

    std::set<std::string> overridden;
    for (const auto &[path, value] : cl.overrides)
      {
        const auto [sections, entry] = split_path(path);
        unsigned int entered         = 0;
        try
          {
            for (const auto &s : sections)
              {
                prm.enter_subsection(s);
                ++entered;
              }
            // get() throws for an undeclared entry, set() for a bad value.
            prm.get(entry);
            prm.set(entry, value);
          }
        catch (const std::exception &)
          {
            for (; entered > 0; --entered)
              prm.leave_subsection();
            // Distinguish an unknown entry from a value its pattern rejects.
            bool known = true;
            try
              {
                for (const auto &s : sections)
                  prm.enter_subsection(s), ++entered;
                prm.get(entry);
              }
            catch (const std::exception &)
              {
                known = false;
              }
            for (; entered > 0; --entered)
              prm.leave_subsection();
            if (!known)
              throw InputError("--set '" + path + "=" + value + "': entry '" + path +
                               "' is unknown (see --print-parameters)");
            throw InputError("--set '" + path + "=" + value + "': entry '" + path +
                             "': value '" + value + "' is not allowed (see --print-parameters)");
          }
        for (; entered > 0; --entered)
          prm.leave_subsection();
        overridden.insert(path);
      }

    const std::string file = cl.scene_file;
    scene.parse(prm, [&](const std::string &entry) {
      if (overridden.count(entry))
        return std::string("--set");
      return locate_entry(file, entry);
    });
  }
} // namespace dualcontact
