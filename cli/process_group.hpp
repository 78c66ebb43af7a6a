// The processes of one run: all ranks of `mpirun -n N hevdp ...` when hevdp is
// built with MPI, otherwise (or without mpirun) just this process. Commands
// split independent work (sweep points, tunings, strategies) over the ranks;
// only the root prints and writes the result folder.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hevdp::cli {

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }
  // On the root: every rank's string, in rank order. Elsewhere: empty.
  virtual std::vector<std::string> gather(const std::string& mine) = 0;
  // Every rank gets the root's string.
  virtual std::string broadcast(const std::string& from_root) = 0;
  // Ends every rank: a failure on one rank must not leave the others waiting.
  [[noreturn]] virtual void abort(int exit_code) = 0;
};

std::unique_ptr<ProcessGroup> single_process();
#ifdef HEVDP_WITH_MPI
// Initializes MPI (MPI_Init); the group finalizes it when destroyed.
std::unique_ptr<ProcessGroup> mpi_world(int& argc, char**& argv);
#endif

// Item i runs on rank i % size; every rank returns all n results in index
// order (gathered on the root, then broadcast), so the outcome does not depend
// on the number of ranks.
std::vector<std::string> run_distributed(ProcessGroup& group, int n, const std::function<std::string(int)>& work);

}  // namespace hevdp::cli
