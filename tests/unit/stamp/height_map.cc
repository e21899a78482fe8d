// Stamp/Shape = height map: a table of heights at cell centres read from a
// plain-text matrix and from a NumPy .npy file (float64 and float32, C and
// Fortran order, written here byte by byte as NumPy's format describes
// them), the same stamp
// either way; heights at the centres as given (less the lowest), bilinear
// between them, constant beyond the outer centres and out of reach beyond
// the rectangle; the gradient of a plane; and every bad file refused with
// the entry, the file and (for text) the line.

#include "../check.h"

#include <dualcontact/stamp/stamp.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using namespace dualcontact;

namespace
{
  std::shared_ptr<const Stamp> height_map(const std::string &file, const double size_x = 2, const double size_y = 1)
  {
    dealii::ParameterHandler prm;
    StampParameters::declare(prm);
    prm.enter_subsection("Stamp");
    prm.enter_subsection("Height map");
    prm.set("File", file);
    prm.set("Size x", size_x);
    prm.set("Size y", size_y);
    prm.leave_subsection();
    StampParameters parameters{"height map", 1.};
    return stamp_registry().create("height map", parameters, prm);
  }

  void write(const std::string &file, const std::string &text)
  {
    std::ofstream(file, std::ios::binary) << text;
  }

  /** A .npy file of version 1.0 as NumPy writes one: magic, header length, header dict, data. */
  template <typename Real>
  void write_npy(const std::string &file, const std::vector<Real> &values, const std::string &shape,
                 const bool fortran_order = false)
  {
    std::string header = "{'descr': '<f" + std::to_string(sizeof(Real)) + "', 'fortran_order': " +
                         (fortran_order ? "True" : "False") + ", 'shape': " + shape + ", }";
    header.append(63 - (10 + header.size()) % 64, ' ');
    header += '\n'; // the whole preamble a multiple of 64 bytes
    std::ofstream      out(file, std::ios::binary);
    const std::uint16_t length = header.size();
    out.write("\x93NUMPY\x01\x00", 8);
    out.put(char(length & 255)).put(char(length >> 8));
    out << header;
    out.write(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(Real));
  }

