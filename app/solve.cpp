// A p2 solve: one strategy.
#include <fmt/format.h>

#include "app/build_info.hpp"
#include "app/dp_export_files.hpp"
#include "app/report.hpp"
#include "app/run_requests.hpp"

namespace hevdp::app {

Solved solved_of(const P2Run& run) { return {run.summary, trajectory_table(run), costate_table(run.costate)}; }

SolveResult solve(const SolveRequest& r, RunListener& listener, ProcessGroup& group) {
  check_penalties(r.penalties, "");
  if (!group.is_root()) return {};  // one strategy: nothing to spread
  Setup setup = load_setup(r.p2, listener, group);
  DpExportFiles exports(r.p2, setup, 1, listener, group);
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(r.p2, listener));
  const P2Run run = run_one(solver, r.penalties, listener, r.name, exports.sink(""));
  exports.commit();
  return {std::move(setup), solved_of(run)};
}

nlohmann::ordered_json solve_summary_json(const SolveResult& result) {
  nlohmann::ordered_json summary{{"hevdp", build_info_json()}};
  summary.update(summary_json(result.solved.summary));
  summary["mission"] = mission_json(result.setup.cycle);
  return summary;
}

ResultFiles solve_files(const SolveResult& result) {
  ResultFiles files = setup_files(result.setup);
  files.add("summary.json", solve_summary_json(result).dump(2) + "\n");
  files.add("trajectory.csv", table_csv(result.solved.trajectory));
  files.add("costate.csv", table_csv(result.solved.costate, true));  // for `hevdp controller fit` (ECMS factor)
  return files;
}

}  // namespace hevdp::app
