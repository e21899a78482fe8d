#include <dualcontact/output/summary.h>
#include <dualcontact/output/summary_schema.h>

#include <cmath>
#include <iomanip>
#include <sstream>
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

    std::string json_value(const Summary::Value &v)
    {
      std::ostringstream out;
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
      return out.str();
    }

    /** "{...}" of @p members (each a whole "    key: value" line), as the sections are written. */
    std::string json_object(const std::vector<std::string> &members)
    {
      std::string object = "{";
      for (unsigned int i = 0; i < members.size(); ++i)
        object += (i == 0 ? "\n" : ",\n") + members[i];
      return object + (members.empty() ? "}" : "\n  }");
    }
  } // namespace

  void Summary::warn(const std::string &code, const std::string &message)
  {
    bool known = false;
    for (const auto &[c, meaning] : summary_warning_codes())
      known = known || c == code;
    if (!known)
      throw std::logic_error("warning code '" + code + "' is not in the summary schema");
    warning_list.push_back({code, message});
  }

  void Summary::write_json(std::ostream &out) const
  {
    // Every key must be in the schema: a new key is documented before it is written.
    for (const auto &[key, value] : entries)
      {
        bool known = false;
        for (const auto &k : summary_schema())
          known = known || k.key == key;
        if (!known)
          throw std::logic_error("summary key '" + key + "' is not in the summary schema "
                                 "(its writer declares it: Postprocessor::keys(), app/summary_keys.cc)");
      }
    out << "{\n";
    for (const auto &section : summary_sections())
      {
        std::vector<std::string> members;
        for (const auto &k : summary_schema())
          if (k.section == section.name)
            for (const auto &[key, value] : entries)
              if (key == k.key)
                {
                  members.push_back("    " + json_string(key) + ": " + json_value(value));
                  break;
                }
        out << "  " << json_string(section.name) << ": " << json_object(members) << ",\n";
      }
    out << "  \"warnings\": [";
    for (unsigned int i = 0; i < warning_list.size(); ++i)
      out << (i == 0 ? "\n    " : ",\n    ") << "{\"code\": " << json_string(warning_list[i].code)
          << ", \"message\": " << json_string(warning_list[i].message) << "}";
    out << (warning_list.empty() ? "],\n" : "\n  ],\n");
    // The unit of each number written, in the scene's consistent system.
    std::vector<std::string> units;
    for (const auto &k : summary_schema())
      if (k.unit.rfind("[", 0) == 0)
        for (const auto &[key, value] : entries)
          if (key == k.key)
            {
              units.push_back("    " + json_string(key) + ": " + json_string(k.unit));
              break;
            }
    out << "  \"units\": " << json_object(units) << "\n}\n";
  }

} // namespace dualcontact
