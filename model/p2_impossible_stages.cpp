#include "p2_impossible_stages.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "errors.hpp"
#include "host/dp_solver.hpp"
#include "p2_physics.h"

namespace hevdp {
namespace {

// Engine and e-machine at their full-load torque in the gear that gives the
// most, at the wheels (through the gear's efficiency).
double wheel_power_max_W(const dp_real* p, double speed_mps) {
  double best = 0;
  for (int g = 0; g < (int)p[P2_N_GEARS]; ++g) {
    const double speed = speed_mps / p[P2_WHEEL_RADIUS_M] * p[P2_FINAL_DRIVE_RATIO] * p[P2_GEAR_RATIO_0 + g];
    const double em_speed = speed * p[P2_COUPLER_RATIO];
    const double em_Nm = em_speed <= p[P2_EM_SPEED_MAX] ? p2_lookup1(p, P2_TAB_EM_TORQUE_MAX, em_speed) : 0.0;
    const double torque = p2_engine_torque_available(p, speed) + em_Nm * p[P2_COUPLER_RATIO];
    best = std::max(best, torque * speed * p[P2_GEAR_EFFICIENCY_0 + g]);
  }
  return best;
}

}  // namespace

std::vector<ImpossibleStage> find_impossible_stages(const dp::Problem& problem, const dp::Model& model) {
  const dp_real* p = problem.params.data();
  std::vector<ImpossibleStage> out;
  for (int k : dp::FeasibilityCheck(problem, model).stages_without_feasible_control()) {
    ImpossibleStage s;
    s.stage = k;
    s.time_s = k * p[P2_DT_S];
    s.speed_mps = problem.exo_at(k)[P2_EXO_SPEED_MPS];
    s.accel_mps2 = problem.exo_at(k)[P2_EXO_ACCEL_MPS2];
    s.wheel_power_demand_W = p2_tractive_force_N(p, s.speed_mps, s.accel_mps2) * s.speed_mps;
    s.wheel_power_max_W = wheel_power_max_W(p, s.speed_mps);
    out.push_back(s);
  }
  return out;
}

std::string describe_impossible_stages(const std::vector<ImpossibleStage>& stages, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < stages.size() && i < limit; ++i) {
    const ImpossibleStage& s = stages[i];
    out += fmt::format("\n  step {} (t = {:g} s): {:.1f} km/h, {:+.2f} m/s2, {:.1f} kW at the wheels, at most {:.1f} kW",
                       s.stage, s.time_s, s.speed_mps * 3.6, s.accel_mps2, s.wheel_power_demand_W / 1000,
                       s.wheel_power_max_W / 1000);
  }
  if (stages.size() > limit) out += fmt::format("\n  and {} more", stages.size() - limit);
  return out;
}

double clip_impossible_stages(dp::Problem& problem, const dp::Model& model, const std::vector<ImpossibleStage>& stages) {
  const dp::FeasibilityCheck check(problem, model);
  const dp_real* p = problem.params.data();
  double missed_J = 0;
  for (const ImpossibleStage& s : stages) {
    dp_real& accel = problem.exo[static_cast<std::size_t>(s.stage) * problem.n_exo + P2_EXO_ACCEL_MPS2];
    // No tractive force at all (the wheels coast) is the floor to search from.
    double feasible = -p2_tractive_force_N(p, s.speed_mps, 0.0) / p[P2_MASS_KG];
    double infeasible = s.accel_mps2;
    accel = feasible;
    if (!check.stage_has_feasible_control(s.stage))
      throw InputError(fmt::format("step {} (t = {:g} s) cannot be driven even without tractive force", s.stage,
                                   s.time_s));
    while (infeasible - feasible > 1e-9) {
      accel = 0.5 * (feasible + infeasible);
      (check.stage_has_feasible_control(s.stage) ? feasible : infeasible) = accel;
    }
    accel = feasible;
    missed_J += p[P2_MASS_KG] * (s.accel_mps2 - feasible) * s.speed_mps * p[P2_DT_S];
  }
  return missed_J;
}

ClippedStages refuse_or_clip_impossible_stages(dp::Problem& problem, const dp::Model& model,
                                               const std::string& mission, bool clip) {
  const std::vector<ImpossibleStage> impossible = find_impossible_stages(problem, model);
  if (!impossible.empty() && !clip)
    throw InputError(fmt::format(
        "mission {}: {} step(s) ask for more than the powertrain can deliver, at any soc (no control is feasible "
        "there, so no grid can solve the mission):{}\n--clip-infeasible drives them at the powertrain's limit instead",
        mission, impossible.size(), describe_impossible_stages(impossible)));
  ClippedStages clipped;
  if (!impossible.empty()) {
    clipped.wheel_energy_missed_J = clip_impossible_stages(problem, model, impossible);
    clipped.count = static_cast<int>(impossible.size());
  }
  return clipped;
}

}  // namespace hevdp
