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
  std::size_t max_work_group_size = 0;  // the smaller of the device's and its first dimension's limit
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

// Throw InputError naming --work-group-size and the limit when `local_size`
// (> 0) exceeds what the device, or the built kernel on it, can take: a
// usage error, found before anything is queued.
void check_work_group_size(const OpenClDevice& device, int local_size);
void check_kernel_work_group_size(const cl::Kernel& kernel, const OpenClDevice& device, int local_size);

// "clEnqueueNDRangeKernel failed: CL_OUT_OF_RESOURCES (-5)"
std::string describe_cl_error(const cl::Error& e);

}  // namespace hevdp::dp
