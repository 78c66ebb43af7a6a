// Readable outputs of a solve or study: summary JSON, trajectory CSV and the
// analogues of the paper's Tables 2 and 3.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/table.hpp"
#include "model/p2/p2_results.hpp"
#include "model/studies/p2_tuning.hpp"

namespace hevdp::app {

nlohmann::ordered_json summary_json(const P2Summary& summary);
// The inverse of summary_json, bit for bit (how MPI ranks hand summaries to the root).
P2Summary summary_from_json(const nlohmann::ordered_json& json);
// summary_json as text and back: a summary crossing between MPI ranks
// (run_distributed; in one process summaries are never encoded).
std::string encode_summary(const P2Summary& summary);
P2Summary decode_summary(const std::string& text);
// A trajectory's columns (P2Step, speed in km/h, the mode by name) and its CSV.
Table trajectory_table(const P2Run& run);
std::string trajectory_csv(const P2Run& run);
// The DP costate along a trajectory (model/p2/p2_costate.hpp); NaN where a
// stencil has no feasible strategy, written as an empty field.
Table costate_table(const std::vector<P2CostateSample>& samples);
std::string costate_csv(const std::vector<P2CostateSample>& samples);

// What a checkpointed forward pass recomputed ({whole_segments,
// whole_segment_seconds, cones, cone_state_stages, cone_seconds}), and back.
nlohmann::ordered_json recompute_json(const dp::RecomputeCounts& counts);
dp::RecomputeCounts recompute_counts_from_json(const nlohmann::ordered_json& j);
nlohmann::ordered_json penalties_json(const Penalties& penalties);  // {gear, start, reserve} in g
Penalties penalties_from_json(const nlohmann::ordered_json& json);
// A resolved target as tune.json and study.json hold it: text, metric, op, value.
nlohmann::ordered_json target_json(const Target& target);
// tune.json's content: penalties, fuel_increase, solves, summary, fuel_optimal,
// the resolved targets and every solve's metrics in order.
nlohmann::ordered_json tuning_json(const TuneResult& result);

// Table 2 (fuel economy and driveability) and Table 3 (mode time shares);
// the first run is the reference the fuel increases are relative to.
std::string performance_table_markdown(const std::vector<P2Summary>& runs);
std::string mode_share_table_markdown(const std::vector<P2Summary>& runs);
std::string performance_table_csv(const std::vector<P2Summary>& runs);
std::string mode_share_table_csv(const std::vector<P2Summary>& runs);
// One row per sweep point: penalties and the summary's metrics.
std::string sweep_csv(const std::vector<P2Summary>& points);

// The paper's published Tables 2 and 3 (fractions, not percent), for
// side-by-side reading; only strategy a) has an absolute fuel economy.
struct PaperStrategy {
  std::string name, label;
  double fuel_l_per_100km, fuel_increase;
  double gear_shifts_per_min, engine_starts_per_min, torque_reserve_mean;
  double pure_electric, pure_thermal, power_split, battery_charging;
};
const std::vector<PaperStrategy>& paper_table_values();
nlohmann::ordered_json paper_tables_json();
// Headed as the same mission's tables, or as another mission's, for reference only.
std::string paper_tables_markdown(bool same_mission);

// Name, distance, duration, the phases (start and end time) of a mission, and
// whether it is the paper's (paper_mission).
nlohmann::ordered_json mission_json(const Cycle& cycle);

}  // namespace hevdp::app
