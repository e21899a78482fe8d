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
 *
 * A run that no MPI launcher started (one process) asks Open MPI for its
 * ob1 point-to-point layer, the one it uses within a node, unless
 * OMPI_MCA_pml is set: left to choose, Open MPI opens its other layers too
 * at every start, and their network libraries (libfabric, UCX) probe for
 * hardware a single process never uses; that was 0.2 s of a 0.8 s start.
 * Under mpirun the choice stays Open MPI's (a cluster's network may want
 * another layer).
 *
 * `dualcontact --version` and `dualcontact --help` alone are answered here,
 * with the solver's own text (base/startup_text.h; the versions as the
 * build configured them, not from the libraries), in a millisecond instead of the
 * second the solver's libraries and MPI take to start. Under mpirun only
 * the first rank prints, as the solver does.
 */

#include <dualcontact/base/input_error.h> // ExitCode only
#include <dualcontact/base/startup_text.h>

#include "version_config.h"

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

  /** Whether an MPI launcher (Open MPI's, or a PMI one) started this process. */
  bool started_by_mpi_launcher()
  {
    for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
      if (std::getenv(name) != nullptr)
        return true;
    return false;
  }

  /** A single process: Open MPI's shared-memory point-to-point layer, unless the user chose one. */
  void prefer_local_transport()
  {
    if (!started_by_mpi_launcher())
      setenv("OMPI_MCA_pml", "ob1", 0);
  }

  /** Whether this process is a rank other than the first of an MPI job (Open MPI, MPICH). */
  bool later_rank()
  {
    for (const char *name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK"})
      if (const char *rank = std::getenv(name))
        return std::strcmp(rank, "0") != 0;
    return false;
  }

  /** --version or --help as the only argument: answered without the solver. */
  bool answered_here(const int argc, char **argv)
  {
    if (argc != 2 || (std::strcmp(argv[1], "--version") != 0 && std::strcmp(argv[1], "--help") != 0))
      return false;
    if (later_rank())
      return true;
    if (std::strcmp(argv[1], "--help") == 0)
      std::fputs(dualcontact::usage_text(), stdout);
    else
      std::printf("%s\n", dualcontact::version_line_of(DUALCONTACT_VERSION, DUALCONTACT_GIT_REVISION,
                                                       DUALCONTACT_DEALII_VERSION, DUALCONTACT_TRILINOS_VERSION)
                            .c_str());
    return true;
  }
} // namespace

int main(int argc, char **argv)
{
  if (answered_here(argc, argv))
    return dualcontact::ExitCode::converged;
  ask_for_huge_pages();
  prefer_local_transport();
  const std::string solver = own_directory() + "/dualcontact-solver";
  execv(solver.c_str(), argv);
  std::fprintf(stderr, "dualcontact: internal error: cannot start %s: %s\n", solver.c_str(),
               std::strerror(errno));
  return dualcontact::ExitCode::internal_error;
}
