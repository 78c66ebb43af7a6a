// The p2 model from the paper's equations and docs/model.md, written without
// looking things up in the solver's headers: its own table lookups (a linear
// scan, bilinear along x first), the textbook root of the battery circuit,
// and a depth-first enumeration of the controls. Where it rounds differently
// from the solver the tests allow 1e-9 relative; anything else is a bug.
#include "p2_brute_force.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace hevdp_oracle {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Segment i with x[i] <= q <= x[i+1] and its weight, q clamped into the table.
void segment(const std::vector<double>& x, double q, std::size_t& i, double& w) {
  if (q <= x.front()) {
    i = 0;
    w = 0;
    return;
  }
  if (q >= x.back()) {
    i = x.size() - 2;
    w = 1;
    return;
  }
  i = 0;
  while (q >= x[i + 1]) ++i;
  w = (q - x[i]) / (x[i + 1] - x[i]);
}

std::vector<double> numbers(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

Table1 table1(const nlohmann::json& j, const char* x, const char* y) { return {numbers(j.at(x)), numbers(j.at(y))}; }

Table2 table2(const nlohmann::json& j, const char* x, const char* y, const char* z) {
  return {numbers(j.at(x)), numbers(j.at(y)), j.at(z).get<std::vector<std::vector<double>>>()};
}

}  // namespace

double Table1::at(double q) const {
  std::size_t i;
  double w;
  segment(x, q, i, w);
  return (1 - w) * y[i] + w * y[i + 1];
}

double Table2::at(double qx, double qy) const {
  std::size_t i, j;
  double wx, wy;
  segment(x, qx, i, wx);
  segment(y, qy, j, wy);
  const double low = (1 - wx) * z[i][j] + wx * z[i + 1][j];
  const double high = (1 - wx) * z[i][j + 1] + wx * z[i + 1][j + 1];
  return (1 - wy) * low + wy * high;
}

Vehicle read_vehicle_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& body = j.at("body");
  const auto& tr = j.at("transmission");
  const auto& eng = j.at("engine");
  const auto& em = j.at("e_machine");
  const auto& bat = j.at("battery");
  Vehicle v;
  v.mass_kg = body.at("mass_kg");
  v.f0_N = body.at("road_load_f0_N");
  v.f1_N_per_mps = body.at("road_load_f1_N_per_mps");
  v.f2_N_per_mps2 = body.at("road_load_f2_N_per_mps2");
  v.wheel_radius_m = body.at("wheel_radius_m");
  v.final_drive = tr.at("final_drive_ratio");
  v.gear_ratio = numbers(tr.at("gear_ratios"));
  v.gear_efficiency = numbers(tr.at("gear_efficiencies"));
  v.engine_speed_min = eng.at("speed_min_rad_s");
  v.engine_speed_max = eng.at("speed_max_rad_s");
  v.engine_torque_max = table1(eng.at("torque_max"), "speed_rad_s", "torque_Nm");
  v.fuel_rate_g_s = table2(eng.at("fuel_rate"), "speed_rad_s", "torque_Nm", "fuel_rate_g_s");
  v.coupler_ratio = em.at("coupler_ratio");
  v.em_speed_max = em.at("speed_max_rad_s");
  v.em_torque_max = table1(em.at("torque_max"), "speed_rad_s", "torque_Nm");
  v.em_torque_min = table1(em.at("torque_min"), "speed_rad_s", "torque_Nm");
  v.em_efficiency = table2(em.at("efficiency"), "speed_rad_s", "torque_Nm", "efficiency");
  v.capacity_Ah = bat.at("capacity_Ah");
  v.current_max_A = bat.at("current_max_A");
  v.current_min_A = bat.at("current_min_A");
  v.accessory_W = bat.at("accessory_power_W");
  v.ocv_V = table1(bat.at("open_circuit_voltage"), "soc", "voltage_V");
  v.r0_ohm = table1(bat.at("internal_resistance"), "soc", "resistance_ohm");
  return v;
}

