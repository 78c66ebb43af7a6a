// The built-in vehicle: the paper's Table 1 with maps generated from
// parametric physical models (docs/model.md lists every assumption).
#pragma once

#include "vehicle.hpp"

namespace hevdp {

Vehicle default_vehicle();

}  // namespace hevdp
