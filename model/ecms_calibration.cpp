#include "ecms_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace hevdp {

EcmsCalibrationResult calibrate_a_ecms(StrategyRules& rules, const Vehicle& vehicle, const std::vector<Cycle>& missions,
                                       const P2Options& options_in, const EcmsCalibration& cal) {
  P2Options options = options_in;
  options.penalties = rules.penalties;
  const Battery& b = vehicle.battery;
  const double battery_J_per_soc = 3600.0 * b.capacity_Ah * b.nominal_voltage_V;
  const double kinetic_per_fraction = 0.5 * vehicle.body.mass_kg / battery_J_per_soc;
  std::vector<EcmsCalibrationResult> all;
  for (double kp : cal.kp_g_per_soc2)
    for (double fraction : cal.kinetic_fraction) {
      EcmsSettings e = rules.ecms;
      e.kp_g_per_soc2 = kp;
      e.kinetic_soc_per_mps2 = fraction * kinetic_per_fraction;
      double worst = 0, fuel = 0;
      bool inside = true;
      for (const Cycle& m : missions) {
        const P2Run run = simulate_p2_controller(vehicle, m, options, ecms_controller(e), {"calibration", "", ""});
        const P2Summary& s = run.summary;
        const double dsoc = s.soc_final - s.soc_initial;
        worst = std::max(worst, std::abs(dsoc));
        fuel += s.fuel_g - rules.ecms.s0_g_per_soc * dsoc;
        inside = inside && s.feasible && !(s.soc_outside_grid > 0);
      }
      all.push_back({kp, fraction, e.kinetic_soc_per_mps2, inside && worst <= cal.soc_band, worst, fuel, 0});
    }
  // The least fuel in the band, then the strongest feedback within
  // fuel_margin of it: the training mission cannot tell the gains that
  // cost (nearly) nothing apart, and on a mission it did not see the
  // stronger one sustains the charge where a weaker one lets it drift.
  double least = INFINITY;
  for (const EcmsCalibrationResult& c : all)
    if (c.within_band) least = std::min(least, c.fuel_corrected_g);
  EcmsCalibrationResult best = all.front();
  bool have = false;
  for (const EcmsCalibrationResult& c : all) {
    bool better;
    if (std::isfinite(least)) {
      if (!c.within_band || c.fuel_corrected_g > least * (1 + cal.fuel_margin)) continue;
      better = !have || c.kp_g_per_soc2 > best.kp_g_per_soc2 ||
               (c.kp_g_per_soc2 == best.kp_g_per_soc2 && c.fuel_corrected_g < best.fuel_corrected_g);
    } else {
      better = !have || c.worst_soc_error < best.worst_soc_error;
    }
    if (better) best = c;
    have = true;
  }
  best.candidates = static_cast<int>(cal.kp_g_per_soc2.size() * cal.kinetic_fraction.size());
  rules.ecms.kp_g_per_soc2 = best.kp_g_per_soc2;
  rules.ecms.kinetic_soc_per_mps2 = best.kinetic_soc_per_mps2;
  return best;
}

}  // namespace hevdp
