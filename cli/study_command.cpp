// hevdp study: the paper's four strategies, optionally with b-d tuned first.
#include <fmt/format.h>

#include <iostream>

#include "cli/build_info.hpp"
#include "cli/commands.hpp"
#include "cli/dp_export_files.hpp"
#include "cli/plot_runner.hpp"
#include "cli/progress.hpp"
#include "cli/report.hpp"
#include "cli/summary_cache.hpp"
#include "model/builtin_cycles.hpp"
#include "model/builtin_vehicles.hpp"
#include "model/errors.hpp"
#include "model/p2_costate.hpp"
#include "model/p2_tuning.hpp"

namespace hevdp::cli {
namespace {

// Tunes strategies b-d to their targets, one tuning per rank, and returns each
// tuning's record; the strategies get the factors found.
nlohmann::ordered_json tune_strategies(std::vector<Strategy>& strategies, P2Solver& solver, const MissionOptions& o,
                                       ProcessGroup& group) {
  std::vector<Target> targets;
  for (size_t i = 1; i < strategies.size(); ++i) targets.push_back(parse_target(strategies[i].target));
  // All three tunings start from the fuel-optimal run: solve it once per rank.
  // The ranks tune different strategies, so the cache is this rank's alone.
  SolveCounter counter("study tuning", 0, !o.quiet && group.is_root());
  SummaryCache cache(tuning_solve(solver, o, group, counter), nullptr);
  const std::vector<nlohmann::ordered_json> records = run_distributed<nlohmann::ordered_json>(
      group, static_cast<int>(targets.size()),
      [&](int i) { return tuning_json(tune_penalties({targets[i]}, [&](const Penalties& p) { return cache.get(p); })); },
      [](const nlohmann::ordered_json& j) { return j.dump(); },
      [](const std::string& text) { return nlohmann::ordered_json::parse(text); });
  nlohmann::ordered_json tuning;
  for (size_t i = 0; i < records.size(); ++i) {
    Strategy& s = strategies[i + 1];
    const nlohmann::ordered_json& record = records[i];
    s.penalties = penalties_from_json(record.at("penalties"));
    tuning[s.name] = record;
  }
  return tuning;
}

// The factors of b)-d): those given, the others stored for the vehicle (a
// built-in, also when exported and loaded from its file) or, for any other
// vehicle, those of the default built-in, with a notice.
StudyFactors study_factors(const StudyRequest& request, const Vehicle& vehicle, std::string& from, bool talk) {
  const BuiltinVehicle* builtin = builtin_matching(vehicle);
  const std::string owner = builtin ? builtin->name : default_builtin_vehicle().name;
  StudyFactors f = stored_study_factors(owner);
  const StudyRequest::Given& given = request.given;
  if (given.gear) f.gear_g = request.factors.gear_g;
  if (given.start) f.start_g = request.factors.start_g;
  if (given.reserve) f.reserve_g = request.factors.reserve_g;
  if (given.gear && given.start && given.reserve) {
    from = "given (--study-*-penalty)";
  } else {
    from = fmt::format("{}stored for {} (model/vehicles/study_factors.json)",
                       given.gear || given.start || given.reserve ? "given (--study-*-penalty) or " : "", owner);
    if (!builtin && talk)
      fmt::print(stderr,
                 "hevdp: vehicle {} is not a built-in one: strategies b-d use the factors tuned for {}; "
                 "--tune-penalties tunes them for this vehicle\n",
                 vehicle.name, owner);
  }
  return f;
}

// The targets are recorded in study.json even when not tuned to: a bad one is refused either way.
void check_targets(const StudyTargets& t) {
  const std::pair<const char*, const std::string*> given[] = {
      {"target_b", &t.gear}, {"target_c", &t.start}, {"target_d", &t.reserve}};
  for (const auto& [option, text] : given) {
    try {
      parse_target(*text);
    } catch (const InputError& e) {
      throw e.prefixed("{" + std::string(option) + "}: ", {option});
    }
  }
}

}  // namespace

ResultFiles study_files(const MissionOptions& o, const Setup& setup, const StudyRequest& request,
                        ProcessGroup& group) {
  check_targets(request.targets);
  const Cycle& cycle = setup.cycle;
  // One file per strategy; the tuning's solves are not exported.
  DpExportFiles exports(o, setup, 4, group);
  P2Solver solver(setup.vehicle, cycle, setup.options, solve_settings(o, group));
  std::string factors_from = "tuned in this run (see tuning)";
  std::vector<Strategy> strategies = paper_strategies(
      request.tune ? StudyFactors{} : study_factors(request, setup.vehicle, factors_from, !o.quiet && group.is_root()),
      request.targets);
  nlohmann::ordered_json tuning;
  if (request.tune) tuning = tune_strategies(strategies, solver, o, group);

  // The four strategies, spread over the ranks.
  const int n = static_cast<int>(strategies.size());
  SolveCounter counter("study", (n + group.size() - 1) / group.size(), !o.quiet && group.is_root());
  // A strategy's summary, its trajectory.csv and its costate.csv text.
  struct Solved {
    P2Summary summary;
    std::string trajectory, costate;
  };
  const std::vector<Solved> solved = run_distributed<Solved>(
      group, n,
      [&](int i) {
        const P2Run run =
            run_one(solver, strategies[i].penalties, o, group, strategies[i].name, exports.sink(strategies[i].name));
        counter.finished(strategies[i].name);
        return Solved{run.summary, trajectory_csv(run), costate_csv(run.costate)};
      },
      [](const Solved& s) {
        return nlohmann::ordered_json{
            {"summary", summary_json(s.summary)}, {"trajectory", s.trajectory}, {"costate", s.costate}}
            .dump();
      },
      [](const std::string& text) {
        const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
        return Solved{summary_from_json(j.at("summary")), j.at("trajectory").get<std::string>(),
                      j.at("costate").get<std::string>()};
      });
  exports.commit();  // each rank its own strategies' files, once every strategy is solved
  if (!group.is_root()) return {};
  end_progress_line();  // the tables on stdout start on a line of their own
  std::vector<P2Summary> summaries;
  std::vector<std::string> trajectories, costates;
  for (const Solved& s : solved) {
    summaries.push_back(s.summary);
    trajectories.push_back(s.trajectory);
    costates.push_back(s.costate);
  }

  nlohmann::ordered_json study;
  study["hevdp"] = build_info_json();
  study["cycle"] = cycle.name;
  study["distance_km"] = cycle.distance_m() / 1000.0;
  study["duration_s"] = cycle.duration_s();
  study["vehicle"] = setup.vehicle.name;
  study["mission"] = mission_json(cycle);
  study["strategies"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < summaries.size(); ++i) {
    nlohmann::ordered_json s = summary_json(summaries[i]);
    s["label"] = strategies[i].label;
    s["target"] = strategies[i].target;
    // Resolved here, against the fuel-optimal strategy (the first), so that
    // no reader parses the target's syntax again (the report reads this).
    if (!strategies[i].target.empty())
      s["resolved_target"] = target_json(parse_target(strategies[i].target).resolved(summaries.front()));
    study["strategies"].push_back(s);
  }
  study["factors_from"] = factors_from;
  if (request.tune) study["tuning"] = tuning;
  study["paper"] = paper_tables_json();
  ResultFiles files = result_files(setup);
  files.add("study.json", study.dump(2) + "\n");
  files.add("table_performance.md", performance_table_markdown(summaries));
  files.add("table_performance.csv", performance_table_csv(summaries));
  files.add("table_mode_shares.md", mode_share_table_markdown(summaries));
  files.add("table_mode_shares.csv", mode_share_table_csv(summaries));
  for (size_t i = 0; i < summaries.size(); ++i) files.add("trajectory_" + summaries[i].name + ".csv", trajectories[i]);
  // The DP costate per strategy, for `hevdp controller fit` (ECMS factors).
  for (size_t i = 0; i < summaries.size(); ++i) files.add("costate_" + summaries[i].name + ".csv", costates[i]);
  return files;
}

int cmd_study(const MissionOptions& o, const StudyRequest& request, ProcessGroup& group) {
  if (request.report_dir) check_output_location(*request.report_dir, "--report");
  check_targets(request.targets);  // before the mission is loaded
  const Setup setup = load_setup(o, group);
  const ResultFiles files = study_files(o, setup, request, group);
  if (!group.is_root()) return 0;
  files.write(o.out);
  if (!o.quiet)
    std::cout << "Vehicle " << setup.vehicle.name << ", factors "
              << nlohmann::ordered_json::parse(files.at("study.json")).at("factors_from").get<std::string>() << "\n\n"
              << "Fuel economy and driveability (Table 2 analogue)\n\n"
              << files.at("table_performance.md") << "\nTime share of each operating mode (Table 3 analogue)\n\n"
              << files.at("table_mode_shares.md") << "\n"
              << paper_tables_markdown(is_paper_mission(setup.cycle));
  if (!request.report_dir) return 0;
  std::vector<std::string> args{"report", "--from", o.out, "--out", *request.report_dir};
  for (const auto& d : request.sweep_dirs) args.insert(args.end(), {"--sweep", d});
  return run_plot_script(args);
}

}  // namespace hevdp::cli
