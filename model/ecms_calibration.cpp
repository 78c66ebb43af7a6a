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
  EcmsCalibrationResult best;
  bool have = false;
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
      const bool ok = inside && worst <= cal.soc_band;
      EcmsCalibrationResult c{kp, fraction, e.kinetic_soc_per_mps2, ok, worst, fuel, 0};
      bool better = !have;
      if (have) {
        if (c.within_band != best.within_band) better = c.within_band;
        else if (c.within_band) better = c.fuel_corrected_g < best.fuel_corrected_g;
        else better = c.worst_soc_error < best.worst_soc_error;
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
