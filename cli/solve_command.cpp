// hevdp solve, and the commands that inspect inputs: plot, devices (cycles: cycle_command.cpp, vehicles:
// vehicle_command.cpp).
#include <fmt/format.h>

#include <iostream>

#include "cli/build_info.hpp"
#include "cli/commands.hpp"
#include "cli/dp_export_files.hpp"
#include "cli/plot_runner.hpp"
#include "cli/report.hpp"
#include "host/opencl_device_info.hpp"
#include "model/p2_costate.hpp"

namespace hevdp::cli {

ResultFiles solve_files(const MissionOptions& o, const Setup& setup, const Penalties& penalties,
                        const std::string& name, ProcessGroup& group) {
  if (!group.is_root()) return {};  // one strategy: nothing to spread
  DpExportFiles exports(o, setup, 1, group);
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(o, group));
  const P2Run run = run_one(solver, penalties, o, group, name, exports.sink(""));
  ResultFiles files = result_files(setup);
  nlohmann::ordered_json summary{{"hevdp", build_info_json()}};
  summary.update(summary_json(run.summary));
  summary["mission"] = mission_json(setup.cycle);
  files.add("summary.json", summary.dump(2) + "\n");
  files.add("trajectory.csv", trajectory_csv(run));
  files.add("costate.csv", costate_csv(run.costate));  // for `hevdp controller fit` (ECMS factor)
  exports.commit();
  return files;
}

int cmd_solve(const MissionOptions& o, const Penalties& penalties, const std::string& name, ProcessGroup& group) {
  if (!group.is_root()) return 0;
  const ResultFiles files = solve_files(o, load_setup(o, group), penalties, name, group);
  files.write(o.out);
  if (!o.quiet)
    std::cout << performance_table_markdown({summary_from_json(nlohmann::ordered_json::parse(files.at("summary.json")))});
  return 0;
}

int cmd_plot(const std::vector<std::string>& from_dirs, const std::string& out_dir) {
  check_output_location(out_dir, "--out");
  std::vector<std::string> args{"figures"};
  for (const auto& d : from_dirs) args.insert(args.end(), {"--from", d});
  args.insert(args.end(), {"--out", out_dir});
  return run_plot_script(args);
}

int cmd_devices() {
  const std::vector<dp::OpenClDeviceInfo> devices = dp::list_opencl_devices();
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

}  // namespace hevdp::cli
