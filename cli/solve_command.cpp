// hevdp solve, and the commands that inspect inputs: vehicle export, cycle, devices.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/plot_runner.hpp"
#include "cli/report.hpp"
#include "host/opencl_device.hpp"
#include "model/default_vehicle.hpp"
#include "model/vehicle_io.hpp"

namespace hevdp::cli {

int cmd_solve(const MissionOptions& o, const Penalties& penalties, const std::string& name, ProcessGroup& group) {
  if (!group.is_root()) return 0;  // one strategy: nothing to spread
  const Setup setup = load_setup(o, group);
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(o, group));
  const P2Run run = run_one(solver, penalties, o, group, name);
  OutputDir out = result_folder(o, setup);
  nlohmann::ordered_json summary = summary_json(run.summary);
  summary["mission"] = mission_json(setup.cycle);
  out.add("summary.json", summary.dump(2) + "\n");
  out.add("trajectory.csv", trajectory_csv(run));
  out.commit();
  if (!o.quiet) std::cout << performance_table_markdown({run.summary});
  return 0;
}

int cmd_plot(const std::vector<std::string>& from_dirs, const std::string& out_dir) {
  check_output_location(out_dir, "--out");
  std::vector<std::string> args{"figures"};
  for (const auto& d : from_dirs) args.insert(args.end(), {"--from", d});
  args.insert(args.end(), {"--out", out_dir});
  return run_plot_script(args);
}

int cmd_vehicle_export(const std::string& vehicle_file, const std::string& out_dir) {
  check_output_location(out_dir, "--out");
  const Vehicle vehicle = vehicle_file.empty() ? default_vehicle() : load_vehicle_json(vehicle_file);
  validate_vehicle(vehicle, vehicle_file.empty() ? "built-in vehicle" : vehicle_file);
  std::filesystem::create_directories(out_dir);
  save_vehicle_json(vehicle, (std::filesystem::path(out_dir) / "vehicle.json").string());
  export_vehicle_maps_csv(vehicle, (std::filesystem::path(out_dir) / "maps").string());
  return 0;
}

int cmd_devices() {
  const std::vector<dp::OpenClDevice> devices = dp::list_opencl_devices();
  if (devices.empty()) {
    fmt::print("no OpenCL platform or device found; `--backend auto` uses the CPU path\n");
    return 0;
  }
  fmt::print("| device | platform | name | type | fp64 | global memory MiB | largest buffer MiB | version |\n");
  fmt::print("|---|---|---|---|---|---|---|---|\n");
  for (const auto& d : devices)
    fmt::print("| {} | {} | {} | {} | {} | {:.0f} | {:.0f} | {} |\n", d.index, d.platform, d.name,
               d.is_gpu ? "gpu" : "other", d.fp64 ? "yes" : "no", d.global_memory_bytes / 1048576.0,
               d.max_allocation_bytes / 1048576.0, d.version);
  return 0;
}

int cmd_cycle_info(const std::vector<std::string>& files) {
  MissionOptions o;
  o.cycle_files = files;
  const Cycle c = load_mission(o);
  fmt::print("{}: {} intervals of {} s, {:.0f} s ({:.1f} min), {:.3f} km\n", c.name, c.n_intervals(), c.dt_s,
             c.duration_s(), c.duration_s() / 60, c.distance_m() / 1000);
  for (const auto& p : c.phases) fmt::print("  phase {}: samples {}..{}\n", p.name, p.first_sample, p.last_sample);
  return 0;
}

}  // namespace hevdp::cli