  /** The message of the InputError that @p make throws, or "" if none. */
  std::string refusal(const std::function<void()> &make)
  {
    try
      {
        make();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }

  bool says(const std::string &message, const std::string &part)
  {
    const bool found = message.find(part) != std::string::npos;
    if (!found)
      std::cout << "  message: " << message << "\n  lacks:   " << part << std::endl;
    return found;
  }
} // namespace

int main()
{
  // 4 x 2 cells on 2 x 1: centres at x = -0.75, -0.25, 0.25, 0.75 and y = -0.25, 0.25.
  // The heights are the plane 3 + x + 2 y at those centres.
  std::vector<double> plane;
  for (const double y : {-0.25, 0.25})
    for (const double x : {-0.75, -0.25, 0.25, 0.75})
      plane.push_back(3 + x + 2 * y);
  std::string text = "# a plane\n";
  for (unsigned int j = 0; j < 2; ++j)
    {
      for (unsigned int i = 0; i < 4; ++i)
        text += (i ? (j ? ", " : "  ") : "") + std::to_string(plane[4 * j + i]);
      text += "\n\n";
    }
  write("map_plane.txt", text);
  write_npy<double>("map_plane.npy", plane, "(2, 4)");
  write_npy<float>("map_plane32.npy", std::vector<float>(plane.begin(), plane.end()), "(2, 4)");
  std::vector<double> by_columns; // the same table column by column, as numpy.save writes a transposed array
  for (unsigned int i = 0; i < 4; ++i)
    for (unsigned int j = 0; j < 2; ++j)
      by_columns.push_back(plane[4 * j + i]);
  write_npy<double>("map_plane_fortran.npy", by_columns, "(2, 4)", true);

  const double lowest = 3 - 0.75 - 0.5;
  for (const std::string file : {"map_plane.txt", "map_plane.npy", "map_plane32.npy", "map_plane_fortran.npy"})
    {
      const auto   stamp = height_map(file);
      const double tol   = file == "map_plane32.npy" ? 1e-6 : 1e-12;
      // At the centres, as given less the lowest; between them, the plane itself (bilinear).
      CHECK_CLOSE(stamp->height(Point<2>(-0.75, -0.25)), 0., tol);
      CHECK_CLOSE(stamp->height(Point<2>(0.25, 0.25)), 3 + 0.25 + 0.5 - lowest, tol);
      CHECK_CLOSE(stamp->height(Point<2>(0.1, -0.05)), 3 + 0.1 - 0.1 - lowest, tol);
      const Tensor<1, 2> g = stamp->height_gradient(Point<2>(0.1, -0.05));
      CHECK_CLOSE(g[0], 1., 1e-6);
      CHECK_CLOSE(g[1], 2., 1e-6);
      // Constant beyond the outer centres, out of reach beyond the rectangle.
      CHECK_CLOSE(stamp->height(Point<2>(0.95, 0.45)), stamp->height(Point<2>(0.75, 0.25)), tol);
      CHECK(stamp->reaches(Point<2>(0.99, -0.49)));
      CHECK(!stamp->reaches(Point<2>(1.01, 0.)) && !stamp->reaches(Point<2>(0., -0.51)));
      CHECK(stamp->height(Point<2>(1.01, 0.)) > 100);
      CHECK(stamp->defining_entry() == "Stamp/Height map/File");
    }

  // One row: a profile constant across x2 (a wavy surface's table).
  write("map_row.txt", "0 1 0 1\n");
  const auto row = height_map("map_row.txt");
  CHECK_CLOSE(row->height(Point<2>(-0.5, 0.3)), 0.5, 1e-12);
  CHECK_CLOSE(row->height(Point<2>(-0.25, -0.4)), 1., 1e-12);

  // Bad files: each refused with the entry and the file, text with its line.
  const std::string entry = "Stamp/Height map/File: ";
  CHECK(says(refusal([] { height_map("no_such_map.txt"); }), entry + "'no_such_map.txt' cannot be opened"));
  CHECK(says(refusal([] { height_map(""); }), entry + "a height map needs a file"));
  write("map_empty.txt", "# nothing\n\n");
  CHECK(says(refusal([] { height_map("map_empty.txt"); }), entry + "'map_empty.txt' holds no heights"));
  write("map_ragged.txt", "1 2 3\n1 2 3\n1 2\n");
  CHECK(says(refusal([] { height_map("map_ragged.txt"); }), "'map_ragged.txt' line 3 has 2 heights, line 1 has 3"));
  write("map_nan.txt", "1 2\n3 nan\n");
  CHECK(says(refusal([] { height_map("map_nan.txt"); }), "'map_nan.txt' line 2: the height 'nan' is not a finite number"));
  write("map_word.txt", "1 2\n3 x4\n");
  CHECK(says(refusal([] { height_map("map_word.txt"); }), "'map_word.txt' line 2: 'x4' is not a number"));
  write_npy<double>("map_short.npy", {1, 2, 3}, "(2, 4)");
  CHECK(says(refusal([] { height_map("map_short.npy"); }), "'map_short.npy' is cut: its header promises 8 heights"));
  write_npy<double>("map_nan.npy", {1, 2, std::nan(""), 4}, "(2, 2)");
  CHECK(says(refusal([] { height_map("map_nan.npy"); }), "'map_nan.npy' holds a height that is not a finite number (row 1, column 0"));
  write("map_fake.npy", "1 2\n3 4\n");
  CHECK(says(refusal([] { height_map("map_fake.npy"); }), "'map_fake.npy' is not a NumPy .npy file"));
  CHECK(says(refusal([] { height_map("map_plane.txt", 0., 1.); }), "Stamp/Height map/Size x: must be > 0"));

  for (const char *f : {"map_plane.txt", "map_plane.npy", "map_plane32.npy", "map_plane_fortran.npy", "map_row.txt", "map_empty.txt",
                        "map_ragged.txt", "map_nan.txt", "map_word.txt", "map_short.npy", "map_nan.npy", "map_fake.npy"})
    std::remove(f);
  return test::finish();
}
