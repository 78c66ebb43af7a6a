#include "keywords.hpp"

#include <pybind11/stl.h>

#include <functional>
#include <vector>

#include "host/input_error.hpp"
#include "model/cycle.hpp"
#include "model/vehicle.hpp"

namespace py = pybind11;

namespace hevdp::python {
namespace {

[[noreturn]] void wrong_type(const std::string& name, const std::string& expected, py::handle value) {
  throw py::type_error(name + ": expected " + expected + ", got " + py::repr(value).cast<std::string>());
}

bool is_text(py::handle v) {
  return py::isinstance<py::str>(v) || py::hasattr(v, "__fspath__");
}

std::string text_of(py::handle v) {
  return py::str(py::hasattr(v, "__fspath__") ? py::module_::import("os").attr("fspath")(v) : py::reinterpret_borrow<py::object>(v))
      .cast<std::string>();
}

// The conversions of one field type: from a Python value, and its default back.
template <class T>
struct Convert;

template <>
struct Convert<double> {
  static constexpr const char* type = "float";
  static double from(const std::string& name, py::handle v) {
    if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
                                          py::hasattr(v, "__float__")))
      wrong_type(name, type, v);
    return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
  }
  static py::object to(double x) { return py::float_(x); }
};

template <>
struct Convert<int> {
  static constexpr const char* type = "int";
  static int from(const std::string& name, py::handle v) {
    if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")))
      wrong_type(name, type, v);
    return py::int_(py::reinterpret_borrow<py::object>(v)).cast<int>();
  }
  static py::object to(int x) { return py::int_(x); }
};

template <>
struct Convert<bool> {
  static constexpr const char* type = "bool";
  static bool from(const std::string& name, py::handle v) {
    if (!py::isinstance<py::bool_>(v) && !(py::hasattr(v, "dtype") && py::str(v.attr("dtype")).cast<std::string>() == "bool"))
      wrong_type(name, type, v);
    return py::bool_(py::reinterpret_borrow<py::object>(v)).cast<bool>();
  }
  static py::object to(bool x) { return py::bool_(x); }
};

template <>
struct Convert<std::string> {
  static constexpr const char* type = "str or path";
  static std::string from(const std::string& name, py::handle v) {
    if (!is_text(v)) wrong_type(name, type, v);
    return text_of(v);
  }
  static py::object to(const std::string& x) { return py::str(x); }
};

// A grid: "LO:STEP:HI" (checked as the CLI parses it) or (lo, step, hi).
template <>
struct Convert<dp::UniformRange> {
  static constexpr const char* type = "'LO:STEP:HI' or (lo, step, hi)";
  static dp::UniformRange from(const std::string& name, py::handle v) {
    if (py::isinstance<py::str>(v)) {
      try {
        return dp::parse_range(v.cast<std::string>(), "{" + name + "}");
      } catch (const InputError& e) {
        throw InputError(about_field(name), e.text());
      }
    }
    if (!py::isinstance<py::sequence>(v) || py::len(v) != 3) wrong_type(name, type, v);
    const py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    return {Convert<double>::from(name, s[0]), Convert<double>::from(name, s[1]), Convert<double>::from(name, s[2])};
  }
  static py::object to(const dp::UniformRange& r) { return py::str(r.to_string()); }
};

template <>
struct Convert<dp::Backend> {
  static constexpr const char* type = "str (auto, opencl, cpu, reference)";
  static dp::Backend from(const std::string& name, py::handle v) {
    if (!py::isinstance<py::str>(v)) wrong_type(name, type, v);
    return dp::parse_backend(v.cast<std::string>());
  }
  static py::object to(dp::Backend b) { return py::str(dp::backend_name(b)); }
};

template <class T>
struct Convert<std::optional<T>> {
  static constexpr const char* type = Convert<T>::type;
  static std::optional<T> from(const std::string& name, py::handle v) {
    if (v.is_none()) return std::nullopt;
    return Convert<T>::from(name, v);
  }
  static py::object to(const std::optional<T>& x) { return x ? Convert<T>::to(*x) : py::none(); }
};

// A list of T, or one T as a list of one.
template <class T>
struct Convert<std::vector<T>> {
  static constexpr const char* type = Convert<T>::type;
  static std::vector<T> from(const std::string& name, py::handle v) {
    std::vector<T> out;
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) ||
        (py::hasattr(v, "ndim") && v.attr("ndim").cast<int>() == 1)) {
      for (py::handle item : v) out.push_back(Convert<T>::from(name, item));
    } else {
      out.push_back(Convert<T>::from(name, v));
    }
    return out;
  }
  static py::object to(const std::vector<T>& xs) {
    py::list l;
    for (const T& x : xs) l.append(Convert<T>::to(x));
    return std::move(l);
  }
};

template <class R>
struct Keyword {
  std::string name;
  std::string type;
  std::function<void(R&, py::handle)> set;
  std::function<py::object(const R&)> get;
};

