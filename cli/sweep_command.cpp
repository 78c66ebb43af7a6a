// hevdp sweep and hevdp tune: many solves of one mission that differ only in
// the penalty factors, on one P2Solver.
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/report.hpp"
#include "cli/summary_cache.hpp"
#include "model/p2_tuning.hpp"

namespace hevdp::cli {

int cmd_sweep(const MissionOptions& o, const std::vector<double>& gear, const std::vector<double>& start,
              const std::vector<double>& reserve, ProcessGroup& group) {
  const Setup setup = load_setup(o, group);
  const std::vector<Penalties> grid = sweep_points(gear, start, reserve);
  const int n = static_cast<int>(grid.size());
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(o, group));
  const int on_root = (n + group.size() - 1) / group.size();
  SolveCounter counter(group.size() > 1 ? fmt::format("sweep, rank 0 ({} of {} points)", on_root, n) : "sweep",
                       on_root, !o.quiet && group.is_root());
  const std::vector<std::string> solved = run_distributed(group, n, [&](int i) {
    const Penalties& p = grid[i];
    const std::string label = fmt::format("point {}/{} ({}, {}, {} g)", i + 1, n, p.gear_g, p.start_g, p.reserve_g);
    const P2Summary s = run_one(solver, p, o, group, label).summary;
    counter.finished(label);
    return summary_json(s).dump();
  });
  if (!group.is_root()) return 0;
  std::vector<P2Summary> points;
  for (const std::string& s : solved) points.push_back(summary_from_json(nlohmann::ordered_json::parse(s)));

  nlohmann::ordered_json j;
  j["cycle"] = setup.cycle.name;
  j["mission"] = mission_json(setup.cycle);
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& p : points) j["points"].push_back(summary_json(p));
  for (const char* metric : {"gear_shifts_per_min", "engine_starts_per_min", "torque_reserve_mean"})
    j["pareto"][metric] = pareto_front(points, metric);
  j["pareto_note"] = "indices into points of those not dominated in (fuel_g, metric)";
  OutputDir out = result_folder(o, setup);
  out.add("sweep.json", j.dump(2) + "\n");
  out.add("sweep.csv", sweep_csv(points));
  out.commit();
  if (!o.quiet) std::cout << sweep_csv(points);
  return 0;
}

int cmd_tune(const MissionOptions& o, const std::vector<std::string>& target_texts, ProcessGroup& group) {
  std::vector<Target> targets;
  for (const auto& t : target_texts) targets.push_back(parse_target(t));
  const Setup setup = load_setup(o, group);
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, solve_settings(o, group));
  SolveCounter counter("tune", 0, !o.quiet && group.is_root());
  // Every rank runs the (sequential) search in step; with N ranks each solve
  // round also solves the N - 1 points the search may ask for next.
  SummaryCache cache(tuning_solve(solver, o, group, counter), &group);
  const Lookahead lookahead{group.size(), [&](const std::vector<Penalties>& points) { cache.prefetch(points); }};
  const TuneResult r = tune_penalties(
      targets, [&](const Penalties& p) { return cache.get(p); }, 0.1, 0.02, lookahead);
  if (!group.is_root()) return 0;
  nlohmann::ordered_json j = tuning_json(r);
  j["targets"] = target_texts;
  OutputDir out = result_folder(o, setup);
  out.add("tune.json", j.dump(2) + "\n");
  out.commit();
  if (!o.quiet)
    fmt::print("penalties (gear, start, reserve) = ({}, {}, {}) g: fuel {} against fuel-optimal, {} solves\n",
               r.penalties.gear_g, r.penalties.start_g, r.penalties.reserve_g,
               r.fuel_increase ? fmt::format("{:+.2f} %", 100 * *r.fuel_increase) : "undefined (it uses no fuel)",
               r.solves);
  return 0;
}

}  // namespace hevdp::cli
