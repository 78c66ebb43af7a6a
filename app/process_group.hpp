// The processes of one run: all ranks of `mpirun -n N hevdp ...` when hevdp is
// built with MPI, otherwise (or without mpirun) just this process. Commands
// split independent work (sweep points, tunings, strategies) over the ranks;
// only the root prints and writes the result folder.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hevdp::app {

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

// The same for results of any type: they cross between ranks as text
// (`encode`, then `decode` on every rank; summaries as JSON, which round-trips
// them to the bit) only when there are several ranks. In a single process the
// values are returned as `work` made them, never encoded.
template <class T, class Work, class Encode, class Decode>
std::vector<T> run_distributed(ProcessGroup& group, int n, Work work, Encode encode, Decode decode) {
  std::vector<T> out;
  out.reserve(static_cast<size_t>(n));
  if (group.size() == 1) {
    for (int i = 0; i < n; ++i) out.push_back(work(i));
    return out;
  }
  const std::vector<std::string> text =
      run_distributed(group, n, std::function<std::string(int)>([&](int i) { return encode(work(i)); }));
  for (const std::string& t : text) out.push_back(decode(t));
  return out;
}

}  // namespace hevdp::app
