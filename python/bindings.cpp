// hevdp._hevdp: the compiled part of the Python package (python/hevdp). The
// solving commands parse their options with the CLI's own definition
// (cli::CommandLine), so that Python takes the same options with the same
// defaults, checks and messages, and return the files the CLI writes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

#include "cli/command_line.hpp"
#include "cli/output_dir.hpp"
#include "host/opencl_device_info.hpp"
#include "model/builtin_cycles.hpp"
#include "model/builtin_vehicles.hpp"
#include "model/errors.hpp"
#include "model/vehicle_io.hpp"
#include "released_call.hpp"

namespace py = pybind11;
using namespace hevdp;

namespace {

using Files = std::vector<std::pair<std::string, std::string>>;

py::array_t<double> to_numpy(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

// The subcommand's options, with the Python layer writing the result folder
// (Result.save) instead of --out.
CLI::App* solving_command(cli::CommandLine& cl, const std::string& command, cli::MissionOptions*& options) {
  const std::vector<std::pair<CLI::App*, cli::MissionOptions*>> commands = {
      {cl.solve, &cl.solve_options}, {cl.study, &cl.study_options},
      {cl.sweep, &cl.sweep_options}, {cl.tune, &cl.tune_options}};
  for (const auto& [app, o] : commands)
    if (app->get_name() == command) {
      app->get_option("--out")->required(false);
      options = o;
      return app;
    }
  throw std::invalid_argument("not a solving command: " + command);
}

// A CLI11 message about the command's options with each --flag written as
// the keyword that sets it (--soc-grid -> soc_grid), longest names first so
// that --soc-final-min is not read as --soc-final.
std::string in_keywords(std::string text, const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options())
    for (const std::string& n : o->get_lnames()) names.push_back(n);
  std::sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  for (const std::string& n : names) {
    std::string keyword = n;
    std::replace(keyword.begin(), keyword.end(), '-', '_');
    const std::string flag = "--" + n;
    for (std::size_t at = text.find(flag); at != std::string::npos; at = text.find(flag, at + keyword.size()))
      text.replace(at, flag.size(), keyword);
  }
  return text;
}

// One of solve, study, sweep, tune with CLI arguments (without the command),
// an optional vehicle and mission given as objects (instead of --vehicle and
// --cycle or --mission) and a progress callback; returns the result folder's files.
Files run_command(const std::string& command, std::vector<std::string> args, const std::optional<Vehicle>& vehicle,
                  const std::optional<std::vector<Cycle>>& cycles, const py::object& progress) {
  cli::CommandLine cl;
  cli::MissionOptions* options = nullptr;
  const CLI::App* app = solving_command(cl, command, options);
  args.insert(args.begin(), command);
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  try {
    cl.app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw InputError(in_keywords(e.what(), *app));
  }
  if (cycles && !options->mission.empty())
    throw InputError(about_field("mission"),
                     "{mission} " + options->mission + ": not together with cycles given as objects");
  if (cl.study_request.report_dir || !cl.study_request.sweep_dirs.empty())
    throw InputError(about_field("report"), "{report}: not from Python; save() the study and run `hevdp plot` on its folder");
  cli::ResultFiles files;
  python::call_released(
      [&](const python::ProgressHook& hook, const dp::StopFlag& stop) {
        options->progress = hook;
        options->stop = &stop;
        auto group = cli::single_process();
        if (command == "solve" && cl.model == "shev") {
          if (vehicle || cycles) throw InputError("model='shev': its vehicle and cycle are the benchmark's");
          files = cli::shev_solve_files(*options, cl.shev_request, cl.name, *group);
          return;
        }
        const cli::Setup setup = cli::make_setup(*options, vehicle ? *vehicle : cli::load_vehicle(*options),
                                                 cycles ? cli::join_mission(*cycles) : cli::load_mission(*options),
                                                 *group);
        if (command == "solve") files = cli::solve_files(*options, setup, cl.penalties, cl.name, *group);
        if (command == "study") files = cli::study_files(*options, setup, cl.study_request, *group);
        if (command == "sweep")
          files = cli::sweep_files(*options, setup, cl.sweep_gear, cl.sweep_start, cl.sweep_reserve, *group);
        if (command == "tune") files = cli::tune_files(*options, setup, cl.targets, *group);
      },
      progress);
  return files.files;
}

// The command's options as the CLI defines them: name (without --), default
// (as text; empty when none), description, and whether it is a flag.
py::list command_options(const std::string& command) {
  cli::CommandLine cl;
  cli::MissionOptions* unused = nullptr;
  py::list out;
  for (const CLI::Option* o : solving_command(cl, command, unused)->get_options()) {
    if (o->get_lnames().empty()) continue;  // --help has one; positional ones have none
    out.append(py::dict(py::arg("name") = o->get_lnames().front(), py::arg("default") = o->get_default_str(),
                        py::arg("description") = o->get_description(), py::arg("flag") = o->get_expected_min() == 0));
  }
  return out;
}

py::list opencl_devices() {
  py::list out;
  for (const dp::OpenClDeviceInfo& d : dp::list_opencl_devices())
    out.append(py::dict(py::arg("index") = d.index, py::arg("platform") = d.platform, py::arg("name") = d.name,
                        py::arg("version") = d.version, py::arg("fp64") = d.fp64, py::arg("gpu") = d.is_gpu,
                        py::arg("global_memory_bytes") = d.global_memory_bytes,
                        py::arg("max_allocation_bytes") = d.max_allocation_bytes));
  return out;
}

Vehicle builtin_vehicle_named(const std::optional<std::string>& name) {
  return builtin_vehicle(name ? *name : default_builtin_vehicle().name);
}

std::vector<std::string> builtin_vehicle_names() {
  std::vector<std::string> names;
  for (const BuiltinVehicle& b : builtin_vehicles()) names.push_back(b.name);
  return names;
}

std::vector<std::string> builtin_cycle_names() {
  std::vector<std::string> names;
  for (const BuiltinCycle& c : builtin_cycles()) names.push_back(c.name);
  return names;
}

std::vector<std::string> builtin_mission_names() {
  std::vector<std::string> names;
  for (const BuiltinMission& m : builtin_missions()) names.push_back(m.name);
  return names;
}

std::string python_keyword(const std::string& field) {
  if (field == "state_grid") return "soc_grid";
  if (field == "control_grid") return "alpha_grid";
  if (field == "device_list") return "hevdp.devices()";
  return field;
}

}  // namespace

