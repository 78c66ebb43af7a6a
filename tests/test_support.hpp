// Helpers shared by the tests: the CPU reference settings and running the
// hevdp program with its stderr and exit code captured.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/p2_solve.hpp"

namespace hevdp::testing {

// The structure-aware CPU backend; structure_aware_test.cpp and opencl_test.cpp
// prove that every backend gives the scalar reference's bits.
inline SolveSettings cpu_backend() {
  SolveSettings s;
  s.backend.kind = "cpu";
  return s;
}

struct ProgramRun {
  int exit_code;
  std::string stderr_text;
};

// Runs `env HEVDP_BINARY args`, stdout discarded; stderr goes through a file in `scratch_dir`.
inline ProgramRun run_hevdp(const std::string& env, const std::string& args, const std::filesystem::path& scratch_dir) {
  const std::string err = (scratch_dir / "stderr.txt").string();
  const std::string cmd = env + " " + HEVDP_BINARY + " " + args + " > /dev/null 2> " + err;
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

}  // namespace hevdp::testing
