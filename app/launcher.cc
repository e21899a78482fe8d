/**
 * @file
 * @brief The `dualcontact` command: it asks the C library for transparent
 * huge pages, then becomes the solver (`dualcontact-solver`, next to it).
 *
 * Why: a contact solve's matrix, AMG and vectors are allocated once and
 * touched once, and on small pages each 4 KiB costs a page fault. On deal.II
 * step-42's 107,811-dof mesh that was about 82,000 faults and a tenth of the
 * run (doc/theory.md section 9). glibc backs its heap with huge pages only
 * when the tunable glibc.malloc.hugetlb is set at process start, so it is
 * set here, before the solver (and its ~200 libraries) is loaded: this
 * program links nothing but the C library and starts in a millisecond.
 *
 * The process stays the same one (exec): its id, signals, exit status and
 * MPI environment are the solver's. A glibc.malloc.hugetlb the user set
 * (0 turns huge pages off) is left as it is.
 */

#include <dualcontact/base/input_error.h> // ExitCode only

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

namespace
{
  const char *const tunable = "glibc.malloc.hugetlb";

  /** The directory this executable is in, from /proc/self/exe (symbolic links resolved). */
  std::string own_directory()
  {
    char          path[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
    if (n <= 0)
      return ".";
    const std::string self(path, n);
    return self.substr(0, self.find_last_of('/'));
  }

  /** GLIBC_TUNABLES with glibc.malloc.hugetlb=1 added, unless it names that tunable already. */
  void ask_for_huge_pages()
  {
    const char *given = std::getenv("GLIBC_TUNABLES");
    if (given != nullptr && std::strstr(given, tunable) != nullptr)
      return;
    std::string value = given != nullptr && *given != '\0' ? std::string(given) + ":" : "";
    value += std::string(tunable) + "=1";
    setenv("GLIBC_TUNABLES", value.c_str(), 1);
  }
} // namespace

int main(int, char **argv)
{
  ask_for_huge_pages();
  const std::string solver = own_directory() + "/dualcontact-solver";
  execv(solver.c_str(), argv);
  std::fprintf(stderr, "dualcontact: internal error: cannot start %s: %s\n", solver.c_str(),
               std::strerror(errno));
  return dualcontact::ExitCode::internal_error;
}