// A keyword bound to the field `field(request)` returns.
template <class R, class Field>
Keyword<R> keyword(const std::string& name, Field field) {
  using T = std::decay_t<decltype(field(std::declval<R&>()))>;
  return {name, Convert<T>::type, [name, field](R& r, py::handle v) { field(r) = Convert<T>::from(name, v); },
          [field](const R& r) { return Convert<T>::to(field(const_cast<R&>(r))); }};
}

#define HEVDP_FIELD(R, name, path) keyword<R>(name, [](R& r) -> auto& { return r.path; })

template <class R>
void add_backend(std::vector<Keyword<R>>& k, dp::BackendChoice& (*choice)(R&)) {
  k.push_back(keyword<R>("backend", [choice](R& r) -> auto& { return choice(r).kind; }));
  k.push_back(keyword<R>("device", [choice](R& r) -> auto& { return choice(r).device; }));
  k.push_back(keyword<R>("work_group_size", [choice](R& r) -> auto& { return choice(r).opencl.local_size; }));
  k.push_back(keyword<R>("work_item_lanes", [choice](R& r) -> auto& { return choice(r).opencl.lanes; }));
  k.push_back(keyword<R>("opencl_cache", [choice](R& r) -> auto& { return choice(r).opencl.program_cache; }));
}

// The vehicle: a built-in's name or a file (as text), or a Vehicle object.
// The cycle: names or files, or Cycle objects (hevdp.commands makes it a list of one kind).
template <class R>
void add_p2(std::vector<Keyword<R>>& k) {
  k.push_back({"vehicle", "str, path or Vehicle",
               [](R& r, py::handle v) {
                 if (py::isinstance<Vehicle>(v)) {
                   r.p2.vehicle_given = v.cast<Vehicle>();
                 } else {
                   r.p2.vehicle = Convert<std::string>::from("vehicle", v);
                 }
               },
               [](const R& r) { return py::object(py::str(r.p2.vehicle)); }});
  k.push_back({"cycle", "str, path, Cycle or a list of them",
               [](R& r, py::handle v) {
                 const py::list parts = py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)
                                            ? py::list(py::reinterpret_borrow<py::object>(v))
                                            : py::list(py::make_tuple(v));
                 std::vector<Cycle> given;
                 for (py::handle p : parts) {
                   if (py::isinstance<Cycle>(p))
                     given.push_back(p.cast<Cycle>());
                   else
                     r.p2.cycle.push_back(Convert<std::string>::from("cycle", p));
                 }
                 if (!given.empty()) {
                   if (!r.p2.cycle.empty())
                     throw py::type_error("cycle: Cycle objects or names and files, not both in one list");
                   r.p2.cycle_given = std::move(given);
                 }
               },
               [](const R& r) { return Convert<std::vector<std::string>>::to(r.p2.cycle); }});
  k.push_back(HEVDP_FIELD(R, "mission", p2.mission));
  k.push_back(HEVDP_FIELD(R, "soc_grid", p2.soc_grid));
  k.push_back(HEVDP_FIELD(R, "alpha_grid", p2.alpha_grid));
  k.push_back(HEVDP_FIELD(R, "soc_init", p2.soc_init));
  k.push_back(HEVDP_FIELD(R, "soc_final_min", p2.soc_final_min));
  k.push_back(HEVDP_FIELD(R, "soc_final_max", p2.soc_final_max));
  k.push_back(HEVDP_FIELD(R, "initial_gear", p2.initial_gear));
  k.push_back(HEVDP_FIELD(R, "final_soc_penalty", p2.final_soc_penalty));
  k.push_back(HEVDP_FIELD(R, "brake_blending", p2.brake_blending));
  k.push_back(HEVDP_FIELD(R, "clip_infeasible", p2.clip_infeasible));
  k.push_back(HEVDP_FIELD(R, "memory_limit_mib", p2.memory_limit_mib));
  k.push_back(HEVDP_FIELD(R, "stored_policy", p2.stored_policy));
  k.push_back(HEVDP_FIELD(R, "export_dp", p2.export_dp));
  add_backend<R>(k, [](R& r) -> dp::BackendChoice& { return r.p2.backend; });
}

const std::vector<Keyword<app::SolveRequest>>& solve_keywords() {
  using R = app::SolveRequest;
  static const std::vector<Keyword<R>> k = [] {
    std::vector<Keyword<R>> k;
    add_p2(k);
    k.push_back(HEVDP_FIELD(R, "gear_penalty", penalties.gear_g));
    k.push_back(HEVDP_FIELD(R, "start_penalty", penalties.start_g));
    k.push_back(HEVDP_FIELD(R, "reserve_penalty", penalties.reserve_g));
    k.push_back(HEVDP_FIELD(R, "name", name));
    return k;
  }();
  return k;
}

