// Every build of the vectorized loops (fallback/line_lanes.hpp) that this CPU
// can run, for the tests that compare each against the reference. CI may
// run only the SSE2 build, so the test says which ran and which this CPU
// lacks (stdout and the ctest/XML property "instruction_sets"), so that a CPU
// without AVX-512 shows as such rather than as a silent pass.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <utility>

#include "fallback/line_lanes.hpp"

namespace hevdp::testing {

// check(isa, name) for each build this CPU has; then the report.
template <class Check>
void on_every_instruction_set(Check&& check) {
  const std::pair<dp::line::Isa, const char*> builds[] = {
      {dp::line::Isa::kBaseline, "SSE2"}, {dp::line::Isa::kAvx2, "AVX2"}, {dp::line::Isa::kAvx512, "AVX-512"}};
  std::string ran, not_on_this_cpu;
  for (const auto& [isa, name] : builds) {
    if (!dp::line::supported(isa)) {
      not_on_this_cpu += std::string(not_on_this_cpu.empty() ? "" : " ") + name;
      continue;
    }
    check(isa, name);
    ran += std::string(ran.empty() ? "" : " ") + name;
  }
  const std::string report =
      "ran: " + ran + "; not on this CPU: " + (not_on_this_cpu.empty() ? "none" : not_on_this_cpu);
  std::cout << "[ instruction sets ] " << report << std::endl;
  ::testing::Test::RecordProperty("instruction_sets", report);
  EXPECT_NE(ran.find("SSE2"), std::string::npos);  // the baseline runs on every x86-64 CPU
}

}  // namespace hevdp::testing
