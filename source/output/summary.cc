#include <dualcontact/output/summary.h>

#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace dualcontact
{
  void Summary::add(const std::string &key, const Value &value)
  {
    entries.emplace_back(key, value);
  }

  const Summary::Value &Summary::get(const std::string &key) const
  {
    for (const auto &[k, v] : entries)
      if (k == key)
        return v;
    throw std::out_of_range("summary has no key " + key);
  }

  namespace
  {
    std::string json_string(const std::string &s)
    {
      std::string out = "\"";
      for (const char c : s)
        if (c == '"' || c == '\\')
          out += std::string("\\") + c;
        else if (c == '\n')
          out += "\\n";
        else
          out += c;
      return out + "\"";
    }
  } // namespace

  void Summary::write_json(std::ostream &out) const
  {
    out << "{\n";
    for (unsigned int i = 0; i < entries.size(); ++i)
      {
        out << "  " << json_string(entries[i].first) << ": ";
        const Value &v = entries[i].second;
        if (const double *d = std::get_if<double>(&v))
          {
            if (std::isfinite(*d))
              out << std::setprecision(10) << *d;
            else
              out << "null";
          }
        else if (const long *l = std::get_if<long>(&v))
          out << *l;
        else if (const bool *b = std::get_if<bool>(&v))
          out << (*b ? "true" : "false");
        else
          out << json_string(std::get<std::string>(v));
        out << ",\n";
      }
    out << "  \"warnings\": [";
    for (unsigned int i = 0; i < warning_list.size(); ++i)
      out << (i == 0 ? "\n    " : ",\n    ") << json_string(warning_list[i]);
    out << (warning_list.empty() ? "]\n" : "\n  ]\n") << "}\n";
  }

} // namespace dualcontact