Step step(const Vehicle& v, const Scenario& s, int stage, double soc, int previous_gear, bool previous_engine_on,
          const Control& u) {
  Step r;
  const double dt = 1.0;
  const double v0 = s.speed_kmh[stage] / 3.6;
  const double v1 = s.speed_kmh[stage + 1] / 3.6;
  const double speed = (v0 + v1) / 2;  // the stage's mean speed
  const double accel = (v1 - v0) / dt;
  // Road load (none at standstill) and inertia.
  const double force = (speed > 0 ? v.f0_N + v.f1_N_per_mps * speed + v.f2_N_per_mps2 * speed * speed : 0.0) +
                       v.mass_kg * accel;
  const double ratio = v.final_drive * v.gear_ratio[u.gear];
  const double w = speed / v.wheel_radius_m * ratio;  // gearbox input
  double td = force * v.wheel_radius_m / ratio;
  td = td > 0 ? td / v.gear_efficiency[u.gear] : td * v.gear_efficiency[u.gear];
  const double tc = v.coupler_ratio;
  const double w_em = w * tc;
  if (w_em > v.em_speed_max) return r;
  const double em_max = v.em_torque_max.at(w_em);
  const double em_min = v.em_torque_min.at(w_em);

  double t_eng = 0, t_em = 0, fuel_rate = 0;
  bool engine_on = false;
  if (td > 0) {
    t_eng = u.alpha * td;
    if (t_eng > 0) {
      engine_on = true;
      if (w < v.engine_speed_min || w > v.engine_speed_max) return r;
      if (t_eng > v.engine_torque_max.at(w)) return r;
      fuel_rate = v.fuel_rate_g_s.at(w, t_eng);
    }
    t_em = (td - t_eng) / tc;
    if (t_em > em_max || t_em < em_min) return r;
  } else {
    // Braking: alpha 0 regenerates what the generator limit allows, alpha 1
    // (with brake blending) brakes on friction alone. Standstill: alpha 0.
    const bool friction_only = s.brake_blending && td < 0 && u.alpha == 1;
    if (u.alpha != 0 && !friction_only) return r;
    t_em = friction_only ? 0.0 : std::max(td / tc, em_min);
  }
  double p_em = 0;
  if (t_em != 0) {
    const double eta = v.em_efficiency.at(w_em, t_em);
    p_em = t_em > 0 ? t_em * w_em / eta : t_em * w_em * eta;
  }
  // P = (v_oc - R0 i) i, i > 0 discharging: the smaller root.
  const double p = p_em + v.accessory_W;
  const double ocv = v.ocv_V.at(soc);
  const double r0 = v.r0_ohm.at(soc);
  const double disc = ocv * ocv - 4 * r0 * p;
  if (disc < 0) return r;
  const double current = (ocv - std::sqrt(disc)) / (2 * r0);
  if (current > v.current_max_A || current < v.current_min_A) return r;
  r.soc_next = soc - current * dt / (3600 * v.capacity_Ah);

  r.fuel_g = fuel_rate * dt;
  r.gear_penalty_g = u.gear != previous_gear ? s.phi_gear : 0.0;
  r.start_penalty_g = engine_on && !previous_engine_on ? s.phi_start : 0.0;
  if (td > 0 && speed > 0) {
    const double available_engine = (w < v.engine_speed_min || w > v.engine_speed_max) ? 0.0 : v.engine_torque_max.at(w);
    const double used = t_eng + std::max(t_em * tc, 0.0);
    r.reserve_penalty_g = s.phi_reserve * used / (available_engine + em_max * tc);
  }
  r.cost_g = r.fuel_g + r.gear_penalty_g + r.start_penalty_g + r.reserve_penalty_g;
  r.engine_on = engine_on;
  r.feasible = true;
  return r;
}

Path simulate(const Vehicle& v, const Scenario& s, const std::vector<Control>& controls) {
  Path path;
  path.soc.push_back(s.soc_init);
  int gear = s.gear_init;
  bool on = s.engine_on_init;
  path.feasible = true;
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const Step st = step(v, s, static_cast<int>(k), path.soc.back(), gear, on, controls[k]);
    path.steps.push_back(st);
    if (!st.feasible || st.soc_next < s.soc_min || st.soc_next > s.soc_max) {
      path.feasible = false;
      path.cost_g = kInf;
      return path;
    }
    path.cost_g += st.cost_g;
    path.soc.push_back(st.soc_next);
    gear = controls[k].gear;
    on = st.engine_on;
  }
  const double final_soc = path.soc.back();
  if (final_soc < s.soc_final_min || final_soc > s.soc_final_max) {
    path.feasible = false;
    path.cost_g = kInf;
  }
  return path;
}

namespace {

struct Search {
  const Vehicle& v;
  const Scenario& s;
  int stages;
  std::vector<Control> current;
  Optimum best;

  void visit(int k, double soc, int gear, bool on, double cost) {
    if (k == stages) {
      if (soc < s.soc_final_min || soc > s.soc_final_max) return;
      ++best.sequences;
      if (cost < best.cost_g) {
        best.cost_g = cost;
        best.controls = current;
      }
      return;
    }
    for (double alpha : s.alphas)
      for (int g = 0; g < static_cast<int>(v.gear_ratio.size()); ++g) {
        const Control u{alpha, g};
        const Step st = step(v, s, k, soc, gear, on, u);
        if (!st.feasible || st.soc_next < s.soc_min || st.soc_next > s.soc_max) continue;
        current[k] = u;
        visit(k + 1, st.soc_next, g, st.engine_on, cost + st.cost_g);
      }
  }
};

}  // namespace

Optimum enumerate(const Vehicle& v, const Scenario& s) {
  const int stages = static_cast<int>(s.speed_kmh.size()) - 1;
  Search search{v, s, stages, std::vector<Control>(stages), {}};
  search.best.cost_g = kInf;
  search.visit(0, s.soc_init, s.gear_init, s.engine_on_init, 0.0);
  return search.best;
}

}  // namespace hevdp_oracle
