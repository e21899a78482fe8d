// history.csv continued by a resumed run: the rows before the checkpoint are
// kept, the resumed run's repeat of the checkpoint's row is not written
// twice, and when the run was stopped after writing its checkpoint but
// before that iteration's row (a race the resume test once lost), the
// resumed run writes the missing row, so the count stays unbroken.

#include "../check.h"

#include <dualcontact/output/history.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace dualcontact;

namespace
{
  IterationRecord record(const unsigned int n)
  {
    return IterationRecord{n, 1.0 + n, 0.5, 0.5, 10, 0., 0.};
  }

  void write_rows(const std::string &path, const unsigned int first, const unsigned int last,
                  const unsigned int resume_at)
  {
    HistoryWriter history(path, resume_at);
    for (unsigned int n = first; n <= last; ++n)
      history.write(record(n), 1, 0.1, 0.);
  }

  std::vector<unsigned int> iterations(const std::string &path)
  {
    std::ifstream             in(path);
    std::string               line;
    std::vector<unsigned int> found;
    std::getline(in, line);
    while (std::getline(in, line))
      found.push_back(std::stoul(line.substr(0, line.find(','))));
    return found;
  }

  bool unbroken(const std::vector<unsigned int> &n, const unsigned int last)
  {
    if (n.size() != last + 1)
      return false;
    for (unsigned int k = 0; k <= last; ++k)
      if (n[k] != k)
        return false;
    return true;
  }
} // namespace

int main()
{
  const std::string path = "history_test.csv";

  // Checkpoint at 5 with its row written: the resumed run starts at 5 again.
  write_rows(path, 0, 5, 0);
  write_rows(path, 5, 9, 5);
  CHECK(unbroken(iterations(path), 9));

  // Checkpoint at 5, stopped before row 5 was written: the resumed run's row 5 is kept.
  write_rows(path, 0, 4, 0);
  write_rows(path, 5, 9, 5);
  CHECK(unbroken(iterations(path), 9));

  // Rows past the checkpoint (written after it, lost with the stop) are dropped.
  write_rows(path, 0, 8, 0);
  write_rows(path, 5, 9, 5);
  CHECK(unbroken(iterations(path), 9));

  std::remove(path.c_str());
  return test::finish();
}
