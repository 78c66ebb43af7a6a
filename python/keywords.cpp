#include "keywords.hpp"

#include <pybind11/stl.h>

#include <functional>
#include <type_traits>
#include <variant>
#include <vector>

#include "app/request_fields.hpp"
#include "host/input_error.hpp"
#include "model/cycles/cycle.hpp"
#include "model/vehicles/vehicle.hpp"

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

// Python's table of a request: the shared field list (app/request_fields.hpp),
// with the vehicle and cycle keywords also taking Vehicle and Cycle objects.
template <class R>
struct Binder {
  std::vector<Keyword<R>>& keywords;
  template <class Field>
  void operator()(const std::string& name, Field field) {
    keywords.push_back(keyword<R>(name, field));
  }
};

template <class R, class = void>
struct HasP2 : std::false_type {};
template <class R>
struct HasP2<R, std::void_t<decltype(std::declval<R&>().p2)>> : std::true_type {};

// The fields of the cycle a request drives: a p2 request's, or a series-hybrid one's own.
template <class R>
auto& cycle_fields_of(R& r) {
  if constexpr (HasP2<R>::value)
    return r.p2;
  else
    return r;
}

template <class R, class = void>
struct HasCycleObjects : std::false_type {};
template <class R>
struct HasCycleObjects<R, std::void_t<decltype(cycle_fields_of(std::declval<R&>()).cycle_given)>> : std::true_type {};

template <class R>
void take_objects(std::vector<Keyword<R>>& k) {
  for (Keyword<R>& w : k) {
    if constexpr (HasP2<R>::value) {
      if (w.name == "vehicle") {
        w.type = "str, path or Vehicle";
        w.set = [](R& r, py::handle v) {
          if (py::isinstance<Vehicle>(v))
            r.p2.vehicle_given = v.cast<Vehicle>();
          else
            r.p2.vehicle = Convert<std::string>::from("vehicle", v);
        };
      }
    }
    if constexpr (HasCycleObjects<R>::value) {
      if (w.name == "cycle") {
        w.type = "str, path, Cycle or a list of them";
        w.set = [](R& request, py::handle v) {
          auto& r = cycle_fields_of(request);
          const py::list parts = py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)
                                     ? py::list(py::reinterpret_borrow<py::object>(v))
                                     : py::list(py::make_tuple(v));
          std::vector<Cycle> given;
          for (py::handle p : parts) {
            if (py::isinstance<Cycle>(p))
              given.push_back(p.cast<Cycle>());
            else
              r.cycle.push_back(Convert<std::string>::from("cycle", p));
          }
          if (!given.empty()) {
            if (!r.cycle.empty()) throw py::type_error("cycle: Cycle objects or names and files, not both in one list");
            r.cycle_given = std::move(given);
          }
        };
      }
    }
  }
}

template <class R>
const std::vector<Keyword<R>>& keywords_of() {
  static const std::vector<Keyword<R>> table = [] {
    std::vector<Keyword<R>> k;
    Binder<R> bind{k};
    app::RequestFields<R>::bind(bind);
    take_objects(k);
    return k;
  }();
  return table;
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

void set_keywords(app::AnyRequest& request, const py::dict& keywords, const std::string& command) {
  std::visit([&](auto& r) { set(r, keywords_of<std::decay_t<decltype(r)>>(), keywords, command); }, request);
}

py::list keyword_table(const std::string& command, const std::string& model) {
  const app::AnyRequest request = app::request_for(command, model);
  return std::visit([](const auto& r) { return table_of(keywords_of<std::decay_t<decltype(r)>>()); }, request);
}

}  // namespace hevdp::python
