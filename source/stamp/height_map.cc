#include <dualcontact/stamp/height_table.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace dualcontact
{
  namespace
  {
    const std::string file_entry = "Stamp/Height map/File";

    InputError file_error(const std::string &file, const std::string &what)
    {
      return InputError(file_entry + ": '" + file + "' " + what);
    }

    /** A plain-text matrix: a row per line, numbers split by blanks or commas; '#' starts a comment. */
    HeightTable read_text(const std::string &file, std::istream &in)
    {
      HeightTable  table;
      unsigned int first_row_line = 0, line_number = 0;
      for (std::string line; std::getline(in, line);)
        {
          ++line_number;
          line = line.substr(0, line.find('#'));
          std::replace(line.begin(), line.end(), ',', ' ');
          std::istringstream words(line);
          std::vector<double> row;
          for (std::string word; words >> word;)
            {
              char        *end   = nullptr;
              const double value = std::strtod(word.c_str(), &end);
              if (end == word.c_str() || *end != '\0')
                throw file_error(file, "line " + std::to_string(line_number) + ": '" + word + "' is not a number");
              if (!std::isfinite(value))
                throw file_error(file, "line " + std::to_string(line_number) + ": the height '" + word +
                                         "' is not a finite number");
              row.push_back(value);
            }
          if (row.empty())
            continue;
          if (table.ny == 0)
            table.nx = row.size(), first_row_line = line_number;
          else if (row.size() != table.nx)
            throw file_error(file, "line " + std::to_string(line_number) + " has " + std::to_string(row.size()) +
                                     " heights, line " + std::to_string(first_row_line) + " has " +
                                     std::to_string(table.nx) + ": every row needs as many");
          table.values.insert(table.values.end(), row.begin(), row.end());
          ++table.ny;
        }
      return table;
    }

    /** NumPy's .npy: a little-endian float64 or float32 array of one or two dimensions, in C or Fortran order. */
    HeightTable read_npy(const std::string &file, std::istream &in)
    {
      char magic[8] = {};
      in.read(magic, 8);
      if (!in || std::memcmp(magic, "\x93NUMPY", 6) != 0)
        throw file_error(file, "is not a NumPy .npy file (its first bytes are not \\x93NUMPY)");
      std::uint32_t header_length = 0;
      unsigned char length_bytes[4] = {};
      const int     width = magic[6] == 1 ? 2 : 4; // version 1.0: two bytes, 2.0 and 3.0: four
      in.read(reinterpret_cast<char *>(length_bytes), width);
      for (int b = width - 1; b >= 0; --b)
        header_length = (header_length << 8) | length_bytes[b];
      std::string header(header_length, ' ');
      in.read(header.data(), header_length);
      std::smatch descr, shape;
      if (!in || !std::regex_search(header, descr, std::regex("'descr':\\s*'([<>|=]?)(f[48])'")))
        throw file_error(file, "holds no float64 or float32 array (its header: " + header + ")");
      if (descr[1] == ">")
        throw file_error(file, "is big-endian; save it little-endian (numpy: a.astype('<f8'))");
      // numpy.save writes a transposed or sliced array column by column.
      const bool by_columns = header.find("'fortran_order': True") != std::string::npos;
      if (!std::regex_search(header, shape, std::regex("'shape':\\s*\\((\\d+),\\s*(\\d*)\\s*\\)")))
        throw file_error(file, "is not a one- or two-dimensional array (its header: " + header + ")");
      HeightTable table;
      table.ny = shape[2].str().empty() ? 1 : std::stoul(shape[1]);
      table.nx = shape[2].str().empty() ? std::stoul(shape[1]) : std::stoul(shape[2]);
      const std::size_t count = std::size_t(table.nx) * table.ny, bytes = descr[2] == "f8" ? 8 : 4;
      std::vector<char> raw(count * bytes);
      in.read(raw.data(), raw.size());
      if (std::size_t(in.gcount()) != raw.size())
        throw file_error(file, "is cut: its header promises " + std::to_string(count) + " heights");
      table.values.resize(count);
      for (std::size_t k = 0; k < count; ++k)
        {
          // a[j, i] is value k = i + nx j of the table; the file holds it at
          // that place in C order, at j + ny i in Fortran order.
          const std::size_t at = by_columns ? (k / table.nx) + table.ny * (k % table.nx) : k;
          if (bytes == 8)
            std::memcpy(&table.values[k], raw.data() + 8 * at, 8);
          else
            {
              float v;
              std::memcpy(&v, raw.data() + 4 * at, 4);
              table.values[k] = v;
            }
          if (!std::isfinite(table.values[k]))
            throw file_error(file, "holds a height that is not a finite number (row " +
                                     std::to_string(k / table.nx) + ", column " + std::to_string(k % table.nx) +
                                     ", counted from 0)");
        }
      return table;
    }

    HeightTable read_heights(const std::string &file)
    {
      if (file.empty())
        throw InputError(file_entry + ": a height map needs a file (a plain-text matrix or a NumPy .npy)");
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw file_error(file, "cannot be opened");
      const bool  npy   = file.size() > 4 && file.substr(file.size() - 4) == ".npy";
      HeightTable table = npy ? read_npy(file, in) : read_text(file, in);
      if (table.values.empty())
        throw file_error(file, "holds no heights");
      return table;
    }

    /** The stamp of make_height_table_stamp(). */
    class HeightMapStamp : public Stamp
    {
    public:
      HeightMapStamp(HeightTable heights, const double size_x, const double size_y, std::string entry)
        : table(std::move(heights))
        , size{size_x, size_y}
        , spacing{size_x / table.nx, size_y / table.ny}
        , entry(std::move(entry))
      {
        const double lowest = *std::min_element(table.values.begin(), table.values.end());
        for (double &v : table.values)
          v -= lowest;
        wall = 1e3 * std::max({size_x, size_y, *std::max_element(table.values.begin(), table.values.end())});
      }

      bool reaches(const Point<2> &p) const override
      {
        return std::abs(p[0]) <= 0.5 * size[0] && std::abs(p[1]) <= 0.5 * size[1];
      }

      double height(const Point<2> &p) const override
      {
        if (!reaches(p))
          return wall;
        const auto [i, s] = cell_and_weight(p[0], 0);
        const auto [j, t] = cell_and_weight(p[1], 1);
        const auto at     = [&](const unsigned int a, const unsigned int b) {
          return table.values[std::size_t(std::min(b, table.ny - 1)) * table.nx + std::min(a, table.nx - 1)];
        };
        return (1 - t) * ((1 - s) * at(i, j) + s * at(i + 1, j)) + t * ((1 - s) * at(i, j + 1) + s * at(i + 1, j + 1));
      }

      Tensor<1, 2> height_gradient(const Point<2> &p) const override
      {
        // Central differences of the bilinear surface over a tenth of a cell.
        Tensor<1, 2> g;
        for (unsigned int d = 0; d < 2; ++d)
          {
            Point<2> plus = p, minus = p;
            plus[d] += 0.05 * spacing[d];
            minus[d] -= 0.05 * spacing[d];
            if (reaches(plus) && reaches(minus))
              g[d] = (height(plus) - height(minus)) / (0.1 * spacing[d]);
          }
        return g;
      }

      std::string defining_entry() const override { return entry; }

    private:
      HeightTable       table;
      const double      size[2], spacing[2];
      const std::string entry;
      double            wall;

      /** The lower centre's index along @p axis and the weight of the next, at coordinate @p x. */
      std::pair<unsigned int, double> cell_and_weight(const double x, const unsigned int axis) const
      {
        const unsigned int n = axis == 0 ? table.nx : table.ny;
        const double u = std::clamp((x + 0.5 * size[axis]) / spacing[axis] - 0.5, 0., double(n - 1));
        const unsigned int i = std::min(static_cast<unsigned int>(u), n > 1 ? n - 2 : 0);
        return {i, n > 1 ? u - i : 0.};
      }
    };
  } // namespace

  std::unique_ptr<Stamp> make_height_table_stamp(HeightTable table, const double size_x, const double size_y,
                                                 const std::string &defining_entry)
  {
    return std::make_unique<HeightMapStamp>(std::move(table), size_x, size_y, defining_entry);
  }

  void register_height_map(StampRegistry &registry)
  {
    registry.add({"height map", "heights read from Height map/File (a measured or generated surface)",
                  [](const StampParameters &, ParameterHandler &prm) {
                    prm.enter_subsection("Height map");
                    const std::string file = prm.get("File");
                    const double      x = prm.get_double("Size x"), y = prm.get_double("Size y");
                    prm.leave_subsection();
                    if (!(x > 0) || !(y > 0))
                      throw InputError(std::string("Stamp/Height map/") + (x > 0 ? "Size y" : "Size x") + ": must be > 0");
                    return make_height_table_stamp(read_heights(file), x, y, file_entry);
                  },
                  [](ParameterHandler &prm) {
                    prm.enter_subsection("Height map");
                    prm.declare_entry("File", "", dealii::Patterns::Anything(),
                                      "The stamp's heights [L] at the centres of equal cells "
                                      "tiling Size x by Size y, centred on the axis: a plain-text "
                                      "matrix (a row of x per line, blanks or commas between, '#' "
                                      "comments; row j at x2 = -Size y/2 + (j + 1/2) Size y/rows) "
                                      "or a NumPy .npy array a[j, i] (float64 or float32, as numpy.save "
                                      "writes it); "
                                      "relative to the scene file's directory unless absolute. "
                                      "Heights count from the lowest; bilinear between centres, "
                                      "out of reach beyond the rectangle. A table made on the "
                                      "half-space grid (Size = Grid side length, as many cells) "
                                      "is taken as it is.");
                    prm.declare_entry("Size x", "1", dealii::Patterns::Double(0),
                                      "[L] The rectangle's side along x1.");
                    prm.declare_entry("Size y", "1", dealii::Patterns::Double(0),
                                      "[L] The rectangle's side along x2.");
                    prm.leave_subsection();
                  }});
  }
} // namespace dualcontact
