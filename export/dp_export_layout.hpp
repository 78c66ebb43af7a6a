// The layout of a DP export file (--export-dp, docs/export.md): dataset
// names, the order of their dimensions and their chunks, shared by the
// writer, the reader and the size estimate so that the three agree.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "host/dp_grid.hpp"

namespace hevdp::hdf5_export::dp_export {

inline const char* const kFormat = "hevdp-dp-export";
constexpr int kFormatVersion = 1;

inline const char* const kCostToGo = "/cost_to_go";  // float64 (stages + 1, state dims...)
inline const char* const kViolation = "/violation";  // float64 (stages + 1, state dims...)
inline const char* const kPolicy = "/policy";        // uint8/16/32 (stages, state dims...): flat control index
inline const char* const kStates = "/states";        // one float64 dataset of node values per state dimension
inline const char* const kControls = "/controls";    // one float64 dataset of values per control dimension
inline const char* const kStageInputs = "/stage_inputs";  // one float64 (stages) dataset per exogenous input

// gzip level: 1 compresses the shuffled doubles nearly as well as 6 in a
// fraction of the time (docs/export.md has the measurements).
constexpr int kDeflateLevel = 1;
// Chunks of about 1 MiB: a stage of the paper's grid is 32 KiB, so one chunk
// holds 32 stages, and reading one stage inflates 1 MiB.
constexpr std::size_t kChunkBytes = 1u << 20;

// (rows, state dims...): rows are stages (+1 for the value functions), the
// state dimensions in the engine's order, the last fastest, which is the
// engine's flat state index, so a stage's row is contiguous in the file's
// order as in memory.
std::vector<unsigned long long> array_shape(const dp::StateGrid& states, long long rows);
// Whole stages per chunk where a stage fits kChunkBytes, else one stage cut
// along its leading state dimensions.
std::vector<unsigned long long> chunk_shape(const std::vector<unsigned long long>& shape, std::size_t element_bytes);

}  // namespace hevdp::hdf5_export::dp_export
