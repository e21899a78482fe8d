#include <dualcontact/parameters/command_line.h>
#include <dualcontact/base/startup_text.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/parameters/json_scene.h>
#include <dualcontact/parameters/magnitudes.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <fstream>
#include <set>
#include <sstream>

namespace dualcontact
{
  std::string usage()
  {
    return usage_text();
  }

  namespace
  {
    /**
     * The format after --print-parameters at argv[i] (prm by default),
     * moving @p i past it: "prm" and "json" are formats even where a folder
     * of that name exists (the project's own prm/); another bare word is a
     * format too unless it names a file (a scene file has a '.' or a '/'),
     * and one that is neither prm nor json is refused.
     */
    std::string print_format(int &i, const int argc, char **argv)
    {
      const std::string word   = i + 1 < argc ? argv[i + 1] : "";
      const bool        format = word == "prm" || word == "json";
      if (!format && (word.empty() || word[0] == '-' || word.find_first_of("./") != std::string::npos ||
                      std::filesystem::exists(word)))
        return "prm";
      if (!format)
        throw InputError("command line: --print-parameters '" + word + "': unknown format (prm or json)");
      ++i;
      return word;
    }
  } // namespace

  CommandLine parse_command_line(int argc, char **argv)
  {
    CommandLine cl;
    for (int i = 0; i < argc; ++i)
      cl.invocation += (i > 0 ? " " : "") + std::string(argv[i]);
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
        else if (arg == "--version")
          cl.version = true;
        else if (arg == "--summary-schema")
          cl.summary_schema = true;
        else if (arg == "--check")
          cl.check_only = true;
        else if (arg == "--output")
          cl.output_directory = next("a directory");
        else if (arg == "--resume")
          cl.resume_directory = next("the output directory of the run to resume");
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
            cl.print_parameters = print_format(i, argc, argv);
          }
        else if (!arg.empty() && arg[0] == '-')
          throw InputError("command line: unknown option '" + arg + "' (see --help)");
        else if (cl.scene_file.empty())
          cl.scene_file = arg;
        else
          throw InputError("command line: more than one scene file ('" +
                           cl.scene_file + "', '" + arg + "')");
      }
    if (!cl.resume_directory.empty())
      {
        const std::string dir = cl.resume_directory;
        if (!cl.scene_file.empty())
          throw InputError("command line: --resume " + dir + " takes its scene from " + dir +
                           "/parameters.prm; give no scene file ('" + cl.scene_file + "')");
        if (!cl.output_directory.empty())
          throw InputError("command line: --resume " + dir + " writes into " + dir +
                           "; --output cannot be given with it");
        if (!std::filesystem::is_regular_file(dir + "/parameters.prm"))
          throw InputError("command line: --resume " + dir + ": " + dir +
                           "/parameters.prm is missing, so it is no output directory of dualcontact");
        cl.scene_file       = dir + "/parameters.prm";
        cl.output_directory = dir;
      }
    if (cl.scene_file.empty() && !cl.help && !cl.version && !cl.summary_schema &&
        cl.print_parameters.empty())
      throw InputError("command line: no scene file given (see --help)");
    return cl;
  }

  namespace
  {
    /** Split "A/B/Entry" into its subsections and the entry name. */
    std::pair<std::vector<std::string>, std::string>
    split_path(const std::string &path)
    {
      std::vector<std::string> parts = split_entry_path(path);
      const std::string        entry = parts.back();
      parts.pop_back();
      return {parts, entry};
    }

    /** Every declared entry as "Subsection/Entry", read off the prm listing. */
    std::set<std::string> declared_entry_paths(const ParameterHandler &prm)
    {
      std::stringstream listing;
      prm.print_parameters(listing, ParameterHandler::ShortPRM);
      std::set<std::string>    paths;
      std::vector<std::string> current;
      std::string              line;
      while (std::getline(listing, line))
        {
          const auto b = line.find_first_not_of(" \t");
          if (b == std::string::npos)
            continue;
          line = line.substr(b);
          if (line.rfind("subsection ", 0) == 0)
            current.push_back(line.substr(11));
          else if (line.rfind("end", 0) == 0 && !current.empty())
            current.pop_back();
          else if (line.rfind("set ", 0) == 0)
            {
              std::string name = line.substr(4, line.find('=') - 4);
              name             = name.substr(0, name.find_last_not_of(" ") + 1);
              std::string path;
              for (const auto &s : current)
                path += s + "/";
              paths.insert(path + name);
            }
        }
      return paths;
    }

    /** The allowed values from deal.II's "does not match the given pattern <...>" message. */
    std::string pattern_in(const std::exception &error)
    {
      const std::string message = message_of(error);
      std::smatch       m;
      if (std::regex_search(message, m, std::regex(R"(pattern <([^\n]*)>)")))
        return "; expected " + m[1].str();
      return " (see --print-parameters)";
    }

    /**
     * Set the entry @p path of @p prm to @p value, given at @p where (a
     * "file:line" or the --set option): an unknown entry or a value its
     * pattern refuses is an InputError naming both.
     */
    void set_entry(ParameterHandler &prm, const std::set<std::string> &known,
                   const std::string &path, const std::string &value, const std::string &where)
    {
      if (!known.count(path))
        throw InputError(where + ": entry '" + path + "' is unknown (see --print-parameters)");
      const auto [sections, entry] = split_path(path);
      for (const auto &s : sections)
        prm.enter_subsection(s);
      try
        {
          prm.set(entry, value);
        }
      catch (const std::exception &e)
        {
          for (std::size_t i = 0; i < sections.size(); ++i)
            prm.leave_subsection();
          throw InputError(where + ": entry '" + path + "': value '" + value + "' is not allowed" +
                           pattern_in(e));
        }
      for (std::size_t i = 0; i < sections.size(); ++i)
        prm.leave_subsection();
    }

    /**
     * deal.II follows 'include FILE' lines by recursion, so a file that
     * includes itself, directly or through others, would overflow the stack:
     * walk the chain first and refuse a loop, naming the line.
     */
    void check_includes(const std::string &file, std::vector<std::filesystem::path> &chain)
    {
      std::error_code       ec;
      const auto            self = std::filesystem::weakly_canonical(file, ec);
      std::ifstream         in(file);
      std::string           line;
      static const std::regex include(R"(^\s*(include|INCLUDE)\s+(.*?)\s*$)");
      chain.push_back(self);
      for (unsigned int n = 1; std::getline(in, line); ++n)
        {
          std::smatch m;
          if (!std::regex_match(line, m, include))
            continue;
          // deal.II opens the name as given (relative to the working folder).
          const std::filesystem::path target = std::filesystem::weakly_canonical(m[2].str(), ec);
          if (std::find(chain.begin(), chain.end(), target) != chain.end())
            throw InputError(file + ":" + std::to_string(n) + ": 'include " + m[2].str() +
                             "' makes a loop (the file is already being read); remove it");
          if (chain.size() > 32)
            throw InputError(file + ":" + std::to_string(n) + ": includes nest deeper than 32 files");
          if (std::filesystem::is_regular_file(target))
            check_includes(m[2].str(), chain);
        }
      chain.pop_back();
    }

    /**
     * A folder opens as a stream on Linux, and an empty file parses: both
     * would run the built-in defaults as if they were the scene.
     */
    void check_scene_file(const std::string &file)
    {
      if (std::filesystem::is_directory(file))
        throw InputError(file + ": is a directory, not a scene file");
      if (!std::ifstream(file))
        throw InputError(file + ": cannot open the scene file for reading");
      std::istringstream probe(scene_text(file));
      std::string        line;
      bool               sets_something = false;
      while (!sets_something && std::getline(probe, line))
        sets_something = line.find_first_not_of(" \t") != std::string::npos &&
                         line[line.find_first_not_of(" \t")] != '#';
      if (!sets_something)
        throw InputError(file + ": the scene file is empty (it sets no entry; "
                                         "an all-default scene still needs one 'set' line)");
    }

  } // namespace

  EntryLocator read_scene(const CommandLine &cl, ParameterHandler &prm,
                          SceneParameters &scene)
  {
    SceneParameters::declare(prm);

    check_scene_file(cl.scene_file);
    // A JSON scene is read entry by entry, so that each mistake names its
    // line; a prm scene by deal.II, whose messages do.
    std::map<std::string, std::string> json_lines;
    if (is_json_scene(cl.scene_file))
      {
        const std::set<std::string> known = declared_entry_paths(prm);
        const std::vector<JsonEntry> entries = read_json_entries(cl.scene_file);
        if (entries.empty())
          throw InputError(cl.scene_file + ": the scene file is empty (it sets no entry; "
                                           "an all-default scene still needs one entry)");
        for (const JsonEntry &e : entries)
          {
            const std::string where = cl.scene_file + ":" + std::to_string(e.line);
            set_entry(prm, known, e.path, e.value, where);
            json_lines[e.path] = where;
          }
      }
    else
      {
        std::vector<std::filesystem::path> chain;
        check_includes(cl.scene_file, chain);
        try
          {
            std::istringstream text(scene_text(cl.scene_file));
            prm.parse_input(text, cl.scene_file, "", /*skip_undefined=*/false);
          }
        catch (const std::exception &e)
          {
            throw InputError(describe_parse_error(cl.scene_file, e));
          }
      }

    const std::set<std::string> known = declared_entry_paths(prm);
    std::set<std::string>       overridden;
    for (const auto &[path, value] : cl.overrides)
      {
        set_entry(prm, known, path, value, "--set '" + path + "=" + value + "'");
        overridden.insert(path);
      }

    const std::string  file   = cl.scene_file;
    const EntryLocator locate = [file, overridden, json_lines](const std::string &entry) {
      if (overridden.count(entry))
        return std::string("--set");
      if (is_json_scene(file))
        return json_lines.count(entry) ? json_lines.at(entry) : file;
      return locate_entry(file, entry);
    };
    check_number_magnitudes(prm, known, locate);
    // A height map's file is relative to the scene file's folder, as a
    // mesh file is: made absolute here, so parameters.prm reruns as it is.
    prm.enter_subsection("Stamp");
    prm.enter_subsection("Height map");
    const std::filesystem::path height_map(prm.get("File"));
    if (!height_map.empty() && height_map.is_relative())
      prm.set("File", (std::filesystem::absolute(file).parent_path() / height_map).string());
    prm.leave_subsection();
    prm.leave_subsection();
    scene.parse(prm, locate);
    return locate;
  }
} // namespace dualcontact
