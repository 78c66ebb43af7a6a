#include "app/dp_export_files.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "app/build_info.hpp"
#include "app/field_checks.hpp"
#include "export/dp_export_size.hpp"
#include "export/dp_export_writer.hpp"
#include "app/report.hpp"
#include "host/input_error.hpp"
#include "model/p2/p2_physics.h"

namespace fs = std::filesystem;

namespace hevdp::app {
namespace {

constexpr const char* kOption = "{export_dp}";

InputError about_export(const std::string& text) { return InputError(about_field("export_dp"), text); }

// The file's folder must exist and take a new file: found before the solve.
void check_location(const std::string& path) {
  if (path.empty()) throw about_export(fmt::format("{} '': give a file name", kOption));
  if (!hdf5_export::dp_export_built())
    throw about_export(fmt::format("{} {}: this hevdp was built without HDF5 (cmake -DHEVDP_HDF5=OFF); rebuild it "
                                   "with the HDF5 C++ library (Debian: libhdf5-dev) to write the export",
                                   kOption, path));
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw about_export(fmt::format("{} {}: is a folder; give a file name", kOption, path));
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder, ec))
    throw about_export(fmt::format("{} {}: the folder '{}' does not exist or is not a folder", kOption, path,
                                 folder.string()));
  const fs::path probe = folder / fmt::format(".hevdp-probe-{}", ::getpid());
  std::ofstream out(probe, std::ios::binary);
  const int error = errno;
  if (!out) throw about_export(fmt::format("{} {}: cannot create a file in '{}': {}", kOption, path, folder.string(),
                                         std::strerror(error)));
  out.close();
  fs::remove(probe, ec);
}

hdf5_export::DpExportLabels p2_labels() {
  hdf5_export::DpExportLabels l;
  l.stage_inputs.resize(P2_N_EXO);
  l.stage_inputs[P2_EXO_SPEED_MPS] = "speed_m_per_s";
  l.stage_inputs[P2_EXO_ACCEL_MPS2] = "acceleration_m_per_s2";
  l.cost_unit = "g";
  l.violation_unit = "soc";
  l.descriptions = {
      {"/states/soc", "battery state of charge at the stage's start (fraction)"},
      {"/states/previous_gear", "gear engaged in the stage before, as an index (0 = 1st gear)"},
      {"/states/previous_engine_on", "engine on (1) or off (0) in the stage before"},
      {"/controls/alpha", "torque split alpha = T_engine / T_demand (docs/model.md)"},
      {"/controls/gear", "gear engaged in the stage, as an index (0 = 1st gear)"},
      {"/stage_inputs/speed_m_per_s", "mean vehicle speed of the stage (of its two ends), m/s"},
      {"/stage_inputs/acceleration_m_per_s2", "acceleration of the stage (forward difference), m/s^2"},
      {"/cost_to_go", "cost-to-go from each state at each stage's start, in g of fuel plus penalties; the last row "
                      "is the terminal cost"},
      {"/violation", "level-set value of the constraints (soc grid bounds, final soc window): <= 0 where they can "
                     "be met from the state (docs/dp_engine.md); the last row is the terminal violation"},
      {"/policy", "optimal control per stage and state as a flat index: alpha index * n_gears + gear index"},
  };
  return l;
}

hdf5_export::DpExportAttributes p2_attributes(const P2Request& o, const Setup& setup, const P2Run& run) {
  const P2Options& opt = setup.options;
  const P2Summary& s = run.summary;
  hdf5_export::DpExportAttributes a{
      {"hevdp_version", std::string(hevdp_version())},
      {"hevdp_revision", std::string(hevdp_revision())},
      {"vehicle", setup.vehicle.name},
      {"vehicle_source", o.vehicle_given ? std::string("given as an object")
                         : o.vehicle.empty() ? std::string("default built-in") : o.vehicle},
      {"mission", setup.cycle.name},
      {"mission_json", mission_json(setup.cycle).dump()},
      {"dt_s", setup.cycle.dt_s},
      {"strategy", s.name},
      {"gear_penalty_g", s.penalties.gear_g},
      {"start_penalty_g", s.penalties.start_g},
      {"reserve_penalty_g", s.penalties.reserve_g},
      {"soc_grid", opt.soc_grid.to_string()},
      {"alpha_grid", opt.alpha_grid.to_string()},
      {"soc_init", opt.soc_init},
      {"soc_final_min", opt.final_soc_min()},
      {"soc_final_max", opt.final_soc_max()},
      {"final_soc_window", std::string(opt.final_soc_penalty_g ? "terminal cost" : "constraint (level set)")},
      {"initial_gear", static_cast<long long>(opt.initial_gear + 1)},
      {"brake_blending", static_cast<long long>(opt.brake_blending)},
      {"forward_pass", std::string(o.stored_policy ? "stored_policy" : "value_based")},
      {"backend", s.backend},
      {"device", s.device},
      {"precision", s.precision},
  };
  if (opt.final_soc_penalty_g) a.emplace_back("final_soc_penalty_g", *opt.final_soc_penalty_g);
  return a;
}

}  // namespace

