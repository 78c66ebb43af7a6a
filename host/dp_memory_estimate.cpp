#include "host/dp_memory_estimate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <fstream>

#include "host/dp_memory_layout.hpp"
#include "host/dp_model.hpp"
#include "host/dp_policy_store.hpp"
#include "host/dp_problem.hpp"
#include "host/input_error.hpp"

namespace hevdp::dp {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;
constexpr std::size_t kReal = sizeof(dp_real);
constexpr std::size_t kForwardBlockStages = 64;  // dp_solver.cpp's kBlockStages
// The process besides the arrays: the binary, its libraries, OpenMP threads,
// the built-in vehicle, allocator slack (a backend's runtime comes on top:
// StageBytes::runtime). Measured peak RSS of a tiny solve here: 8 MiB on cpu
// and reference (`/usr/bin/time -f %M hevdp solve --cycle TINY.csv --soc-grid
// 0.5:0.05:0.7 --backend B`).
constexpr std::size_t kProcessBytes = 16u << 20;

std::size_t z(long long n) { return static_cast<std::size_t>(std::max(0LL, n)); }

}  // namespace

long long ProblemShape::n_controls() const {
  long long n = 1;
  for (long long s : control_sizes) n *= s;
  return n;
}

long long ProblemShape::n_groups() const {
  long long n = 1;
  for (const StateDim& d : state_grid.dims())
    if (d.memory) n *= d.size;
  return n;
}

ProblemShape shape_of(const Problem& p) {
  ProblemShape s;
  s.state_grid = p.states;
  for (const ControlDim& d : p.controls.dims()) s.control_sizes.push_back(static_cast<long long>(d.values.size()));
  s.n_stages = p.n_stages;
  s.n_exo = p.n_exo;
  s.n_params = p.params.size();
  return s;
}

std::size_t MemoryEstimate::total() const {
  return problem_bytes + cost_to_go_bytes + violation_bytes + policy_bytes + stage_bytes + device_bytes +
         forward_bytes + runtime_bytes;
}

std::string MemoryEstimate::breakdown() const {
  const std::string mode =
      checkpoint_spacing > 0
          ? fmt::format("checkpointed, {} checkpoints every {} stages: ", checkpoints, checkpoint_spacing)
          : std::string();
  return mode + fmt::format(
      "cost-to-go {:.1f} MiB, constraint violation {:.1f} MiB, policy {:.1f} MiB, problem {:.1f} MiB, "
      "stage {:.1f} MiB, OpenCL buffers {:.1f} MiB, forward pass {:.1f} MiB, runtime {:.1f} MiB",
      cost_to_go_bytes / kMiB, violation_bytes / kMiB, policy_bytes / kMiB, problem_bytes / kMiB, stage_bytes / kMiB,
      device_bytes / kMiB, forward_bytes / kMiB, runtime_bytes / kMiB);
}

int opencl_batch(const ProblemShape& shape, int batch_stages) {
  return std::max(1, std::min(batch_stages, shape.n_stages));
}

std::size_t prepared_controls_bytes(const ProblemShape& shape, const Model& model) {
  return kReal * z(shape.n_controls()) * (shape.control_sizes.size() + model.n_intermediate());
}

std::size_t memory_layout_bytes(const ProblemShape& shape) {
  return z(shape.n_base()) * (sizeof(int) + kReal * DP_MAX_DIMS) + z(shape.n_groups()) * sizeof(int);
}

MemoryEstimate estimate_memory(const ProblemShape& shape, const Model& model, const StageBytes& stage,
                               int checkpoint_spacing) {
  const std::size_t s = z(shape.n_states()), c = z(shape.n_controls());
  const std::size_t stages = z(shape.n_stages);
  const std::size_t nu = shape.control_sizes.size(), ni = model.n_intermediate();
  std::size_t control_values = 0;
  for (long long n : shape.control_sizes) control_values += z(n);

  MemoryEstimate m;
  m.problem_bytes = kReal * (stages * shape.n_exo + s + control_values + shape.n_params + stages + 1);
  const std::size_t policy_entry = static_cast<std::size_t>(PolicyStore::bytes_per_entry(shape.n_controls()));
  if (checkpoint_spacing > 0 && stages > 0) {
    // host/dp_checkpoints.hpp: the checkpoints, one segment, and a terminal violation row of zeros.
    const std::size_t spacing = std::min(static_cast<std::size_t>(checkpoint_spacing), stages);
    m.checkpoint_spacing = static_cast<int>(spacing);
    m.checkpoints = static_cast<int>((stages + spacing - 1) / spacing);
    m.cost_to_go_bytes = kReal * (z(m.checkpoints) + spacing) * s;
    m.violation_bytes = m.cost_to_go_bytes + kReal * s;
    m.policy_bytes = spacing * s * policy_entry;
  } else {
    m.cost_to_go_bytes = kReal * (stages + 1) * s;
    m.violation_bytes = m.cost_to_go_bytes;
    m.policy_bytes = stages * s * policy_entry;
  }
  m.forward_bytes = kReal * c * (nu + kForwardBlockStages * ni) +
                    stages * (kReal * (shape.state_grid.n_dims() + 1) + sizeof(long long) + shape.result_bytes_per_stage);
  m.stage_bytes = stage.host;
  m.device_bytes = stage.device;
  m.runtime_bytes = kProcessBytes + stage.runtime;
  return m;
}

