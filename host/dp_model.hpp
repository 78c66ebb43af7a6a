// The C++ face of a model whose arithmetic is written once in a shared header
// (common subset of C++ and OpenCL C). The DP engine only ever sees this.
#pragma once

#include <memory>
#include <string>

#include "dp_common.h"

namespace hevdp::dp {

struct Problem;
class BellmanStage;

// A shared header for the OpenCL build: its file name, as other shared
// headers #include it, and its text, embedded in the binary.
struct KernelSource {
  std::string name;
  std::string text;
};

class Model {
 public:
  virtual ~Model() = default;
  virtual std::string name() const = 0;
  virtual int n_intermediate() const = 0;
  // Per (stage, control): the state-independent part of the stage.
  virtual void prepare_control(const dp_real* params, const dp_real* exo, const dp_real* u,
                               dp_real* inter) const = 0;
  virtual int n_state_intermediate() const = 0;
  // Per state: what depends on the state alone.
  virtual void prepare_state(const dp_real* params, const dp_real* x, dp_real* sinter) const = 0;
  // Per (stage, state, control): the stage cost without the memory penalty
  // (INFINITY if infeasible) and the next state.
  virtual dp_real transition(const dp_real* params, const dp_real* exo, const dp_real* inter, const dp_real* sinter,
                             const dp_real* x, const dp_real* u, dp_real* x_next) const = 0;
  // The stage cost's part that depends on the memory dimensions (dp_common.h).
  virtual dp_real memory_penalty(const dp_real* params, const dp_real* x, const dp_real* x_next) const = 0;
  // The model's shared header, for the OpenCL build; name() is the prefix of
  // its function names (<prefix>_prepare_control ...).
  virtual KernelSource kernel_source() const = 0;
  // Whether the header also has the line form (kernels/dp_common.h).
  virtual bool has_line_form() const { return false; }
  // The line form's per-lane header that the model's header includes
  // (stamped per lane width, like kernels/dp_lanes.h); empty without one.
  virtual KernelSource line_lanes_source() const { return {}; }
  // Whether the header also has the plane form (kernels/dp_common.h), and
  // its per-lane header, as for the line form.
  virtual bool has_plane_form() const { return false; }
  virtual KernelSource plane_lanes_source() const { return {}; }
  // The scalar reference Bellman stage for this model (fallback/).
  virtual std::unique_ptr<BellmanStage> make_reference_stage(const Problem& problem) const = 0;
  // The CPU stage that evaluates each pair once per non-memory state (fallback/).
  virtual std::unique_ptr<BellmanStage> make_structure_aware_stage(const Problem& problem) const = 0;
};

// Adapts a struct of static functions that forward to the shared header.
// Functions must provide: kName (the function prefix), kIntermediate,
// kStateIntermediate, prepare_control, prepare_state, transition, memory_penalty and
// kernel_source() (the embedded header's KernelSource); with kLineForm also
// line_cost, line_next, line_memory and line_lanes_source(); with kPlaneForm
// plane_cost, plane_next, plane_lanes_source() and plane_blocks (the
// per-instruction-set loops of fallback/plane_lanes.hpp). Defined in
// fallback/shared_header_model.hpp, with the CPU stages it makes.
template <class Functions>
class SharedHeaderModel;

}  // namespace hevdp::dp
