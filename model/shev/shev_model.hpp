// The series hybrid of model/shev/shev_physics.h bound to the generic DP engine.
#pragma once

#include "dp_common.h"
#include "fallback/shared_header_model.hpp"
#include "model/shev/shev_physics.h"

const char* hevdp_embedded_shev_physics_h();
const char* hevdp_embedded_shev_lanes_h();

namespace hevdp::shev {

struct ShevFunctions {
  static dp::KernelSource kernel_source() { return {"shev_physics.h", hevdp_embedded_shev_physics_h()}; }
  static constexpr const char* kName = "shev";
  static constexpr int kIntermediate = SHEV_N_INTERMEDIATE;
  static constexpr int kStateIntermediate = SHEV_N_STATE_INTERMEDIATE;
  static void prepare_control(const dp_real* p, const dp_real* exo, const dp_real* u, dp_real* inter) {
    shev_prepare_control(p, exo, u, inter);
  }
  static void prepare_state(const dp_real* p, const dp_real* x, dp_real* sinter) { shev_prepare_state(p, x, sinter); }
  static dp_real transition(const dp_real* p, const dp_real* exo, const dp_real* inter, const dp_real* sinter,
                            const dp_real* x, const dp_real* u, dp_real* x_next) {
    return shev_transition(p, exo, inter, sinter, x, u, x_next);
  }
  static dp_real memory_penalty(const dp_real* p, const dp_real* x, const dp_real* x_next) {
    return shev_memory_penalty(p, x, x_next);
  }
  // The line form (soc alone: the one-state experiments).
  static constexpr bool kLineForm = true;
  static dp_real line_cost(const dp_real* p, const dp_real* inter) { return shev_line_cost(p, inter); }
  static dp_real line_next(const dp_real* p, const dp_real* inter, const dp_real* sinter, int sinter_stride,
                           dp_real soc) {
    return shev_line_next(p, inter, sinter, sinter_stride, soc);
  }
  static void line_memory(const dp_real* p, const dp_real* inter, const dp_real* u, dp_real* x_next) {
    shev_line_memory(p, inter, u, x_next);
  }
  static dp::KernelSource line_lanes_source() { return {"shev_lanes.h", hevdp_embedded_shev_lanes_h()}; }
  // The plane form (soc and temperature: the two-state experiment).
  static constexpr bool kPlaneForm = true;
  // Lanes along the soc: neighbouring socs draw almost the same current, so
  // their next states keep their spacing; neighbouring temperatures differ in
  // resistance, and their next temperatures bunch up (a block of 32 of them
  // loaded its corners one at a time in 58 % of the control-blocks at soc
  // step 0.004 x 0.5 C).
  static constexpr int kPlaneLanesAlong = SHEV_X_SOC;
  static dp_real plane_cost(const dp_real* p, const dp_real* inter) { return shev_plane_cost(p, inter); }
  static dp_real plane_next(const dp_real* p, const dp_real* inter, const dp_real* sinter, int sinter_stride,
                            dp_real soc, dp_real temperature, dp_real* temperature_next) {
    return shev_plane_next(p, inter, sinter, sinter_stride, soc, temperature, temperature_next);
  }
  static dp::KernelSource plane_lanes_source() { return line_lanes_source(); }
  // dp::line::run_blocks and dp::plane::run_blocks for the series hybrid, in
  // model/shev/shev_lanes.cpp.
  static void line_blocks(dp::line::Isa isa, const dp::line::Stage& s, int begin, int end, const dp::line::Scratch& w);
  static void plane_blocks(dp::line::Isa isa, const dp::plane::Stage& s, int begin, int end,
                           const dp::plane::Scratch& w);
};

using ShevModel = dp::SharedHeaderModel<ShevFunctions>;

}  // namespace hevdp::shev
