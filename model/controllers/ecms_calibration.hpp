// What a causal ECMS needs on top of the DP's costate, calibrated by
// simulating it on the training missions (the DP's own missions, and each of
// their phases): the DP fixes s0 (its costate) and the value of a running
// engine; the period over which a start is amortized, the A-ECMS gain kp and
// the kinetic-energy allowance of its target are what a controller that
// cannot see the mission needs besides (docs/controllers.md). Every
// candidate is judged on the DP's own objective: fuel plus the driveability
// penalties the run pays, with the soc it leaves priced at s0.
#pragma once

#include <vector>

#include "model/controllers/controller_rules.hpp"
#include "model/controllers/p2_controller_sim.hpp"
#include "model/cycles/cycle.hpp"
#include "model/p2/p2_problem.hpp"

namespace hevdp {

struct EcmsCalibration {
  std::vector<double> kp_g_per_soc2 = {250, 500, 1000, 2000, 4000, 8000, 16000};
  // Fractions of m v^2 / 2 the target allows for (kinetic_soc_per_mps2).
  std::vector<double> kinetic_fraction = {0, 0.25, 0.5, 0.75, 1};
  // Start amortization periods: these fractions of the DP's median engine-on
  // run (and 1 s, the start priced in full in its second).
  std::vector<double> amortization_fraction = {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1};
  double soc_band = 0.01;  // |final soc - initial| on every training mission
  double cost_margin = 0.005;  // of the least cost in the band, for the strongest gain
};

// One candidate's runs on every training mission.
struct EcmsTrial {
  bool inside = true;           // feasible and inside the battery window on every mission
  double worst_soc_error = 0;   // max |final soc - initial|
  double cost_corrected_g = 0;  // sum of fuel + penalties - s0 (soc_final - soc_initial)
};

EcmsTrial try_ecms(const EcmsSettings& settings, const std::vector<P2ControllerMission>& missions);
// try_ecms of each candidate, in their order (run in parallel), on the
// missions prepared once.
std::vector<EcmsTrial> try_ecms_each(const std::vector<EcmsSettings>& candidates, const Vehicle& vehicle,
                                     const std::vector<Cycle>& missions, const P2Options& options);

struct EcmsCalibrationResult {
  double kp_g_per_soc2 = 0, kinetic_fraction = 0, kinetic_soc_per_mps2 = 0;
  bool within_band = false;      // some candidate met the band on every mission
  double worst_soc_error = 0;    // of the candidate chosen
  double cost_corrected_g = 0;   // its cost (fuel + penalties) summed over the missions, corrected by s0
  int candidates = 0;
};

// Of the candidates that keep the soc inside the window and within the band
// on every mission, the one with the largest kp whose cost (fuel and
// penalties, corrected by s0 for the remaining soc difference) is within
// cost_margin of the least; among equal kp the least cost, ties to the first
// (kinetic fraction increasing). Without one, the one with the smallest
// worst soc error. Sets rules.ecms's kp and kinetic_soc_per_mps2; runs with
// rules.ecms's start amortization (calibrate_start_amortization first).
EcmsCalibrationResult calibrate_a_ecms(StrategyRules& rules, const Vehicle& vehicle, const std::vector<Cycle>& missions,
                                       const P2Options& options, const EcmsCalibration& calibration = {});

struct StartAmortizationResult {
  double start_amortization_s = 1;
  double cost_corrected_g = 0;  // of the period chosen
  std::vector<double> candidates_s;
  std::vector<double> costs_g;  // per candidate; NaN where a run left the window
};

// The constant-factor ECMS (kp = 0) with each candidate period, on every
// mission: the period of the least cost (ties to the shorter) that keeps the
// soc in the window. Only with a start penalty (otherwise 1 s, nothing run).
// Sets rules.ecms.start_amortization_s and start_penalty_g.
StartAmortizationResult calibrate_start_amortization(StrategyRules& rules, const Vehicle& vehicle,
                                                     const std::vector<Cycle>& missions, const P2Options& options,
                                                     const EcmsCalibration& calibration = {});

}  // namespace hevdp