PYBIND11_MODULE(_hevdp, m) {
  m.doc() = "hevdp's compiled core; use the hevdp package (docs/python.md)";
  // InputError in Python's words: its fields named as the keyword arguments
  // that set them (the engine's generic grids are the p2 soc and alpha grids).
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.worded(python_keyword).c_str());
    }
  });

  py::class_<Vehicle>(m, "Vehicle", "A p2 vehicle: Table 1 parameters and every map as a table")
      .def_property_readonly("name", [](const Vehicle& v) { return v.name; })
      .def("to_json", [](const Vehicle& v) { return vehicle_to_json(v).dump(2) + "\n"; },
           "The vehicle file's text, as result folders hold it (vehicle.json)")
      .def("save", &save_vehicle_json, py::arg("path"), "Writes the vehicle JSON file")
      .def("export", [](const Vehicle& v, const std::string& out) { cli::export_vehicle(v, v.name, out); },
           py::arg("out_dir"), "vehicle.json and every map as CSV (maps/), as `hevdp vehicle export`")
      .def("__repr__", [](const Vehicle& v) { return "<hevdp.Vehicle '" + v.name + "'>"; });
  m.def("load_vehicle", &load_vehicle_json, py::arg("path"), "Reads and checks a vehicle JSON file");
  m.def("builtin_vehicles", &builtin_vehicle_names, "Names of the built-in vehicles, the default first");
  m.def("builtin_vehicle", &builtin_vehicle_named, py::arg("name") = py::none(),
        "A built-in vehicle by name (`hevdp vehicle list`; default: the default one)");

  py::class_<Cycle>(m, "Cycle", "A driving cycle or mission at 1 s steps")
      .def_property_readonly("name", [](const Cycle& c) { return c.name; })
      .def_property_readonly("dt_s", [](const Cycle& c) { return c.dt_s; })
      .def_property_readonly("time_s",
                             [](const Cycle& c) {
                               std::vector<double> t(c.speed_mps.size());
                               for (std::size_t k = 0; k < t.size(); ++k) t[k] = k * c.dt_s;
                               return to_numpy(t);
                             })
      .def_property_readonly("speed_kmh",
                             [](const Cycle& c) {
                               std::vector<double> v(c.speed_mps);
                               for (double& x : v) x *= 3.6;
                               return to_numpy(v);
                             })
      .def_property_readonly("duration_s", &Cycle::duration_s)
      .def_property_readonly("distance_km", [](const Cycle& c) { return c.distance_m() / 1000.0; })
      .def_property_readonly("phases",
                             [](const Cycle& c) {
                               py::list out;
                               for (const CyclePhase& p : c.phases)
                                 out.append(py::dict(py::arg("name") = p.name, py::arg("first_sample") = p.first_sample,
                                                     py::arg("last_sample") = p.last_sample,
                                                     py::arg("time_offset_s") = p.time_offset_s));
                               return out;
                             })
      .def("__len__", [](const Cycle& c) { return c.speed_mps.size(); })
      .def("__repr__", [](const Cycle& c) {
        return "<hevdp.Cycle '" + c.name + "': " + std::to_string(static_cast<int>(c.duration_s())) + " s>";
      });
  m.def("load_cycle", &load_cycle_csv, py::arg("path"), "Reads a time_s,speed_kmh CSV as `--cycle` does");
  m.def("cycle_from_arrays", &cycle_from_samples, py::arg("name"), py::arg("time_s"), py::arg("speed_kmh"),
        "A cycle from samples, checked and resampled to 1 s as a CSV would be");
  m.def("nedc", &nedc, "The built-in NEDC");
  m.def("builtin_cycles", &builtin_cycle_names, "Names of the built-in cycles (`hevdp cycle list`)");
  m.def("builtin_cycle", &builtin_cycle, py::arg("name"), "A built-in cycle by name, as `--cycle NAME`");
  m.def("builtin_missions", &builtin_mission_names, "Names of the built-in missions (`hevdp cycle list`)");
  m.def("builtin_mission", &builtin_mission, py::arg("name") = std::string(kPaperMission),
        "A built-in mission or cycle by name, as `--mission NAME` (default: the paper's)");
  m.def("join_mission", &cli::join_mission, py::arg("cycles"), "Cycles back to back, named with '+'");

  m.def("run_command", &run_command, py::arg("command"), py::arg("args"), py::arg("vehicle"), py::arg("cycles"),
        py::arg("progress"));
  m.def("command_options", &command_options, py::arg("command"));
  m.def("write_files", [](const std::string& dir, const Files& files) { cli::ResultFiles{files}.write(dir); },
        py::arg("dir"), py::arg("files"), "Writes a result folder completely or not at all");
  m.def("opencl_devices", &opencl_devices, "OpenCL devices, numbered as --device takes them");
}
