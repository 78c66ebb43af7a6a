// The export in a build without HDF5 (HEVDP_HDF5=OFF, CMakeLists.txt): the
// front ends refuse --export-dp before the solve (dp_export_built), so these
// throw only when called past that check.
#include <stdexcept>

#include "export/dp_export_reader.hpp"
#include "export/dp_export_writer.hpp"

namespace hevdp::hdf5_export {

namespace {
[[noreturn]] void unavailable(const std::string& path) {
  throw std::runtime_error("cannot write or read '" + path + "': this hevdp was built without HDF5 (HEVDP_HDF5=OFF)");
}
}  // namespace

bool dp_export_built() { return false; }

void write_dp_export(const std::string& path, const dp::Problem&, const dp::Solution&, const DpExportLabels&,
                     const DpExportAttributes&) {
  unavailable(path);
}

dp::Solution read_dp_export(const std::string& path, const dp::Problem&) { unavailable(path); }

}  // namespace hevdp::hdf5_export
