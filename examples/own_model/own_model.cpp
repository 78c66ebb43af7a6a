// The tank model (tank_model.h) on the generic engine: one day of hourly
// stages, solved on the reference, cpu and OpenCL backends. The backends must
// agree bit for bit (cost-to-go of every stage, and the forward pass); the
// program says so and fails otherwise.
#include <hevdp/engine.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "tank_model.h"

const char* hevdp_embedded_tank_model_h();  // from hevdp_embed_sources (CMakeLists.txt)

namespace {

namespace dp = hevdp::dp;

// The shared header's functions, as the engine's SharedHeaderModel takes them.
HEVDP_SHARED_HEADER_FUNCTIONS(TankFunctions, tank, TANK_N_INTERMEDIATE, TANK_N_STATE_INTERMEDIATE, "tank_model.h",
                              hevdp_embedded_tank_model_h);
using TankModel = dp::SharedHeaderModel<TankFunctions>;

// 24 hourly stages: demand peaks in the morning and evening, energy is cheap at night.
dp::Problem tank_problem() {
  dp::Problem p;
  p.states.add_continuous("level", {0.0, 0.5, 20.0});
  p.states.add_discrete("pump_on", 2, /*memory=*/true);
  p.controls.add("rate", {0, 1, 2, 3, 4});
  p.n_stages = 24;
  p.n_exo = 2;
  for (int h = 0; h < p.n_stages; ++h) {
    const double demand = (h >= 6 && h < 9) || (h >= 18 && h < 22) ? 2.5 : 1.0;
    const double price = h < 6 || h >= 23 ? 0.10 : 0.30;
    p.exo.insert(p.exo.end(), {demand, price});
  }
  p.params = {0.01, 0.5};  // holding cost per unit level and stage, pump start cost
  const dp_state_grid g = p.states.to_shared();
  for (int s = 0; s < g.n_states; ++s) {  // end the day at least half full
    const double level = dp_state_value(&g, 0, dp_state_index(&g, s, 0));
    p.terminal_cost.push_back(level >= 10 ? 0.0 : INFINITY);
  }
  return p;
}

}  // namespace

int main() {
  try {
    const dp::Problem problem = tank_problem();
    const TankModel model;
    std::vector<dp_real> first_cost_to_go;
    double first_total = 0;
    for (const char* kind : {"reference", "cpu", "opencl"}) {
      dp::BackendChoice choice;
      choice.kind = hevdp::dp::parse_backend(kind);  // "opencl" fails (InputError) when no device with fp64 is there
      auto stage = dp::make_bellman_stage(problem, model, choice, [](const std::string& message, bool warning) {
        std::fprintf(stderr, "%s%s\n", warning ? "warning: " : "", message.c_str());
      });
      const dp::Solution solution = dp::solve_backward(problem, model, *stage, dp::available_memory_bytes());
      const dp::ForwardResult run = dp::forward_value_based(problem, model, solution, {5.0, 0.0});
      std::printf("%-9s on %s: total cost %.6f, feasible %s, rates", kind, stage->device_name().c_str(),
                  run.total_cost, run.feasible ? "yes" : "no");
      for (long long c : run.controls) std::printf(" %g", problem.controls.dims()[0].values[c]);
      std::printf("\n");
      if (first_cost_to_go.empty()) {
        first_cost_to_go.assign(solution.cost_to_go.begin(), solution.cost_to_go.end());
        first_total = run.total_cost;
      } else if (std::memcmp(first_cost_to_go.data(), solution.cost_to_go.data(),
                             first_cost_to_go.size() * sizeof(dp_real)) != 0 ||
                 run.total_cost != first_total) {
        std::fprintf(stderr, "own_model: %s differs from the reference\n", kind);
        return 1;
      }
    }
    std::printf("all backends agree bit for bit\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "own_model: %s\n", e.what());
    return 1;
  }
  return 0;
}
