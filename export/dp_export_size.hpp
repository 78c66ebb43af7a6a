// What a DP export file takes, from the problem's sizes alone (before the
// solve): its largest size on disk and the memory writing it needs beside
// the solution, and the check that both fit.
#pragma once

#include <cstddef>
#include <string>

#include "host/dp_memory_estimate.hpp"

namespace hevdp::hdf5_export {

struct DpExportSize {
  // Every array uncompressed, plus gzip's worst-case growth and the file's
  // metadata: compression usually saves much of it (docs/export.md), but how
  // much is known only once written.
  std::size_t file_bytes_max = 0;
  // Chunk buffers of the filters, the chunk cache, the library and the stage
  // input columns; the solution's arrays are written in place, not copied.
  std::size_t memory_bytes = 0;
};
DpExportSize estimate_dp_export(const dp::ProblemShape& shape);

// Throws InputError about `field` (its id), naming `path`, when `files` such files do not
// fit the free space of path's folder (statvfs) or one passes the file-size
// limit (ulimit -f), or when the solve's memory and the writing's pass
// `memory_limit_bytes`.
void check_dp_export_room(const std::string& path, const std::string& field, const DpExportSize& size, int files,
                          std::size_t solve_memory_bytes, std::size_t memory_limit_bytes);

}  // namespace hevdp::hdf5_export
