// hevdp sweep and hevdp tune: many solves of one mission that differ only in
// the penalty factors, on one P2Solver.
#include <fmt/format.h>

#include <iostream>

#include "cli/build_info.hpp"
#include "cli/commands.hpp"
#include "cli/dp_export_files.hpp"
#include "cli/progress.hpp"
#include "cli/report.hpp"
#include "cli/summary_cache.hpp"
#include "model/errors.hpp"
#include "model/p2_tuning.hpp"

namespace hevdp::cli {

ResultFiles sweep_files(const MissionOptions& o, const Setup& setup, const std::vector<double>& gear,
                        const std::vector<double>& start, const std::vector<double>& reserve, ProcessGroup& group) {
  const std::vector<Penalties> grid = sweep_points(gear, start, reserve);
  const int n = static_cast<int>(grid.size());
  DpExportFiles exports(o, setup, n, group);
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(o, group));
  const int on_root = (n + group.size() - 1) / group.size();
  SolveCounter counter(group.size() > 1 ? fmt::format("sweep, rank 0 ({} of {} points)", on_root, n) : "sweep",
                       on_root, !o.quiet && group.is_root());
  const std::vector<P2Summary> points = run_distributed<P2Summary>(
      group, n,
      [&](int i) {
        const Penalties& p = grid[i];
        const std::string label = fmt::format("point {}/{} ({}, {}, {} g)", i + 1, n, p.gear_g, p.start_g, p.reserve_g);
        const P2Summary s = run_one(solver, p, o, group, label, exports.sink(fmt::format("point{}", i + 1))).summary;
        counter.finished(label);
        return s;
      },
      encode_summary, decode_summary);
  exports.commit();  // each rank its own points' files, once every point is solved
  if (!group.is_root()) return {};
  end_progress_line();  // the tables on stdout start on a line of their own

  nlohmann::ordered_json j;
  j["hevdp"] = build_info_json();
  j["cycle"] = setup.cycle.name;
  j["mission"] = mission_json(setup.cycle);
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& p : points) j["points"].push_back(summary_json(p));
  for (const char* metric : {"gear_shifts_per_min", "engine_starts_per_min", "torque_reserve_mean"})
    j["pareto"][metric] = pareto_front(points, metric);
  j["pareto_note"] = "indices into points of those not dominated in (fuel_g, metric)";
  ResultFiles files = result_files(setup);
  files.add("sweep.json", j.dump(2) + "\n");
  files.add("sweep.csv", sweep_csv(points));
  return files;
}

int cmd_sweep(const MissionOptions& o, const std::vector<double>& gear, const std::vector<double>& start,
              const std::vector<double>& reserve, ProcessGroup& group) {
  const ResultFiles files = sweep_files(o, load_setup(o, group), gear, start, reserve, group);
  if (!group.is_root()) return 0;
  files.write(o.out);
  if (!o.quiet) std::cout << files.at("sweep.csv");
  return 0;
}

ResultFiles tune_files(const MissionOptions& o, const Setup& setup, const std::vector<std::string>& target_texts,
                       ProcessGroup& group) {
  if (o.export_dp)
    throw InputError(fmt::format("--export-dp {}: not for tune, whose solves are the search's trial points; export "
                                 "the point it finds with `hevdp solve` and the penalties of tune.json",
                                 *o.export_dp));
  std::vector<Target> targets;
  for (const auto& t : target_texts) targets.push_back(parse_target(t));
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(o, group));
  SolveCounter counter("tune", 0, !o.quiet && group.is_root());
  // Every rank runs the (sequential) search in step; with N ranks each solve
  // round also solves the N - 1 points the search may ask for next.
  SummaryCache cache(tuning_solve(solver, o, group, counter), &group);
  const Lookahead lookahead{group.size(), [&](const std::vector<Penalties>& points) { cache.prefetch(points); }};
  const TuneResult r = tune_penalties(
      targets, [&](const Penalties& p) { return cache.get(p); }, 0.1, 0.02, lookahead);
  if (!group.is_root()) return {};
  end_progress_line();
  nlohmann::ordered_json j{{"hevdp", build_info_json()}};
  j.update(tuning_json(r));
  j["targets"] = target_texts;
  j["mission"] = mission_json(setup.cycle);
  ResultFiles files = result_files(setup);
  files.add("tune.json", j.dump(2) + "\n");
  return files;
}

int cmd_tune(const MissionOptions& o, const std::vector<std::string>& targets, ProcessGroup& group) {
  // A bad target is reported before a bad mission.
  for (const auto& t : targets) parse_target(t);
  const ResultFiles files = tune_files(o, load_setup(o, group), targets, group);
  if (!group.is_root()) return 0;
  files.write(o.out);
  if (!o.quiet) {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(files.at("tune.json"));
    const Penalties p = penalties_from_json(j.at("penalties"));
    const nlohmann::ordered_json& increase = j.at("fuel_increase");
    fmt::print("penalties (gear, start, reserve) = ({}, {}, {}) g: fuel {} against fuel-optimal, {} solves\n",
               p.gear_g, p.start_g, p.reserve_g,
               increase.is_number() ? fmt::format("{:+.2f} %", 100 * increase.get<double>()) : "undefined (it uses no fuel)",
               j.at("solves").get<int>());
  }
  return 0;
}

}  // namespace hevdp::cli
