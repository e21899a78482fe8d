#include <dualcontact/input_error.h>
#include <dualcontact/output_files.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace dualcontact
{
  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write)
  {
    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    {
      std::ofstream out(temporary);
      if (!out)
        throw std::runtime_error("cannot write '" + temporary + "'");
      write(out);
      out.flush();
      if (!out)
        throw std::runtime_error("writing '" + temporary + "' failed");
    }
    std::filesystem::rename(temporary, path);
  }

  void prepare_output_directory(const std::string &directory, const std::string &origin)
  {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    const std::string probe = directory + "/.dualcontact-write-test";
    std::ofstream     out(probe);
    if (error || !out)
      throw InputError(origin + ": output directory '" + directory +
                       "' cannot be created or written" +
                       (error ? " (" + error.message() + ")" : std::string()));
    out.close();
    std::filesystem::remove(probe, error);
  }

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
        out << (i + 1 < entries.size() ? ",\n" : "\n");
      }
    out << "}\n";
  }

  HistoryWriter::HistoryWriter(const std::string &path)
    : out(path)
  {
    if (!out)
      throw std::runtime_error("cannot write '" + path + "'");
    out << "iteration,load_step,depth,pressure_norm,centre_pressure,max_change,"
           "cells_in_contact\n";
    out.flush();
  }

  void HistoryWriter::write(const IterationRecord &r, const unsigned int load_step,
                            const double depth, const double centre_pressure)
  {
    out << r.iteration << ',' << load_step << ',' << std::setprecision(10) << depth
        << ',' << r.pressure_norm << ',' << centre_pressure << ',' << r.max_change
        << ',' << r.points_in_contact << '\n';
    out.flush();
  }

  void write_csv(const std::string &path, const Columns &columns)
  {
    write_file_atomically(path, [&](std::ostream &out) {
      for (unsigned int c = 0; c < columns.size(); ++c)
        out << columns[c].first << (c + 1 < columns.size() ? "," : "\n");
      const std::size_t rows = columns.empty() ? 0 : columns[0].second.size();
      out << std::setprecision(10);
      for (std::size_t r = 0; r < rows; ++r)
        for (unsigned int c = 0; c < columns.size(); ++c)
          out << columns[c].second[r] << (c + 1 < columns.size() ? "," : "\n");
    });
  }

  void write_surface_vtu(const std::string &path, const SurfaceGrid &grid,
                         const std::vector<std::pair<std::string, const Vector<double> *>> &fields)
  {
    using namespace dealii;
    const unsigned int m = grid.cells_per_side();
    const double       half = 0.5 * grid.side();
    Triangulation<2>   tria;
    GridGenerator::subdivided_hyper_rectangle(tria, {m, m}, Point<2>(-half, -half),
                                              Point<2>(half, half));
    // Our cell numbering from each cell's centre, whatever deal.II's order.
    std::vector<unsigned int> ours(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      {
        const Point<2> c = cell->center();
        const unsigned i = static_cast<unsigned>(std::floor((c[0] + half) / grid.cell_size()));
        const unsigned j = static_cast<unsigned>(std::floor((c[1] + half) / grid.cell_size()));
        ours[cell->active_cell_index()] = grid.index(i, j);
      }
    std::vector<Vector<double>> reordered;
    reordered.reserve(fields.size());
    for (const auto &field : fields)
      {
        Vector<double> v(tria.n_active_cells());
        for (unsigned int c = 0; c < v.size(); ++c)
          v[c] = (*field.second)[ours[c]];
        reordered.push_back(v);
      }
    DoFHandler<2> dof_handler(tria);
    FE_DGQ<2>     fe(0);
    dof_handler.distribute_dofs(fe);
    DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler);
    for (unsigned int f = 0; f < fields.size(); ++f)
      data_out.add_data_vector(reordered[f], fields[f].first, DataOut<2>::type_cell_data);
    data_out.build_patches();
    write_file_atomically(path, [&](std::ostream &out) { data_out.write_vtu(out); });
  }
} // namespace dualcontact
