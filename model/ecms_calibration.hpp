// The soc feedback of A-ECMS calibrated on the training missions: the DP
// fixes s0 (its costate); the gain kp and the kinetic-energy allowance of the
// target are what a causal controller needs on top to sustain the charge
// without knowing the mission, so they are chosen by simulating the A-ECMS on
// the missions the DP solved (docs/controllers.md).
#pragma once

#include <vector>

#include "controller_rules.hpp"
#include "cycle.hpp"
#include "p2_problem.hpp"

namespace hevdp {

struct EcmsCalibration {
  std::vector<double> kp_g_per_soc2 = {250, 500, 1000, 2000, 4000, 8000, 16000};
  // Fractions of m v^2 / 2 the target allows for (kinetic_soc_per_mps2).
  std::vector<double> kinetic_fraction = {0, 0.25, 0.5, 0.75, 1};
  double soc_band = 0.01;  // |final soc - initial| on every training mission
  double fuel_margin = 0.005;  // of the least fuel in the band, for the strongest gain
};

struct EcmsCalibrationResult {
  double kp_g_per_soc2 = 0, kinetic_fraction = 0, kinetic_soc_per_mps2 = 0;
  bool within_band = false;      // some candidate met the band on every mission
  double worst_soc_error = 0;    // of the candidate chosen
  double fuel_corrected_g = 0;   // summed over the missions, corrected by s0 for the soc difference
  int candidates = 0;
};

// Of the candidates that keep the soc inside the window and within the band
// on every mission, the one with the largest kp whose fuel (corrected by s0
// for the remaining soc difference) is within fuel_margin of the least; among
// equal kp the least fuel, ties to the first (kinetic fraction increasing).
// Without one, the one with the smallest worst soc error. Sets rules.ecms's kp and kinetic_soc_per_mps2.
EcmsCalibrationResult calibrate_a_ecms(StrategyRules& rules, const Vehicle& vehicle, const std::vector<Cycle>& missions,
                                       const P2Options& options, const EcmsCalibration& calibration = {});

}  // namespace hevdp
