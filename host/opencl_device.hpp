// OpenCL devices for the backend: discovery with the device handle, and
// selection. What is known of them without the OpenCL headers is
// host/opencl_device_info.hpp.
#pragma once

#include <CL/opencl.hpp>
#include <string>
#include <vector>

#include "host/opencl_device_info.hpp"

namespace hevdp::dp {

struct OpenClDevice : OpenClDeviceInfo {
  cl::Device device;
};

// Every device of every platform (list_opencl_devices, with the handles).
std::vector<OpenClDevice> opencl_devices();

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