int least_rows_checkpoint_spacing(int n_stages) {
  int spacing = 1;
  while (static_cast<long long>(spacing) * spacing < n_stages) ++spacing;
  return spacing;
}

MemoryEstimate plan_memory(const ProblemShape& shape, const Model& model, const StageBytes& stage,
                           std::size_t limit_bytes) {
  const MemoryEstimate full = estimate_memory(shape, model, stage);
  if (full.total() <= limit_bytes) return full;
  const int least_rows = least_rows_checkpoint_spacing(shape.n_stages);
  const MemoryEstimate bounded = estimate_memory(shape, model, stage, least_rows);
  check_memory(bounded.total() < full.total() ? bounded : full, limit_bytes);  // a few stages: no gain
  // Without memory dimensions, shorter segments where half of what the limit
  // leaves above the fewest rows holds their checkpoints (the other half
  // stays free): the cones the forward pass recomputes there
  // (host/dp_checkpoints.hpp) shrink with the square of their length. With
  // memory dimensions a cone evaluates each pair once per memory value,
  // which the structure-aware stages do not, so the forward pass recomputes
  // whole segments, and short ones only add a fixed cost per segment
  // (docs/dp_engine.md). Below least_rows the rows grow as the spacing
  // shrinks, so the first that fits is the shortest.
  if (shape.n_groups() > 1) return bounded;
  const std::size_t room = bounded.total() + (limit_bytes - bounded.total()) / 2;
  for (int spacing = 1; spacing < least_rows; ++spacing) {
    const MemoryEstimate shorter = estimate_memory(shape, model, stage, spacing);
    if (shorter.total() <= room) return shorter;
  }
  return bounded;
}

std::size_t available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return static_cast<std::size_t>(sysconf(_SC_PHYS_PAGES)) * static_cast<std::size_t>(sysconf(_SC_PAGE_SIZE));
}

void check_memory(const MemoryEstimate& e, std::size_t limit_bytes) {
  if (e.total() <= limit_bytes) return;
  throw InputError(
      {{"state_grid", "control_grid"}, {}, 0},
      fmt::format("grid too large: the solve needs an estimated {:.1f} MiB ({}) but only {:.1f} MiB are available; "
                  "coarsen {{state_grid}} or {{control_grid}}, or shorten the cycle",
      e.total() / kMiB, e.breakdown(), limit_bytes / kMiB));
}

void check_index_range(const ProblemShape& shape, const Model& model, StageKind kind, int batch_stages) {
  const long long s = shape.n_states(), c = shape.n_controls(), g = shape.n_groups();
  const long long per_control = std::max<long long>({static_cast<long long>(shape.control_sizes.size()),
                                                     model.n_intermediate(), 2});
  const long long rows = kind == StageKind::opencl ? opencl_batch(shape, batch_stages) + 1LL : 1LL;
  struct Extent {
    const char* what;
    long long n;  // its largest flat index + 1; products checked for overflow first
  };
  const auto product = [](long long a, long long b) {
    return (a > 0 && b > LLONG_MAX / a) ? LLONG_MAX : a * b;  // a problem may have no exogenous inputs (b = 0)
  };
  const Extent extents[] = {
      {"states x state dimensions", product(s, DP_MAX_DIMS)},
      {"states x state intermediates", product(s, model.n_state_intermediate())},
      {"states x transfer rows", product(s, rows)},
      {"controls x intermediates", product(c, per_control)},
      {"memory combinations squared", product(g, g)},
      {"stages x exogenous inputs", product(shape.n_stages, shape.n_exo)},
  };
  for (const Extent& e : extents)
    if (e.n > INT32_MAX)
      throw InputError({{"state_grid", "control_grid"}, {}, 0},
                       fmt::format("grid too large: {} ({} states, {} controls, {} stages) makes a flat index of "
                                   "{}, beyond the 32-bit indices of the stages (at most {}); coarsen {{state_grid}} "
                                   "or {{control_grid}}",
                                   e.what, s, c, shape.n_stages, e.n, INT32_MAX));
}

double backward_evaluations(const ProblemShape& shape, StageKind kind) {
  const double per_stage = static_cast<double>(kind == StageKind::reference ? shape.n_states() : shape.n_base()) *
                           static_cast<double>(shape.n_controls());
  return per_stage * shape.n_stages;
}

double rough_backward_seconds(double evaluations, StageKind kind, unsigned threads) {
  // Pairs per second per core, 2-core CI-class machine, paper grid on Artemis
  // (docs/performance.md: reference 13.1 s, cpu 0.43 s, opencl 0.48 s).
  const double per_core = kind == StageKind::reference ? 1.4e8 : kind == StageKind::opencl ? 3.2e8 : 3.6e8;
  return evaluations / (per_core * std::max(1u, threads));
}

}  // namespace hevdp::dp
