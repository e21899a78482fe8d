#include <dualcontact/engine/fem/msh_text.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace dualcontact
{
  namespace
  {
    std::vector<std::string> lines_of(const std::string &text)
    {
      std::vector<std::string> lines;
      std::istringstream       in(text);
      for (std::string line; std::getline(in, line);)
        {
          if (!line.empty() && line.back() == '\r')
            line.pop_back();
          lines.push_back(line);
        }
      return lines;
    }

    std::vector<std::string> words_of(const std::string &line)
    {
      std::istringstream       in(line);
      std::vector<std::string> words;
      for (std::string w; in >> w;)
        words.push_back(w);
      return words;
    }

    /** The index of the line that is @p marker (spaces around it aside), or lines.size(). */
    std::size_t find_line(const std::vector<std::string> &lines, const std::string &marker)
    {
      for (std::size_t i = 0; i < lines.size(); ++i)
        {
          const auto b = lines[i].find_first_not_of(" \t");
          if (b != std::string::npos && lines[i].compare(b, marker.size(), marker) == 0 &&
              lines[i].find_first_not_of(" \t", b + marker.size()) == std::string::npos)
            return i;
        }
      return lines.size();
    }

    /** A whole non-negative count, or -1. */
    long long count_of(const std::string &word)
    {
      char *end = nullptr;
      errno     = 0;
      const long long n = std::strtoll(word.c_str(), &end, 10);
      return (end == word.c_str() || *end != '\0' || errno != 0 || n < 0) ? -1 : n;
    }

    bool finite_number(const std::string &word)
    {
      char *end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      return end != word.c_str() && *end == '\0' && std::isfinite(x);
    }

    std::string at_line(const std::size_t i) { return "line " + std::to_string(i + 1); }

    /** Coordinates x y z of one node: the last three words of @p words from @p first. */
    std::string coordinate_problem(const std::vector<std::string> &words, const std::size_t first,
                                   const std::size_t line)
    {
      if (words.size() < first + 3)
        return at_line(line) + ": a node needs three coordinates";
      for (std::size_t j = first; j < first + 3; ++j)
        if (!finite_number(words[j]))
          return at_line(line) + ": the node coordinate '" + words[j] + "' is not a finite number";
      return "";
    }

    /** Format 2: "$Nodes", a count, then "tag x y z" lines. */
    std::string nodes_v2(const std::vector<std::string> &lines, const std::size_t start)
    {
      const auto head = words_of(start + 1 < lines.size() ? lines[start + 1] : "");
      const long long n = head.size() == 1 ? count_of(head[0]) : -1;
      if (n < 0)
        return at_line(start + 1) + ": the node count is not a whole number";
      if (start + 2 + std::size_t(n) > lines.size())
        return at_line(start + 1) + ": the file declares " + std::to_string(n) +
               " nodes but has fewer lines (cut short, or the count is wrong)";
      for (std::size_t i = start + 2; i < start + 2 + std::size_t(n); ++i)
        if (auto p = coordinate_problem(words_of(lines[i]), 1, i); !p.empty())
          return p;
      return "";
    }

    /**
     * Format 4: "$Nodes", "blocks nodes min max", then per block
     * "dim tag parametric count", its tags, its coordinates.
     */
    std::string nodes_v4(const std::vector<std::string> &lines, const std::size_t start)
    {
      const auto head = words_of(start + 1 < lines.size() ? lines[start + 1] : "");
      if (head.size() != 4)
        return at_line(start + 1) + ": the $Nodes header needs four numbers";
      for (const auto &w : head)
        if (count_of(w) < 0)
          return at_line(start + 1) + ": '" + w + "' in the $Nodes header is not a whole number";
      const long long blocks = count_of(head[0]), total = count_of(head[1]);
      if (std::size_t(total) > lines.size() || std::size_t(blocks) > lines.size())
        return at_line(start + 1) + ": the file declares " + std::to_string(total) +
               " nodes but has fewer lines (cut short, or the count is wrong)";
      std::size_t i = start + 2;
      for (long long b = 0; b < blocks; ++b)
        {
          const auto block = words_of(i < lines.size() ? lines[i] : "");
          const long long n = block.size() == 4 ? count_of(block[3]) : -1;
          if (n < 0 || i + 1 + 2 * std::size_t(n) > lines.size())
            return at_line(i) + ": a node block's header is damaged, or the file is cut short";
          if (block[2] != "0")
            return at_line(i) + ": parametric nodes are not supported (save without them)";
          for (std::size_t k = i + 1 + n; k < i + 1 + 2 * std::size_t(n); ++k)
            if (auto p = coordinate_problem(words_of(lines[k]), 0, k); !p.empty())
              return p;
          i += 1 + 2 * std::size_t(n);
        }
      return "";
    }

    /** The element count (the first number after $Elements) must fit in the file. */
    std::string elements(const std::vector<std::string> &lines, const bool v4)
    {
      const std::size_t start = find_line(lines, "$Elements");
      if (start == lines.size())
        return "it has no $Elements section";
      const auto head = words_of(start + 1 < lines.size() ? lines[start + 1] : "");
      if (head.size() != (v4 ? 4u : 1u))
        return at_line(start + 1) + ": the $Elements header is damaged";
      for (const auto &w : head)
        if (count_of(w) < 0)
          return at_line(start + 1) + ": '" + w + "' in the $Elements header is not a whole number";
      const long long n = count_of(head[v4 ? 1 : 0]);
      if (std::size_t(n) > lines.size())
        return at_line(start + 1) + ": the file declares " + std::to_string(n) +
               " elements but has fewer lines (cut short, or the count is wrong)";
      return "";
    }
  } // namespace

  std::string msh_text_problem(const std::string &text)
  {
    const auto        lines  = lines_of(text);
    const std::size_t format = find_line(lines, "$MeshFormat");
    if (format == lines.size() || format + 1 >= lines.size())
      return "it has no $MeshFormat section (not a gmsh .msh file?)";
    const auto version = words_of(lines[format + 1]);
    if (version.size() != 3)
      return at_line(format + 1) + ": the format line must read 'version file-type data-size'";
    const std::string v = version[0];
    const bool        v2 = v == "2" || v == "2.0" || v == "2.1" || v == "2.2";
    const bool        v4 = v == "4" || v == "4.0" || v == "4.1";
    if (!v2 && !v4)
      return at_line(format + 1) + ": format version " + v +
             " is not one this reader knows (2.2 or 4.1; gmsh: Mesh.MshFileVersion)";
    if (version[1] != "0")
      return at_line(format + 1) + ": a binary .msh is not supported (save as ASCII: Mesh.Binary = 0)";
    const std::size_t nodes = find_line(lines, "$Nodes");
    if (nodes == lines.size())
      return "it has no $Nodes section";
    if (auto p = v2 ? nodes_v2(lines, nodes) : nodes_v4(lines, nodes); !p.empty())
      return p;
    return elements(lines, v4);
  }
} // namespace dualcontact
