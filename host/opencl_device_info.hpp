// What the program tells of the OpenCL devices without the OpenCL headers
// (`hevdp devices`, the Python module, users of include/hevdp/engine.hpp);
// the backend's own device handle is host/opencl_device.hpp. Devices are
// numbered across all platforms in the order the ICD loader reports them.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace hevdp::dp {

struct OpenClDeviceInfo {
  int index = 0;
  std::string platform;
  std::string name;
  std::string version;
  bool fp64 = false;
  bool is_gpu = false;
  unsigned long long global_memory_bytes = 0;
  unsigned long long max_allocation_bytes = 0;
  std::size_t max_work_group_size = 0;  // the smaller of the device's and its first dimension's limit
};

// Thrown when no usable OpenCL device is there or it cannot run the solve;
// `auto` falls back to the CPU on it, `opencl` turns it into exit code 2.
class OpenClUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every device of every platform; empty when no platform is installed.
// Throws OpenClUnavailable when a device fails a query.
std::vector<OpenClDeviceInfo> list_opencl_devices();

}  // namespace hevdp::dp
