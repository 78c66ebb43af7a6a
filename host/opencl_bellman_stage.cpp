#include "host/opencl_bellman_stage.hpp"

#include "host/opencl_program_cache.hpp"

#include "host/opencl_program_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hevdp::dp {
namespace {

template <class T>
cl::Buffer upload(const cl::Context& context, const std::vector<T>& data) {
  // A zero-size buffer is invalid in OpenCL; keep one element.
  std::vector<T> copy = data.empty() ? std::vector<T>(1) : data;
  return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, copy.size() * sizeof(T), copy.data());
}

// An error path must leave no command in flight on host memory that is freed
// as the exception unwinds (the solution's rows, the caller's arrays): wait for
// everything queued. A queue that cannot even finish has nothing more to give.
void drain(cl::CommandQueue& queue) noexcept {
  try {
    if (queue()) queue.finish();
  } catch (...) {
  }
}

std::vector<dp_real> memory_penalty_table(const Problem& problem, const Model& model, const MemoryLayout& layout) {
  return layout.penalty_table(problem.states.to_shared(), [&](const dp_real* xm, const dp_real* xk) {
    return model.memory_penalty(problem.params.data(), xm, xk);
  });
}

// Binds args to consecutive kernel arguments from `first` on.
template <class... Args>
void bind(cl::Kernel& kernel, cl_uint first, const Args&... args) {
  cl_uint i = first;
  (kernel.setArg(i++, args), ...);
}

}  // namespace

std::size_t OpenClBellmanStage::device_bytes(const Problem& p, const Model& model, int batch) {
  return estimate_device_bytes(shape_of(p), model, batch);  // the one estimate (host/dp_memory_estimate.cpp)
}

