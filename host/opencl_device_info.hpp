// What the program tells of the OpenCL devices without the OpenCL headers
// (`hevdp devices`, the Python module, users of include/hevdp/engine.hpp);
// the backend's own device handle is host/opencl_device.hpp. Devices are
// numbered across all platforms in the order the ICD loader reports them.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "host/input_error.hpp"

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
// It may be about a field (the device asked for), as InputError is, which it
// becomes for `opencl`.
class OpenClUnavailable : public std::runtime_error {
 public:
  explicit OpenClUnavailable(const std::string& text) : OpenClUnavailable(InputError::About{}, text) {}
  OpenClUnavailable(InputError::About about, const std::string& text)
      : std::runtime_error(InputError(about, text).what()), about_(std::move(about)), text_(text) {}
  const InputError::About& about() const { return about_; }
  const std::string& text() const { return text_; }

 private:
  InputError::About about_;
  std::string text_;
};

// Every device of every platform; empty when no platform is installed.
// Throws OpenClUnavailable when a device fails a query.
std::vector<OpenClDeviceInfo> list_opencl_devices();

}  // namespace hevdp::dp
