// The checks of a request's fields, the same for every front end. Each throws
// an InputError about the field (its id, as in app/requests.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "host/backend.hpp"
#include "host/dp_grid.hpp"

namespace hevdp::app {

// A finite number in [lo, hi]; `range` says it in words ("within [0, 1]").
void check_number(double value, double lo, double hi, const std::string& field, const std::string& range);
// A grid LO:STEP:HI as dp::parse_range accepts it: finite, STEP > 0, HI > LO, at most 1e8 points.
void check_grid(const dp::UniformRange& range, const std::string& field);
// A memory limit in MiB, from 1 MiB (less cannot hold a solve) to 2^40 MiB
// (beyond, bytes overflow 64 bits), when given.
void check_memory_limit(const std::optional<double>& mib);
// The limit in bytes; 0 when unset (the memory available, as SolveSettings reads it).
std::size_t memory_limit_bytes(const std::optional<double>& mib);
// The OpenCL options' values: work_group_size >= 0, work_item_lanes 1 or 8 (the
// device number is the engine's to check, host/backend.cpp).
void check_backend_choice(const dp::BackendChoice& choice);

}  // namespace hevdp::app