OpenClBellmanStage::OpenClBellmanStage(const Problem& problem, const Model& model, const OpenClDevice& device,
                                       const OpenClOptions& options)
    : problem_(problem), model_(model), layout_(problem.states), device_(device), options_(options) {
  if (options_.lanes == OpenClOptions::kAuto) options_.lanes = device.is_gpu ? 1 : 8;
  if (options_.lanes != 1 && options_.lanes != 8)
    throw std::invalid_argument(fmt::format("OpenCL lanes must be 1 or 8, not {}", options_.lanes));
  if (options_.local_size == OpenClOptions::kAuto) options_.local_size = device.is_gpu ? 64 : 2;
  n_states_ = problem.states.n_states();
  n_controls_ = problem.controls.n_controls();
  batch_ = std::max(1, std::min(options.batch_stages, problem.n_stages));
  constexpr double MiB = 1024.0 * 1024.0;
  const std::size_t need = device_bytes(problem, model, batch_);
  const std::size_t ring = sizeof(dp_real) * (batch_ + 1) * n_states_;
  if (need > device.global_memory_bytes * 0.9 || ring > device.max_allocation_bytes)
    throw OpenClUnavailable(fmt::format(
        "grid too large for OpenCL device '{}': needs {:.1f} MiB (largest buffer {:.1f} MiB), the device has "
        "{:.1f} MiB (largest buffer {:.1f} MiB)",
        device.name, need / MiB, ring / MiB, device.global_memory_bytes / MiB, device.max_allocation_bytes / MiB));
  check_work_group_size(device, options_.local_size);
  try {
    context_ = cl::Context(device.device);
    queue_ = cl::CommandQueue(context_, device.device);
    const MemoryLayout& layout = layout_;
    const int line_dim = options.structure_aware && model.has_line_form() ? line_dimension(problem.states) : -1;
    line_form_ = line_dim >= 0;
    lanes_ = line_form_ ? options_.lanes : 1;
    try {
      // No -cl-mad-enable or fast-math: bits must match the reference.
      program_ = build_opencl_program(context_, device, opencl_program_source(model, layout.n_groups, lanes_), "");
    } catch (const cl::BuildError& e) {
      std::string log;
      for (const auto& [dev, text] : e.getBuildLog()) log += text;
      throw OpenClUnavailable(fmt::format("OpenCL program build failed on '{}':\n{}", device.name, log));
    }
    prepare_controls_ = cl::Kernel(program_, line_form_ ? "dp_prepare_line_controls" : "dp_prepare_controls");
    bellman_ = cl::Kernel(program_, line_form_                ? "dp_bellman_stage_line"
                                    : options.structure_aware ? "dp_bellman_stage_structured"
                                                              : "dp_bellman_stage");
    prepare_states_ = cl::Kernel(program_, "dp_prepare_states");
    check_kernel_work_group_size(bellman_, device, options_.local_size);

    const dp_state_grid grid = problem.states.to_shared();
    params_ = upload(context_, problem.params);
    grid_ = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(grid), const_cast<dp_state_grid*>(&grid));
    exo_ = upload(context_, problem.exo);
    stage_exo_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(dp_real) * std::max(1, problem.n_exo));
    controls_ = upload(context_, problem.controls.flat_values());
    inter_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(dp_real) * std::max(1LL, n_controls_ * model.n_intermediate()));
    states_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(dp_real) * n_states_ * DP_MAX_DIMS);
    sinter_ = cl::Buffer(context_, CL_MEM_READ_WRITE,
                         sizeof(dp_real) * std::max(1LL, n_states_ * model.n_state_intermediate()));
    cost_to_go_ring_ = cl::Buffer(context_, CL_MEM_READ_WRITE, ring);
    violation_ring_ = cl::Buffer(context_, CL_MEM_READ_WRITE, ring);
    policy_ring_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(cl_uint) * batch_ * n_states_);

    bind(prepare_states_, 0, params_, grid_, states_, sinter_);
    queue_.enqueueNDRangeKernel(prepare_states_, cl::NullRange, global_range(n_states_), cl::NullRange);

    // Argument 0 of the prepare kernels is the stage, 0-2 of the Bellman
    // kernels the ring offsets (enqueue_stage); kernels/bellman_stage.cl.
    const auto n_exo = static_cast<cl_int>(problem.n_exo);
    const auto n_u = static_cast<cl_int>(problem.controls.n_dims());
    const auto n_controls = static_cast<cl_int>(n_controls_);
    work_items_ = n_states_;
    if (options.structure_aware) {
      base_states_ = upload(context_, layout.base_states);
      memory_layout_ = upload(context_, layout.packed());
      const std::vector<dp_real> table = memory_penalty_table(problem, model, layout);
      memory_penalty_ = upload(context_, table);
      same_penalty_rows_ = upload(context_, first_equal_penalty_rows(table, layout.n_groups));
      const auto n_base = static_cast<long long>(layout.base_states.size());
      work_items_ = (n_base + lanes_ - 1) / lanes_;
      if (line_form_) {
        line_controls_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(dp_real) * 2 * std::max(1LL, n_controls_));
        block_violation_ring_ =
            cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(dp_real) * (batch_ + 1) * std::max(1LL, work_items_));
        bind(prepare_controls_, 1, params_, exo_, n_exo, controls_, n_u, n_controls, inter_, grid_, memory_layout_,
             line_controls_);
        bind(bellman_, 3, params_, grid_, n_controls, inter_, states_, sinter_, base_states_,
             static_cast<cl_int>(n_base), memory_layout_, memory_penalty_, same_penalty_rows_, cost_to_go_ring_,
             violation_ring_, policy_ring_, static_cast<cl_int>(line_dim), line_controls_, block_violation_ring_);
      } else {
        bind(prepare_controls_, 1, params_, exo_, n_exo, controls_, n_u, n_controls, inter_, stage_exo_);
        bind(bellman_, 3, params_, grid_, stage_exo_, n_exo, controls_, n_u, n_controls, inter_, states_, sinter_,
             base_states_, static_cast<cl_int>(n_base), memory_layout_, memory_penalty_, same_penalty_rows_,
             cost_to_go_ring_, violation_ring_, policy_ring_);
      }
    } else {
      bind(prepare_controls_, 1, params_, exo_, n_exo, controls_, n_u, n_controls, inter_, stage_exo_);
      bind(bellman_, 3, params_, grid_, stage_exo_, n_exo, controls_, n_u, n_controls, inter_, states_, sinter_,
           cost_to_go_ring_, violation_ring_, policy_ring_);
    }
    queue_.finish();
  } catch (const cl::Error& e) {
    drain(queue_);
    throw OpenClUnavailable(fmt::format("OpenCL device '{}': {}", device.name, describe_cl_error(e)));
  }
}

cl::NDRange OpenClBellmanStage::global_range(long long items) const {
  if (options_.local_size <= 0) return cl::NDRange(static_cast<std::size_t>(items));
  const long long l = options_.local_size;
  return cl::NDRange(static_cast<std::size_t>((items + l - 1) / l * l));
}

void OpenClBellmanStage::enqueue_stage(int stage, int next_row, int out_row, int policy_row) {
  const cl::NDRange local = options_.local_size > 0 ? cl::NDRange(options_.local_size) : cl::NullRange;
  prepare_controls_.setArg(0, static_cast<cl_int>(stage));
  queue_.enqueueNDRangeKernel(prepare_controls_, cl::NullRange, cl::NDRange(n_controls_), cl::NullRange);
  bind(bellman_, 0, static_cast<cl_int>(next_row * n_states_), static_cast<cl_int>(out_row * n_states_),
       static_cast<cl_int>(policy_row * n_states_));
  queue_.enqueueNDRangeKernel(bellman_, cl::NullRange, global_range(work_items_), local);
}

