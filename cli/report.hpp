// Readable outputs of a solve or study: summary JSON, trajectory CSV and the
// analogues of the paper's Tables 2 and 3.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/p2_results.hpp"

namespace hevdp::cli {

nlohmann::ordered_json summary_json(const P2Summary& summary);
std::string trajectory_csv(const P2Run& run);

// Table 2 (fuel economy and driveability) and Table 3 (mode time shares);
// the first run is the reference the fuel increases are relative to.
std::string performance_table_markdown(const std::vector<P2Summary>& runs);
std::string mode_share_table_markdown(const std::vector<P2Summary>& runs);
std::string performance_table_csv(const std::vector<P2Summary>& runs);
std::string mode_share_table_csv(const std::vector<P2Summary>& runs);
// One row per sweep point: penalties and the summary's metrics.
std::string sweep_csv(const std::vector<P2Summary>& points);

// The paper's published tables, for side-by-side reading.
std::string paper_tables_markdown();

}  // namespace hevdp::cli
