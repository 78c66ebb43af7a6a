// What a solved p2 strategy did, step by step and in summary: the metrics of
// the paper's Tables 2 and 3.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/cycles/cycle.hpp"
#include "host/dp_solver.hpp"
#include "model/p2/p2_problem.hpp"

namespace hevdp {

struct P2Step {
  double time_s = 0;
  double speed_mps = 0;  // stage mean
  double accel_mps2 = 0;
  int gear = 0;  // 1-based
  double alpha = 0;
  int mode = 0;  // P2_MODE_*
  int engine_on = 0;
  double engine_speed_rad_s = 0, engine_torque_Nm = 0;
  double em_speed_rad_s = 0, em_torque_Nm = 0;
  double torque_demand_Nm = 0, friction_brake_torque_Nm = 0;
  double fuel_rate_g_s = 0;
  double battery_power_W = 0, battery_current_A = 0;
  double soc = 0;  // at the start of the step
  double powertrain_torque_Nm = 0, powertrain_torque_max_Nm = 0;
  int reserve_applies = 0;
  double gear_penalty_g = 0, start_penalty_g = 0, reserve_penalty_g = 0;
  double stage_cost_g = 0;
};

struct ModeShares {
  double pure_electric = 0;  // includes braking and standstill (engine off, as the paper's shares sum to 1)
  double pure_thermal = 0;
  double power_split = 0;
  double battery_charging = 0;
  double braking = 0;     // part of pure_electric
  double standstill = 0;  // part of pure_electric
};

struct P2Summary {
  std::string name;
  Penalties penalties;
  std::string cycle_name;
  double distance_km = 0, duration_s = 0;
  double fuel_g = 0, fuel_l_per_100km = 0;
  double soc_initial = 0, soc_final = 0;
  bool soc_final_in_window = true;  // the final-state window was met
  int gear_shifts = 0, engine_starts = 0;
  double gear_shifts_per_min = 0, engine_starts_per_min = 0;
  double torque_reserve_mean = 0;  // mean of 1 - T_pwt/T_pwt,max where the reserve penalty applies
  ModeShares mode_shares;
  double total_cost_g = 0;  // the DP objective of the forward simulation
  // Steps clipped to the powertrain's limit (P2Options::clip_impossible_stages)
  // and the wheel energy they did not deliver.
  int clipped_steps = 0;
  double wheel_energy_missed_kJ = 0;
  bool brake_blending = true;                 // P2Options
  std::optional<double> final_soc_penalty_g;  // P2Options: unset, the final window is a constraint
  bool feasible = true;
  int first_infeasible_step = -1;  // when not feasible: the step where the trajectory leaves the feasible states
  // How far the soc strays past the grid's bounds (0 when it stays within),
  // from which step (-1: never): the grid's approximation error when the
  // initial violation is <= 0.
  double soc_outside_grid = 0;
  int first_step_outside_grid = -1;
  // The DP's level-set value at the initial state (soc units): > 0 when the
  // backward pass found no strategy that keeps the soc grid and ends in the
  // final window (not written to summary.json: a solve refuses it).
  double initial_violation = 0;
  dp::UniformRange soc_grid, alpha_grid;
  double solve_seconds = 0;
  std::string backend, device, precision = "double";
  // The memory mode (dp::MemoryEstimate): 0 for the full store of every
  // stage's value rows; else checkpointed. summary.json names it only then.
  int checkpoint_spacing = 0;
  int checkpoints = 0;
  dp::RecomputeCounts recomputed;  // checkpointed: what the forward pass recomputed
};

// The DP's costate along a trajectory, one sample per step (model/p2/p2_costate.hpp).
struct P2CostateSample {
  double time_s = 0;
  double soc = 0;  // at the start of the step, as in trajectory.csv
  // dJ_{k+1}/dsoc, g per unit soc, at the state step k reaches (its soc and
  // the gear and engine state it chose): the price of soc that step k's
  // decision was weighed against. NaN where a stencil point has no feasible
  // strategy (level-set value > 0) or the stencil does not fit on the grid.
  double costate_g = 0;
  // d2J_{k+1}/dsoc2 from the same stencil, g per unit soc squared: how the
  // price changes with soc (the gain of the soc feedback of A-ECMS).
  double curvature_g = 0;
  // J_{k+1}(engine on) - J_{k+1}(engine off) at the same soc and gear: the
  // costate of the engine-state memory dimension, what the rest of the
  // mission gains from having the engine running already (down to -phi_start:
  // a start saved). NaN where either value has no feasible strategy.
  double engine_on_value_g = 0;
};


struct P2Run {
  P2Summary summary;
  std::vector<P2Step> steps;
  std::vector<P2CostateSample> costate;  // filled by P2Solver::solve; empty for runs without a cost-to-go
};

// Re-evaluates each step of a forward simulation through the shared physics.
P2Run describe_p2_run(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const dp::Problem& problem,
                      const dp::ForwardResult& forward);

const char* p2_mode_name(int mode);

// fuel / reference - 1; undefined (nullopt) when the reference run uses no
// fuel (a short mission driven electrically), where any increase is infinite.
std::optional<double> relative_fuel_increase(double fuel_g, double reference_fuel_g);

}  // namespace hevdp