void OpenClBellmanStage::params_changed() {
  try {
    queue_.enqueueWriteBuffer(params_, CL_TRUE, 0, sizeof(dp_real) * problem_.params.size(), problem_.params.data());
    queue_.enqueueNDRangeKernel(prepare_states_, cl::NullRange, global_range(n_states_), cl::NullRange);
    if (options_.structure_aware) {
      const std::vector<dp_real> table = memory_penalty_table(problem_, model_, layout_);
      queue_.enqueueWriteBuffer(memory_penalty_, CL_TRUE, 0, sizeof(dp_real) * table.size(), table.data());
      const std::vector<int> same = first_equal_penalty_rows(table, layout_.n_groups);
      queue_.enqueueWriteBuffer(same_penalty_rows_, CL_TRUE, 0, sizeof(int) * same.size(), same.data());
    }
    queue_.finish();
  } catch (const cl::Error& e) {
    drain(queue_);
    throw std::runtime_error(describe_cl_error(e));
  }
}

// The line kernel's block values of a violation row the host uploads: every
// work item's the row's one value, or NaN where it has more.
void OpenClBellmanStage::upload_block_violation(const dp_real* violation, int ring_row) {
  if (!line_form_) return;
  dp_real value;
  if (!one_value(violation, n_states_, &value)) value = NAN;
  block_violation_upload_.assign(static_cast<std::size_t>(work_items_), value);
  queue_.enqueueWriteBuffer(block_violation_ring_, CL_TRUE, sizeof(dp_real) * ring_row * work_items_,
                            sizeof(dp_real) * work_items_, block_violation_upload_.data());
}

void OpenClBellmanStage::run(int stage, const StageRows& rows) {
  try {
    const std::size_t row = sizeof(dp_real) * n_states_;
    queue_.enqueueWriteBuffer(cost_to_go_ring_, CL_FALSE, row, row, rows.cost_to_go_next);
    queue_.enqueueWriteBuffer(violation_ring_, CL_FALSE, row, row, rows.violation_next);
    upload_block_violation(rows.violation_next, 1);
    enqueue_stage(stage, 1, 0, 0);
    queue_.enqueueReadBuffer(cost_to_go_ring_, CL_FALSE, 0, row, rows.cost_to_go);
    queue_.enqueueReadBuffer(violation_ring_, CL_FALSE, 0, row, rows.violation);
    queue_.enqueueReadBuffer(policy_ring_, CL_TRUE, 0, sizeof(cl_uint) * n_states_, rows.policy);
  } catch (const cl::Error& e) {
    drain(queue_);
    throw std::runtime_error(describe_cl_error(e));
  }
}

void OpenClBellmanStage::run_backward(Solution& sol, const Progress& progress) {
  static_assert(sizeof(cl_uint) == sizeof(uint32_t));
  const std::size_t row = sizeof(dp_real) * n_states_;
  std::vector<uint32_t> policy(static_cast<std::size_t>(batch_) * n_states_);
  try {
    int top = sol.n_stages - 1;  // highest stage of the next batch
    int n = std::min(batch_, top + 1);
    queue_.enqueueWriteBuffer(cost_to_go_ring_, CL_FALSE, n * row, row, sol.cost_to_go_at(sol.n_stages));
    queue_.enqueueWriteBuffer(violation_ring_, CL_FALSE, n * row, row, sol.violation_at(sol.n_stages));
    upload_block_violation(sol.violation_at(sol.n_stages), n);
    while (top >= 0) {
      const int low = top - n + 1;
      for (int k = top; k >= low; --k) enqueue_stage(k, k - low + 1, k - low, k - low);
      queue_.enqueueReadBuffer(cost_to_go_ring_, CL_FALSE, 0, n * row, sol.cost_to_go.data() + low * n_states_);
      queue_.enqueueReadBuffer(violation_ring_, CL_FALSE, 0, n * row, sol.violation.data() + low * n_states_);
      queue_.enqueueReadBuffer(policy_ring_, CL_TRUE, 0, sizeof(cl_uint) * n * n_states_, policy.data());
      for (int k = low; k <= top; ++k) sol.policy.set_stage(k, policy.data() + (k - low) * n_states_);
      if (progress) progress(sol.n_stages - low, sol.n_stages);
      top = low - 1;
      const int next_n = std::min(batch_, top + 1);
      if (next_n > 0) {
        queue_.enqueueCopyBuffer(cost_to_go_ring_, cost_to_go_ring_, 0, next_n * row, row);
        queue_.enqueueCopyBuffer(violation_ring_, violation_ring_, 0, next_n * row, row);
        if (line_form_) {
          const std::size_t blocks = sizeof(dp_real) * work_items_;
          queue_.enqueueCopyBuffer(block_violation_ring_, block_violation_ring_, 0, next_n * blocks, blocks);
        }
      }
      n = next_n;
    }
  } catch (const cl::Error& e) {
    drain(queue_);
    throw std::runtime_error(describe_cl_error(e));
  }
}

}  // namespace hevdp::dp