std::string DpExportFiles::file_name(const std::string& path, const std::string& suffix) {
  if (suffix.empty()) return path;
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + "_" + suffix + p.extension().string())).string();
}

DpExportFiles::DpExportFiles(const P2Request& o, const Setup& setup, int files, RunListener& listener,
                             const ProcessGroup& group)
    : DpExportFiles(o.export_dp, o.memory_limit_mib, p2_problem_shape(setup.vehicle, setup.cycle, setup.options),
                    p2_memory_estimate(setup.vehicle, setup.cycle, setup.options, o.backend), files, listener, group) {
  request_ = &o;
  setup_ = &setup;
}

DpExportFiles::DpExportFiles(const std::optional<std::string>& export_dp, const std::optional<double>& memory_limit_mib,
                             const dp::ProblemShape& shape, const dp::MemoryEstimate& solve, int files,
                             RunListener& listener, const ProcessGroup& group)
    : path_(export_dp.value_or("")), listener_(group.is_root() ? &listener : nullptr) {
  if (!export_dp) return;
  check_location(path_);
  const hdf5_export::DpExportSize size = hdf5_export::estimate_dp_export(shape);
  const std::size_t limit = memory_limit_mib ? memory_limit_bytes(memory_limit_mib)
                                               : dp::available_memory_bytes();
  if (solve.total() > limit)  // without the export the solve would run checkpointed, in bounded memory
    throw InputError({{"export_dp", "memory_limit_mib"}, {}, 0},
                     fmt::format("{} {}: the export writes every stage's value rows, so the solve must keep them all: "
                                 "an estimated {:.1f} MiB ({}), beyond the {:.1f} MiB limit; raise "
                                 "{{memory_limit_mib}}, coarsen the grids, or solve without {}",
                                 kOption, path_, solve.total() / 1048576.0, solve.breakdown(), limit / 1048576.0,
                                 kOption));
  hdf5_export::check_dp_export_room(path_, "export_dp", size, files, solve.total(), limit);
}

DpExportFiles::~DpExportFiles() {
  std::error_code ec;
  for (const auto& [temporary, final_name] : written_) fs::remove(temporary, ec);
}

SolutionSink DpExportFiles::sink(const std::string& suffix) {
  if (!enabled()) return {};
  return [this, suffix](const dp::Problem& problem, const dp::Solution& solution, const P2Run& run) {
    write(suffix, problem, solution, p2_labels(), p2_attributes(*request_, *setup_, run));
  };
}

void DpExportFiles::write(const std::string& suffix, const dp::Problem& problem, const dp::Solution& solution,
                          const hdf5_export::DpExportLabels& labels, const hdf5_export::DpExportAttributes& attributes) {
  const std::string target = file_name(path_, suffix);
  const fs::path t(target);
  const std::string temporary =
      (t.parent_path() / fmt::format(".{}.partial-{}", t.filename().string(), ::getpid())).string();
  written_.emplace_back(temporary, target);  // removed by the destructor unless committed
  const auto start = std::chrono::steady_clock::now();
  hdf5_export::write_dp_export(temporary, problem, solution, labels, attributes);
  if (!listener_) return;
  std::error_code ec;
  const double mib = static_cast<double>(fs::file_size(temporary, ec)) / 1048576.0;
  listener_->notice(fmt::format("{}: {:.1f} MiB written in {:.2f} s (named so once the run succeeds)", target, mib,
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()),
                    false);
}

void DpExportFiles::commit() {
  for (const auto& [temporary, final_name] : written_) {
    std::error_code ec;
    fs::rename(temporary, final_name, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", temporary, final_name, ec.message()));
  }
  written_.clear();
}

}  // namespace hevdp::app