const std::vector<Keyword<app::ShevSolveRequest>>& shev_keywords() {
  using R = app::ShevSolveRequest;
  static const std::vector<Keyword<R>> k = [] {
    std::vector<Keyword<R>> k;
    k.push_back(HEVDP_FIELD(R, "experiment", experiment));
    k.push_back(HEVDP_FIELD(R, "shev_data", shev_data));
    k.push_back(HEVDP_FIELD(R, "soc_grid", soc_grid));
    k.push_back(HEVDP_FIELD(R, "temperature_grid", temperature_grid));
    k.push_back(HEVDP_FIELD(R, "u_grid", u_grid));
    k.push_back(HEVDP_FIELD(R, "battery_current_limits", battery_current_limits));
    k.push_back(HEVDP_FIELD(R, "published_ocv_quirk", published_ocv_quirk));
    k.push_back(HEVDP_FIELD(R, "memory_limit_mib", memory_limit_mib));
    k.push_back(HEVDP_FIELD(R, "export_dp", export_dp));
    add_backend<R>(k, [](R& r) -> dp::BackendChoice& { return r.backend; });
    k.push_back(HEVDP_FIELD(R, "name", name));
    return k;
  }();
  return k;
}

const std::vector<Keyword<app::StudyRequest>>& study_keywords() {
  using R = app::StudyRequest;
  static const std::vector<Keyword<R>> k = [] {
    std::vector<Keyword<R>> k;
    add_p2(k);
    k.push_back(HEVDP_FIELD(R, "study_gear_penalty", study_gear_penalty));
    k.push_back(HEVDP_FIELD(R, "study_start_penalty", study_start_penalty));
    k.push_back(HEVDP_FIELD(R, "study_reserve_penalty", study_reserve_penalty));
    k.push_back(HEVDP_FIELD(R, "tune_penalties", tune_penalties));
    k.push_back(HEVDP_FIELD(R, "target_b", targets.gear));
    k.push_back(HEVDP_FIELD(R, "target_c", targets.start));
    k.push_back(HEVDP_FIELD(R, "target_d", targets.reserve));
    return k;
  }();
  return k;
}

const std::vector<Keyword<app::SweepRequest>>& sweep_keywords() {
  using R = app::SweepRequest;
  static const std::vector<Keyword<R>> k = [] {
    std::vector<Keyword<R>> k;
    add_p2(k);
    k.push_back(HEVDP_FIELD(R, "gear_penalty", gear_penalty));
    k.push_back(HEVDP_FIELD(R, "start_penalty", start_penalty));
    k.push_back(HEVDP_FIELD(R, "reserve_penalty", reserve_penalty));
    return k;
  }();
  return k;
}

const std::vector<Keyword<app::TuneRequest>>& tune_keywords() {
  using R = app::TuneRequest;
  static const std::vector<Keyword<R>> k = [] {
    std::vector<Keyword<R>> k;
    add_p2(k);
    k.push_back(HEVDP_FIELD(R, "target", target));
    return k;
  }();
  return k;
}

template <class R>
void set(R& request, const std::vector<Keyword<R>>& table, const py::dict& keywords, const std::string& command) {
  for (const auto& [key, value] : keywords) {
    const std::string name = py::str(key).cast<std::string>();
    const auto k = std::find_if(table.begin(), table.end(), [&](const Keyword<R>& w) { return w.name == name; });
    if (k == table.end())
      throw py::type_error(command + "() got an unexpected keyword '" + name + "' (hevdp.options('" + command +
                           "') lists them)");
    k->set(request, value);
  }
}

template <class R>
py::list table_of(const std::vector<Keyword<R>>& table) {
  const R defaults;
  py::list out;
  for (const Keyword<R>& k : table)
    out.append(py::dict(py::arg("name") = k.name, py::arg("default") = k.get(defaults), py::arg("type") = k.type));
  return out;
}

}  // namespace

void set_keywords(app::SolveRequest& r, const py::dict& k, const std::string& c) { set(r, solve_keywords(), k, c); }
void set_keywords(app::ShevSolveRequest& r, const py::dict& k, const std::string& c) { set(r, shev_keywords(), k, c); }
void set_keywords(app::StudyRequest& r, const py::dict& k, const std::string& c) { set(r, study_keywords(), k, c); }
void set_keywords(app::SweepRequest& r, const py::dict& k, const std::string& c) { set(r, sweep_keywords(), k, c); }
void set_keywords(app::TuneRequest& r, const py::dict& k, const std::string& c) { set(r, tune_keywords(), k, c); }

py::list keyword_table(const std::string& command) {
  if (command == "solve") return table_of(solve_keywords());
  if (command == "solve-shev") return table_of(shev_keywords());
  if (command == "study") return table_of(study_keywords());
  if (command == "sweep") return table_of(sweep_keywords());
  if (command == "tune") return table_of(tune_keywords());
  throw py::value_error("not a solving command: " + command);
}

}  // namespace hevdp::python
