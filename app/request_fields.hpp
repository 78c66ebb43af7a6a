// The requests' fields by id, in one list, for the front ends that set them
// by name: Python's keyword arguments and MATLAB/Octave's name-value pairs.
// RequestFields<R>::bind(bind) calls bind(id, field) for every field of R in
// order, `field` being a function from the request to a reference to the
// field; each front end converts its own values into the field's type. The
// ids are the ones the requests' errors name ({soc_init}, app/requests.hpp).
#pragma once

#include <string>

#include "app/requests.hpp"

namespace hevdp::app {

namespace field_lists {

template <class Bind, class Choice>
void backend(Bind& bind, Choice choice) {
  bind("backend", [choice](auto& r) -> auto& { return choice(r).kind; });
  bind("device", [choice](auto& r) -> auto& { return choice(r).device; });
  bind("work_group_size", [choice](auto& r) -> auto& { return choice(r).opencl.local_size; });
  bind("work_item_lanes", [choice](auto& r) -> auto& { return choice(r).opencl.lanes; });
  bind("opencl_cache", [choice](auto& r) -> auto& { return choice(r).opencl.program_cache; });
}

// The fields of P2Request (requests hold it as `p2`); the vehicle and cycle
// objects (vehicle_given, cycle_given) are a front end's own, not fields.
template <class Bind>
void p2(Bind& bind) {
  bind("vehicle", [](auto& r) -> auto& { return r.p2.vehicle; });
  bind("cycle", [](auto& r) -> auto& { return r.p2.cycle; });
  bind("mission", [](auto& r) -> auto& { return r.p2.mission; });
  bind("soc_grid", [](auto& r) -> auto& { return r.p2.soc_grid; });
  bind("alpha_grid", [](auto& r) -> auto& { return r.p2.alpha_grid; });
  bind("soc_init", [](auto& r) -> auto& { return r.p2.soc_init; });
  bind("soc_final_min", [](auto& r) -> auto& { return r.p2.soc_final_min; });
  bind("soc_final_max", [](auto& r) -> auto& { return r.p2.soc_final_max; });
  bind("initial_gear", [](auto& r) -> auto& { return r.p2.initial_gear; });
  bind("final_soc_penalty", [](auto& r) -> auto& { return r.p2.final_soc_penalty; });
  bind("brake_blending", [](auto& r) -> auto& { return r.p2.brake_blending; });
  bind("clip_infeasible", [](auto& r) -> auto& { return r.p2.clip_infeasible; });
  bind("memory_limit_mib", [](auto& r) -> auto& { return r.p2.memory_limit_mib; });
  bind("stored_policy", [](auto& r) -> auto& { return r.p2.stored_policy; });
  bind("export_dp", [](auto& r) -> auto& { return r.p2.export_dp; });
  backend(bind, [](auto& r) -> auto& { return r.p2.backend; });
}

}  // namespace field_lists

template <class R>
struct RequestFields;

template <>
struct RequestFields<SolveRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    field_lists::p2(bind);
    bind("gear_penalty", [](auto& r) -> auto& { return r.penalties.gear_g; });
    bind("start_penalty", [](auto& r) -> auto& { return r.penalties.start_g; });
    bind("reserve_penalty", [](auto& r) -> auto& { return r.penalties.reserve_g; });
    bind("name", [](auto& r) -> auto& { return r.name; });
  }
};

template <>
struct RequestFields<ShevSolveRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    bind("experiment", [](auto& r) -> auto& { return r.experiment; });
    bind("shev_data", [](auto& r) -> auto& { return r.shev_data; });
    bind("cycle", [](auto& r) -> auto& { return r.cycle; });
    bind("mission", [](auto& r) -> auto& { return r.mission; });
    bind("soc_grid", [](auto& r) -> auto& { return r.soc_grid; });
    bind("temperature_grid", [](auto& r) -> auto& { return r.temperature_grid; });
    bind("u_grid", [](auto& r) -> auto& { return r.u_grid; });
    bind("soc_init", [](auto& r) -> auto& { return r.soc_init; });
    bind("soc_final_min", [](auto& r) -> auto& { return r.soc_final_min; });
    bind("soc_final_max", [](auto& r) -> auto& { return r.soc_final_max; });
    bind("temperature_init", [](auto& r) -> auto& { return r.temperature_init; });
    bind("ambient_temperature", [](auto& r) -> auto& { return r.ambient_temperature; });
    bind("battery_current_limits", [](auto& r) -> auto& { return r.battery_current_limits; });
    bind("published_ocv_quirk", [](auto& r) -> auto& { return r.published_ocv_quirk; });
    bind("memory_limit_mib", [](auto& r) -> auto& { return r.memory_limit_mib; });
    bind("export_dp", [](auto& r) -> auto& { return r.export_dp; });
    field_lists::backend(bind, [](auto& r) -> auto& { return r.backend; });
    bind("name", [](auto& r) -> auto& { return r.name; });
  }
};

template <>
struct RequestFields<StudyRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    field_lists::p2(bind);
    bind("study_gear_penalty", [](auto& r) -> auto& { return r.study_gear_penalty; });
    bind("study_start_penalty", [](auto& r) -> auto& { return r.study_start_penalty; });
    bind("study_reserve_penalty", [](auto& r) -> auto& { return r.study_reserve_penalty; });
    bind("tune_penalties", [](auto& r) -> auto& { return r.tune_penalties; });
    bind("target_b", [](auto& r) -> auto& { return r.targets.gear; });
    bind("target_c", [](auto& r) -> auto& { return r.targets.start; });
    bind("target_d", [](auto& r) -> auto& { return r.targets.reserve; });
  }
};

template <>
struct RequestFields<SweepRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    field_lists::p2(bind);
    bind("gear_penalty", [](auto& r) -> auto& { return r.gear_penalty; });
    bind("start_penalty", [](auto& r) -> auto& { return r.start_penalty; });
    bind("reserve_penalty", [](auto& r) -> auto& { return r.reserve_penalty; });
  }
};

template <>
struct RequestFields<TuneRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    field_lists::p2(bind);
    bind("target", [](auto& r) -> auto& { return r.target; });
  }
};

template <>
struct RequestFields<ControllerFitRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    bind("from_dirs", [](auto& r) -> auto& { return r.from_dirs; });
  }
};

template <>
struct RequestFields<ControllerRunRequest> {
  template <class Bind>
  static void bind(Bind& bind) {
    field_lists::p2(bind);
    bind("rules", [](auto& r) -> auto& { return r.rules; });
    bind("kind", [](auto& r) -> auto& { return r.kind; });
    bind("strategy", [](auto& r) -> auto& { return r.strategy; });
    bind("s0", [](auto& r) -> auto& { return r.s0; });
    bind("kp", [](auto& r) -> auto& { return r.kp; });
  }
};

// The field a front end sets for a field of the generic engine that an
// error names: the p2 grids are the engine's state and control grids.
inline std::string request_field_of(const std::string& engine_field) {
  if (engine_field == "state_grid") return "soc_grid";
  if (engine_field == "control_grid") return "alpha_grid";
  return engine_field;
}

}  // namespace hevdp::app
