// The vectorized stage loops for the series hybrid (fallback/line_lanes.hpp,
// fallback/plane_lanes.hpp), compiled with HEVDP_LINE_LANES_FLAGS (CMakeLists.txt).
#include "model/shev/shev_model.hpp"

namespace hevdp::shev {

void ShevFunctions::line_blocks(dp::line::Isa isa, const dp::line::Stage& s, int begin, int end,
                                const dp::line::Scratch& w) {
  dp::line::run_blocks<ShevFunctions>(isa, s, begin, end, w);
}

void ShevFunctions::plane_blocks(dp::line::Isa isa, const dp::plane::Stage& s, int begin, int end,
                                 const dp::plane::Scratch& w) {
  dp::plane::run_blocks<ShevFunctions>(isa, s, begin, end, w);
}

}  // namespace hevdp::shev
