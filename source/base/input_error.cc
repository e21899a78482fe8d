#include <dualcontact/base/input_error.h>

#include <deal.II/base/exceptions.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace dualcontact
{
  namespace
  {
    /** @p s without the spaces around it (and a UTF-8 byte-order mark before a first line). */
    std::string trim(std::string s)
    {
      if (s.rfind("\xEF\xBB\xBF", 0) == 0)
        s.erase(0, 3);
      const auto begin = s.find_first_not_of(" \t\r");
      if (begin == std::string::npos)
        return "";
      const auto end = s.find_last_not_of(" \t\r");
      return s.substr(begin, end - begin + 1);
    }

    std::string collapse_spaces(const std::string &s)
    {
      std::string out;
      bool        in_space = false;
      for (const char c : s)
        if (c == ' ' || c == '\t')
          in_space = true;
        else
          {
            if (in_space && !out.empty())
              out += ' ';
            out += c;
            in_space = false;
          }
      return out;
    }
  } // namespace

  std::vector<std::string> split_entry_path(const std::string &path)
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
    return parts;
  }

  std::string subsection_path_at(const std::string &file, const unsigned int line)
  {
    std::ifstream            in(file);
    std::vector<std::string> current;
    std::string              text;
    for (unsigned int n = 1; n < line && std::getline(in, text); ++n)
      {
        const auto hash = text.find('#');
        text = collapse_spaces(trim(hash == std::string::npos ? text : text.substr(0, hash)));
        if (text.rfind("subsection ", 0) == 0)
          current.push_back(trim(text.substr(11)));
        else if (text == "end" && !current.empty())
          current.pop_back();
      }
    std::string path;
    for (const auto &s : current)
      path += (path.empty() ? "" : "/") + s;
    return path;
  }

  std::string locate_entry(const std::string &file,
                           const std::string &entry_path)
  {
    const std::vector<std::string> wanted = split_entry_path(entry_path);

    std::ifstream            in(file);
    std::vector<std::string> current;
    std::string              line;
    unsigned int             line_number = 0;
    std::string              found;
    while (std::getline(in, line))
      {
        ++line_number;
        const auto hash = line.find('#');
        const std::string text =
          collapse_spaces(trim(hash == std::string::npos ? line : line.substr(0, hash)));
        if (text.rfind("subsection ", 0) == 0)
          current.push_back(trim(text.substr(11)));
        else if (text == "end" && !current.empty())
          current.pop_back();
        else if (text.rfind("set ", 0) == 0)
          {
            const auto eq = text.find('=');
            if (eq == std::string::npos)
              continue;
            std::vector<std::string> here = current;
            here.push_back(trim(text.substr(4, eq - 4)));
            if (here == wanted)
              found = file + ":" + std::to_string(line_number); // last one wins, as in deal.II
          }
      }
    return found.empty() ? file : found;
  }

  std::string message_of(const std::exception &error)
  {
    if (const auto *base = dynamic_cast<const dealii::ExceptionBase *>(&error))
      {
        std::ostringstream info;
        base->print_info(info);
        return info.str();
      }
    return error.what();
  }

  std::string describe_parse_error(const std::string &file,
                                   const std::exception &error)
  {
    // Reduce deal.II's "Line <N> of file <F>: ..." to one line.
    std::string  message = message_of(error);
    std::smatch  m;
    std::string  where = file;
    unsigned int line  = 0;
    if (std::regex_search(message, m, std::regex(R"(Line <(\d+)> of file <([^>:]*)>?:?)")))
      {
        line    = std::stoi(m[1].str());
        where   = m[2].str() + ":" + m[1].str();
        message = m.suffix();
      }
    const std::string section = line > 0 ? subsection_path_at(file, line) : "";
    auto full = [&](const std::string &entry) {
      return section.empty() ? entry : section + "/" + entry;
    };
    // Collapse the indented multi-line layout into one line.
    std::string flat;
    {
      std::istringstream lines(message);
      std::string        line;
      while (std::getline(lines, line))
        {
          line = trim(line);
          if (!line.empty())
            flat += (flat.empty() ? "" : " ") + line;
        }
    }
    if (std::regex_search(flat, m, std::regex(R"(The entry value (.*) for the entry named (.*) does not match the given pattern: (.*))")))
      return where + ": entry '" + full(trim(m[2].str())) + "': value '" + trim(m[1].str()) +
             "' is not allowed; expected " + trim(m[3].str());
    if (std::regex_search(flat, m, std::regex(R"(no such subsection to be entered: (.*))")))
      return where + ": subsection '" + trim(m[1].str()) +
             "' is unknown (see --print-parameters)";
    if (std::regex_search(flat, m, std::regex(R"(No entry with name <([^>]*)> was declared)")))
      return where + ": entry '" + full(m[1].str()) +
             "' is unknown (see --print-parameters)";
    return where + ": " + flat;
  }
} // namespace dualcontact
