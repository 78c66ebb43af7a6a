// The tiny plane-form model (plane_model.h) bound to the DP engine, and
// problems on it: grids whose sizes are not multiples of the block widths
// (plane::kLanes on the CPU, DP_LANES in OpenCL), with a terminal window on
// the charge as a level-set violation.
#pragma once

#include "fallback/shared_header_model.hpp"
#include "plane_model.h"

#include <vector>

const char* hevdp_embedded_plane_model_h();
const char* hevdp_embedded_plane_lanes_h();

namespace hevdp::dp {

struct CellFunctions {
  static KernelSource kernel_source() { return {"plane_model.h", hevdp_embedded_plane_model_h()}; }
  static constexpr const char* kName = "cell";
  static constexpr int kIntermediate = CELL_N_INTERMEDIATE;
  static constexpr int kStateIntermediate = CELL_N_STATE_INTERMEDIATE;
  static void prepare_control(const dp_real* p, const dp_real* e, const dp_real* u, dp_real* i) {
    cell_prepare_control(p, e, u, i);
  }
  static void prepare_state(const dp_real* p, const dp_real* x, dp_real* s) { cell_prepare_state(p, x, s); }
  static dp_real transition(const dp_real* p, const dp_real* e, const dp_real* i, const dp_real* s, const dp_real* x,
                            const dp_real* u, dp_real* xn) {
    return cell_transition(p, e, i, s, x, u, xn);
  }
  static dp_real memory_penalty(const dp_real* p, const dp_real* x, const dp_real* xn) {
    return cell_memory_penalty(p, x, xn);
  }
  // The plane form (kernels/dp_common.h).
  static constexpr bool kPlaneForm = true;
  static constexpr int kPlaneLanesAlong = 1;  // the tests run both (StructureAwareStage's plane_lanes_along)
  static dp_real plane_cost(const dp_real* p, const dp_real* inter) { return cell_plane_cost(p, inter); }
  static dp_real plane_next(const dp_real* p, const dp_real* inter, const dp_real* sinter, int sinter_stride,
                            dp_real x0, dp_real x1, dp_real* x1_next) {
    return cell_plane_next(p, inter, sinter, sinter_stride, x0, x1, x1_next);
  }
  static KernelSource plane_lanes_source() { return {"plane_lanes.h", hevdp_embedded_plane_lanes_h()}; }
  // plane::run_blocks for this model, in plane_model_lanes.cpp.
  static void plane_blocks(line::Isa isa, const plane::Stage& s, int begin, int end, const plane::Scratch& w);
};
using CellModel = SharedHeaderModel<CellFunctions>;

// Charge 0.2:step:0.8 (n_charge nodes) x temperature -10:step:20
// (n_temperature nodes, its edges weighted in the level-set value by
// temperature_edge_weight), battery power -0.6:0.15:0.6 (9 controls), the
// demand of each stage; the charge must end at 0.5 or above.
inline Problem cell_problem(int n_charge, int n_temperature, std::vector<dp_real> demand,
                            double temperature_edge_weight = 1) {
  Problem p;
  p.states.add_continuous("charge", {0.2, 0.6 / (n_charge - 1), 0.8});
  p.states.add_continuous("temperature", {-10.0, 30.0 / (n_temperature - 1), 20.0}, temperature_edge_weight);
  p.controls.add("power", {-0.6, -0.45, -0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6});
  p.n_stages = static_cast<int>(demand.size());
  p.n_exo = 1;
  p.exo = demand;
  p.params.assign(CELL_N_PARAMS, 0.0);
  p.params[CELL_FUEL] = 2.5;
  p.params[CELL_WEAR] = 0.3;
  p.params[CELL_ENGINE_MAX] = 1.0;
  p.params[CELL_R20] = 0.05;
  p.params[CELL_R_SLOPE] = 0.02;
  p.params[CELL_CURRENT_MAX] = 0.5;
  p.params[CELL_CHARGE_PER_CURRENT] = 0.07;
  p.params[CELL_HEATING] = 200.0;  // a current of 0.5 warms past 20 from 19, and
  p.params[CELL_COOLING] = 0.05;   // no current cools past -10 from -10
  p.params[CELL_AMBIENT] = -20.0;
  const dp_state_grid g = p.states.to_shared();
  for (int s = 0; s < g.n_states; ++s) {
    const double charge = dp_state_value(&g, 0, dp_state_index(&g, s, 0));
    p.terminal_cost.push_back(0.0);
    p.terminal_violation.push_back(0.5 - charge);
  }
  return p;
}

}  // namespace hevdp::dp
