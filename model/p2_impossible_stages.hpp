// Seconds of a mission that the powertrain cannot drive at all: no control is
// feasible at any soc (dp::FeasibilityCheck), typically a wheel power above
// what engine and e-machine deliver together. Found before the backward
// pass, reported as bad input, or, when asked, clipped to what the
// powertrain can do.
#pragma once

#include <string>
#include <vector>

#include "host/dp_model.hpp"
#include "host/dp_problem.hpp"

namespace hevdp {

struct ImpossibleStage {
  int stage = 0;
  double time_s = 0;
  double speed_mps = 0, accel_mps2 = 0;   // the stage's (P2_EXO_*)
  double wheel_power_demand_W = 0;        // tractive force times speed
  double wheel_power_max_W = 0;           // engine and e-machine at full torque, best gear, before battery limits
};

std::vector<ImpossibleStage> find_impossible_stages(const dp::Problem& problem, const dp::Model& model);

// "step 1021 (t = 1021 s): 112.3 km/h, +2.10 m/s2, 81.2 kW at the wheels, at most 64.0 kW" per stage, at most
// `limit` of them and a count of the rest.
std::string describe_impossible_stages(const std::vector<ImpossibleStage>& stages, std::size_t limit = 8);

// Lowers the acceleration of each impossible stage, in place, to the highest
// the powertrain can drive (bisection to 1e-9 m/s2); the speed profile is
// kept. Returns the wheel energy not delivered, in J (mass x lost
// acceleration x speed x dt, summed). Throws InputError for a stage that no
// acceleration makes feasible.
double clip_impossible_stages(dp::Problem& problem, const dp::Model& model, const std::vector<ImpossibleStage>& stages);

// What every forward simulation of a mission does first: refuse its
// impossible stages (InputError naming them and the option), or with `clip`
// clip them. Returns how many were clipped and the wheel energy missed (J).
struct ClippedStages {
  int count = 0;
  double wheel_energy_missed_J = 0;
};
ClippedStages refuse_or_clip_impossible_stages(dp::Problem& problem, const dp::Model& model,
                                               const std::string& mission, bool clip);

}  // namespace hevdp
