// Test helper of tests/dp_export/check_h5py.py: solves as `hevdp solve ARGS`
// does, in process, and writes the solver's own arrays of one stage as raw
// little-endian bytes (PREFIX.cost_to_go, PREFIX.violation: n_states doubles;
// PREFIX.policy: n_states indices of the policy's width), so that the test
// can compare them bit for bit with what the HDF5 export holds.
//
//   dp_export_dump STAGE PREFIX solve ARGS...
#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "app/p2_setup.hpp"
#include "cli/command_line.hpp"
#include "host/dp_policy_store.hpp"

namespace {

void write_raw(const std::string& path, const void* data, std::size_t bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    fmt::print(stderr, "usage: dp_export_dump STAGE PREFIX solve ARGS...\n");
    return 2;
  }
  using namespace hevdp;
  const int stage = std::atoi(argv[1]);
  const std::string prefix = argv[2];
  cli::CommandLine cl;
  cl.app.parse(argc - 2, argv + 2);  // "solve ARGS..." as the program's own argv after its name
  const app::P2Request& o = cl.solve_request.p2;
  auto group = app::single_process();
  app::RunListener silent;
  const app::Setup setup = app::load_setup(o, silent, *group);
  SolveSettings settings = app::solve_settings(o, silent);
  settings.full_store = true;  // it reads a stage's rows from the sink
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, settings);
  bool dumped = false;
  solver.solve(cl.solve_request.penalties, cl.solve_request.name, {}, [&](const dp::Problem& problem, const dp::Solution& s, const P2Run&) {
    if (stage < 0 || stage > problem.n_stages - 1) throw std::runtime_error("stage out of range");
    const std::size_t n = static_cast<std::size_t>(s.n_states);
    write_raw(prefix + ".cost_to_go", s.cost_to_go_at(stage), n * sizeof(dp_real));
    write_raw(prefix + ".violation", s.violation_at(stage), n * sizeof(dp_real));
    const std::size_t width = static_cast<std::size_t>(s.policy.bytes_per_entry());
    write_raw(prefix + ".policy", s.policy.bytes().data() + stage * n * width, n * width);
    dumped = true;
  });
  return dumped ? 0 : 1;
}
