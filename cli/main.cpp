#include <csignal>
#include <cstdlib>

#include "cli/app.hpp"

#ifdef HEVDP_WITH_MPI
namespace {

// Started by mpirun (Open MPI, or a PMI launcher)? A plain run stays a single
// process and never initializes MPI.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace
#endif

int main(int argc, char** argv) {
  // Past a file size limit (ulimit -f) a write then fails with EFBIG instead of
  // killing the process, so the output folder's staging is removed (cli/output_dir).
  std::signal(SIGXFSZ, SIG_IGN);
#ifdef HEVDP_WITH_MPI
  if (launched_by_mpi()) {
    auto world = hevdp::app::mpi_world(argc, argv);
    return hevdp::cli::run(argc, argv, *world);
  }
#endif
  return hevdp::cli::run(argc, argv);
}
