#include <dualcontact/parameters/magnitudes.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** The value of @p text if it is one number and nothing else (spaces aside). */
    bool as_number(const std::string &text, double &value)
    {
      const char *begin = text.c_str();
      char       *end   = nullptr;
      value             = std::strtod(begin, &end);
      if (end == begin)
        return false;
      while (*end == ' ' || *end == '\t')
        ++end;
      return *end == '\0';
    }

    std::string value_of(dealii::ParameterHandler &prm, const std::string &path)
    {
      const std::vector<std::string> parts = split_entry_path(path);
      for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        prm.enter_subsection(parts[i]);
      const std::string value = prm.get(parts.back());
      for (std::size_t i = 0; i + 1 < parts.size(); ++i)
        prm.leave_subsection();
      return value;
    }
  } // namespace

  void check_number_magnitudes(dealii::ParameterHandler &prm, const std::set<std::string> &paths,
                               const EntryLocator &locate)
  {
    for (const std::string &path : paths)
      {
        const std::string text = value_of(prm, path);
        double            x    = 0;
        if (!as_number(text, x))
          continue;
        std::ostringstream range;
        range << "0 or a magnitude between " << smallest_scene_number << " and "
              << largest_scene_number;
        require(std::isfinite(x), locate, path,
                "'" + text + "' is not a finite number (" + range.str() + ")");
        const double m = std::abs(x);
        require(m == 0 || (m >= smallest_scene_number && m <= largest_scene_number), locate, path,
                "'" + text + "' is outside the range the solver's arithmetic carries through its "
                "formulas (" + range.str() + "; choose units that bring it in)");
      }
  }
} // namespace dualcontact
