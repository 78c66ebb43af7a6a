// The vectorized plane-stage loops for the tiny plane-form model
// (fallback/plane_lanes.hpp), compiled with HEVDP_LINE_LANES_FLAGS.
#include "plane_problem.hpp"

namespace hevdp::dp {

void CellFunctions::plane_blocks(line::Isa isa, const plane::Stage& s, int begin, int end, const plane::Scratch& w) {
  plane::run_blocks<CellFunctions>(isa, s, begin, end, w);
}

}  // namespace hevdp::dp
