#include <dualcontact/input_error.h>

#include <fstream>
#include <regex>
#include <vector>

namespace dualcontact
{
  namespace
  {
    std::string trim(const std::string &s)
    {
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

  std::string locate_entry(const std::string &file,
                           const std::string &entry_path)
  {
    std::vector<std::string> wanted;
    for (std::size_t start = 0;;)
      {
        const auto slash = entry_path.find('/', start);
        wanted.push_back(entry_path.substr(start, slash - start));
        if (slash == std::string::npos)
          break;
        start = slash + 1;
      }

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

  std::string describe_parse_error(const std::string &file,
                                   const std::exception &error)
  {
    // deal.II 9.4 messages carry "Line <N> of file <F>" and the entry; pull
    // those out so that the user gets one line instead of a stack trace.
    const std::string what = error.what();
    std::smatch       m;
    std::string       where = file;
    if (std::regex_search(what, m, std::regex(R"(Line <(\d+)> of file <([^>]*)>)")))
      where = m[2].str() + ":" + m[1].str();
    else if (std::regex_search(what, m, std::regex(R"(line <(\d+)>)")))
      where = file + ":" + m[1].str();

    std::string problem;
    if (std::regex_search(what, m, std::regex(R"(entry value\s*<([^>]*)>\s*for the entry named\s*<([^>]*)>\s*does not match the given pattern\s*<([^>]*)>)")))
      problem = "entry '" + m[2].str() + "': value '" + m[1].str() +
                "' is not allowed; expected " + m[3].str();
    else if (std::regex_search(what, m, std::regex(R"(entry <([^>]*)>[^\n]*(not declared|undeclared))")) ||
             std::regex_search(what, m, std::regex(R"(entry with name <([^>]*)> was not declared)")))
      problem = "entry '" + m[1].str() + "' is unknown (see --print-parameters)";
    else if (std::regex_search(what, m, std::regex(R"(subsection <([^>]*)>)")))
      problem = "subsection '" + m[1].str() + "' is unknown (see --print-parameters)";
    else
      {
        // Fall back to the last non-empty line of deal.II's message.
        std::string last;
        std::size_t start = 0;
        while (start < what.size())
          {
            auto end = what.find('\n', start);
            if (end == std::string::npos)
              end = what.size();
            const std::string l = trim(what.substr(start, end - start));
            if (!l.empty() && l.find("----") == std::string::npos &&
                l.rfind("Additional information", 0) != 0 &&
                l.rfind("An error occurred", 0) != 0 &&
                l.rfind("The violated", 0) != 0 && l.rfind("Exc", 0) != 0)
              last = l;
            start = end + 1;
          }
        problem = last.empty() ? what : last;
      }
    return where + ": " + problem;
  }
} // namespace dualcontact
