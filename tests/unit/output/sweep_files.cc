// What a sweep writes besides the run's usual files: the plot's ticks are
// round and cover the data; sweep.csv has a row per point, the swept value
// first and not repeated, an empty cell where a point lacks a number, and
// no "-0"; the field files of a point are named apart from an iteration's.

#include "../check.h"

#include <dualcontact/app/sweep.h>
#include <dualcontact/output/files.h>
#include <dualcontact/output/svg_plot.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace dualcontact;

namespace
{
  std::vector<std::string> lines_of(const std::string &path)
  {
    std::ifstream            in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
    return lines;
  }
} // namespace

int main()
{
  // Ticks: round steps (1, 2 or 5 times a power of ten) that cover [lo, hi].
  const auto ticks = round_ticks(0.0011, 0.0055, 5);
  CHECK(ticks.front() <= 0.0011 && ticks.back() >= 0.0055);
  CHECK_CLOSE(ticks[1] - ticks[0], 0.001, 1e-15);
  CHECK(ticks.size() >= 4 && ticks.size() <= 8);
  const auto negative = round_ticks(-1, 0, 5);
  CHECK_CLOSE(negative[1] - negative[0], 0.2, 1e-15);
  CHECK(negative.front() <= -1 && negative.back() >= -1e-12);

  // sweep.csv of two points; the second has a key the first lacks.
  SweepPoint first, second;
  first.value       = 0.02;
  first.iterations  = 3;
  first.measures    = {{"depth", 0.02}, {"total_force", 1.5}, {"tangential_force_y", -0.}};
  second.value      = 0.05;
  second.iterations = 4;
  second.measures   = {{"depth", 0.05}, {"total_force", 4.5}, {"tangential_force_y", 0.},
                       {"carter_creepage", 0.001}};
  const std::string path = "sweep_test.csv";
  write_sweep_table(path, "depth", {first, second});
  const auto lines = lines_of(path);
  CHECK(lines.size() == 3);
  CHECK(lines[0] == "point,depth,free_rolling,iterations,total_force,tangential_force_y,carter_creepage");
  CHECK(lines[1] == "1,0.02,0,3,1.5,0,");
  CHECK(lines[2] == "2,0.05,0,4,4.5,0,0.001");
  std::remove(path.c_str());

  // A point's field files cannot be taken for an iteration's.
  CHECK(field_label_of_sweep_point(3) == "point_0003");
  CHECK(field_label_of_iteration(3) == "iteration_0003");
  return test::finish();
}
