// Writes a DP solution as an HDF5 file (layout: export/dp_export_layout.hpp,
// docs/export.md): what the engine keeps as numbers, named by the model.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"

namespace hevdp::hdf5_export {

// The model's words for the engine's arrays.
struct DpExportLabels {
  // One per exogenous input, in the problem's order, with its unit in the
  // name (speed_m_per_s); each becomes /stage_inputs/<name>.
  std::vector<std::string> stage_inputs;
  // Dataset path -> its `description` attribute ("/states/soc" -> "...").
  std::vector<std::pair<std::string, std::string>> descriptions;
  std::string cost_unit;       // of the cost-to-go ("g")
  std::string violation_unit;  // of the level-set value (units of the continuous state dimensions)
};

// A root attribute: text, a real or an integer.
using DpExportValue = std::variant<std::string, double, long long>;
using DpExportAttributes = std::vector<std::pair<std::string, DpExportValue>>;

// Writes `path` (created or truncated) straight from the solution's arrays,
// chunk by chunk through the shuffle and gzip filters, so that no copy of
// them is made. Throws std::runtime_error naming the file when it fails; the
// caller removes what was left (app/dp_export_files.hpp writes to a
// temporary name and renames).
void write_dp_export(const std::string& path, const dp::Problem& problem, const dp::Solution& solution,
                     const DpExportLabels& labels, const DpExportAttributes& attributes);

// Whether this build writes the export: false where it was configured with
// HEVDP_HDF5=OFF (export/without_hdf5/), whose write_dp_export throws.
bool dp_export_built();

}  // namespace hevdp::hdf5_export
