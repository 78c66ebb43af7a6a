#include "model/controllers/ecms_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

namespace hevdp {

EcmsTrial try_ecms(const EcmsSettings& e, const std::vector<P2ControllerMission>& missions) {
  EcmsTrial t;
  for (const P2ControllerMission& m : missions) {
    const P2Run run = simulate_p2_controller(m, ecms_controller(e), {"calibration", "", ""});
    const P2Summary& s = run.summary;
    const double dsoc = s.soc_final - s.soc_initial;
    t.worst_soc_error = std::max(t.worst_soc_error, std::abs(dsoc));
    t.cost_corrected_g += s.total_cost_g - e.s0_g_per_soc * dsoc;
    t.inside = t.inside && s.feasible && !(s.soc_outside_grid > 0);
  }
  return t;
}

// The candidates are independent simulations, so they run side by side; each
// trial's arithmetic is the same whichever thread runs it, and a failure is
// reported as the first failing candidate's, as in a serial loop.
std::vector<EcmsTrial> try_ecms_each(const std::vector<EcmsSettings>& candidates, const Vehicle& vehicle,
                                     const std::vector<Cycle>& missions, const P2Options& options) {
  std::vector<P2ControllerMission> prepared;  // once for all candidates
  for (const Cycle& m : missions) prepared.push_back(prepare_p2_controller_mission(vehicle, m, options));
  const int n = static_cast<int>(candidates.size());
  std::vector<EcmsTrial> trials(candidates.size());
  std::vector<std::exception_ptr> failures(candidates.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) {
    try {
      trials[i] = try_ecms(candidates[i], prepared);
    } catch (...) {
      failures[i] = std::current_exception();
    }
  }
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  return trials;
}

EcmsCalibrationResult calibrate_a_ecms(StrategyRules& rules, const Vehicle& vehicle, const std::vector<Cycle>& missions,
                                       const P2Options& options_in, const EcmsCalibration& cal) {
  P2Options options = options_in;
  options.penalties = rules.penalties;
  const Battery& b = vehicle.battery;
  const double battery_J_per_soc = 3600.0 * b.capacity_Ah * b.nominal_voltage_V;
  const double kinetic_per_fraction = 0.5 * vehicle.body.mass_kg / battery_J_per_soc;
  std::vector<EcmsSettings> candidates;
  std::vector<double> fractions;
  for (double kp : cal.kp_g_per_soc2)
    for (double fraction : cal.kinetic_fraction) {
      EcmsSettings e = rules.ecms;
      e.kp_g_per_soc2 = kp;
      e.kinetic_soc_per_mps2 = fraction * kinetic_per_fraction;
      candidates.push_back(e);
      fractions.push_back(fraction);
    }
  const std::vector<EcmsTrial> trials = try_ecms_each(candidates, vehicle, missions, options);
  std::vector<EcmsCalibrationResult> all;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const EcmsSettings& e = candidates[i];
    const EcmsTrial& t = trials[i];
    all.push_back({e.kp_g_per_soc2, fractions[i], e.kinetic_soc_per_mps2,
                   t.inside && t.worst_soc_error <= cal.soc_band, t.worst_soc_error, t.cost_corrected_g, 0});
  }
  // The least cost in the band, then the strongest feedback within
  // cost_margin of it: the training missions cannot tell the gains that
  // cost (nearly) nothing apart, and on a mission they did not see the
  // stronger one sustains the charge where a weaker one lets it drift.
  double least = INFINITY;
  for (const EcmsCalibrationResult& c : all)
    if (c.within_band) least = std::min(least, c.cost_corrected_g);
  EcmsCalibrationResult best = all.front();
  bool have = false;
  for (const EcmsCalibrationResult& c : all) {
    bool better;
    if (std::isfinite(least)) {
      if (!c.within_band || c.cost_corrected_g > least * (1 + cal.cost_margin)) continue;
      better = !have || c.kp_g_per_soc2 > best.kp_g_per_soc2 ||
               (c.kp_g_per_soc2 == best.kp_g_per_soc2 && c.cost_corrected_g < best.cost_corrected_g);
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

StartAmortizationResult calibrate_start_amortization(StrategyRules& rules, const Vehicle& vehicle,
                                                     const std::vector<Cycle>& missions, const P2Options& options_in,
                                                     const EcmsCalibration& cal) {
  P2Options options = options_in;
  options.penalties = rules.penalties;
  rules.ecms.start_penalty_g = rules.penalties.start_g;
  rules.ecms.start_amortization_s = 1;
  StartAmortizationResult r;
  if (!(rules.penalties.start_g > 0)) return r;
  r.candidates_s = {1};
  for (double f : cal.amortization_fraction) {
    const double T = f * rules.dp_engine_on_run_median_s;
    if (T > r.candidates_s.back()) r.candidates_s.push_back(T);
  }
  std::vector<EcmsSettings> candidates;
  for (double T : r.candidates_s) {
    EcmsSettings e = rules.ecms;
    e.kp_g_per_soc2 = e.kinetic_soc_per_mps2 = 0;
    e.start_amortization_s = T;
    candidates.push_back(e);
  }
  const std::vector<EcmsTrial> trials = try_ecms_each(candidates, vehicle, missions, options);
  r.cost_corrected_g = INFINITY;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double T = r.candidates_s[i];
    const EcmsTrial& t = trials[i];
    r.costs_g.push_back(t.inside ? t.cost_corrected_g : NAN);
    if (t.inside && t.cost_corrected_g < r.cost_corrected_g) {
      r.cost_corrected_g = t.cost_corrected_g;
      r.start_amortization_s = T;
    }
  }
  if (!std::isfinite(r.cost_corrected_g)) r.cost_corrected_g = 0;
  rules.ecms.start_amortization_s = r.start_amortization_s;
  return r;
}

}  // namespace hevdp
