// OpenCL platforms and devices: discovery, listing and selection. Devices are
// numbered across all platforms in the order the ICD loader reports them.
#pragma once

#include <CL/opencl.hpp>
#include <string>
#include <vector>

namespace hevdp::dp {

struct OpenClDevice {
  int index = 0;
  std::string platform;
  std::string name;
  std::string version;
  bool fp64 = false;
  bool is_gpu = false;
  unsigned long long global_memory_bytes = 0;
  unsigned long long max_allocation_bytes = 0;
  cl::Device device;
};

// Every device of every platform; empty when no platform is installed.
std::vector<OpenClDevice> list_opencl_devices();

// Thrown when no usable OpenCL device is there or it cannot run the solve;
// `auto` falls back to the CPU on it, `opencl` turns it into exit code 2.
class OpenClUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The device numbered `index`, or (index < 0) the first with fp64, GPUs first.
OpenClDevice select_opencl_device(int index);

// "clEnqueueNDRangeKernel failed: CL_OUT_OF_RESOURCES (-5)"
std::string describe_cl_error(const cl::Error& e);

}  // namespace hevdp::dp
