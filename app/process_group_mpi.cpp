// The MPI implementation of ProcessGroup; built only with HEVDP_WITH_MPI.
#include <mpi.h>

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "app/process_group.hpp"

namespace hevdp::app {
namespace {

int checked_count(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a result of more than 2 GiB cannot be sent in one message");
  return static_cast<int>(n);
}

class MpiWorld : public ProcessGroup {
 public:
  // OpenMP and PoCL run threads of their own, but only the main thread calls
  // MPI: FUNNELED is the level needed, and a library that grants less is refused.
  MpiWorld(int& argc, char**& argv) {
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_FUNNELED) {
      if (rank_ == 0)
        std::fputs("hevdp: failed: the MPI library grants no thread support (MPI_THREAD_FUNNELED is needed)\n", stderr);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  ~MpiWorld() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::string> gather(const std::string& mine) override {
    int length = checked_count(mine.size());
    std::vector<int> lengths(is_root() ? size_ : 0);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      offsets[r] = checked_count(total);
      total += static_cast<std::size_t>(lengths[r]);
    }
    checked_count(total);
    std::string buffer(total, '\0');
    MPI_Gatherv(mine.data(), length, MPI_CHAR, buffer.data(), lengths.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (std::size_t r = 0; r < lengths.size(); ++r) out.push_back(buffer.substr(offsets[r], lengths[r]));
    return out;
  }

  std::string broadcast(const std::string& from_root) override {
    int length = is_root() ? checked_count(from_root.size()) : 0;
    MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string buffer = is_root() ? from_root : std::string(static_cast<std::size_t>(length), '\0');
    MPI_Bcast(buffer.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
    return buffer;
  }

  [[noreturn]] void abort(int exit_code) override {
    MPI_Abort(MPI_COMM_WORLD, exit_code);
    std::abort();  // MPI_Abort does not return; this tells the compiler so
  }

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace

std::unique_ptr<ProcessGroup> mpi_world(int& argc, char**& argv) { return std::make_unique<MpiWorld>(argc, argv); }

}  // namespace hevdp::app
