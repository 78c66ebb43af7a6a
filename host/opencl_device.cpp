#include "host/opencl_device.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "host/input_error.hpp"

namespace hevdp::dp {
namespace {

const char* cl_error_name(cl_int code) {
  switch (code) {
    case CL_DEVICE_NOT_FOUND: return "CL_DEVICE_NOT_FOUND";
    case CL_DEVICE_NOT_AVAILABLE: return "CL_DEVICE_NOT_AVAILABLE";
    case CL_COMPILER_NOT_AVAILABLE: return "CL_COMPILER_NOT_AVAILABLE";
    case CL_MEM_OBJECT_ALLOCATION_FAILURE: return "CL_MEM_OBJECT_ALLOCATION_FAILURE";
    case CL_OUT_OF_RESOURCES: return "CL_OUT_OF_RESOURCES";
    case CL_OUT_OF_HOST_MEMORY: return "CL_OUT_OF_HOST_MEMORY";
    case CL_BUILD_PROGRAM_FAILURE: return "CL_BUILD_PROGRAM_FAILURE";
    case CL_INVALID_VALUE: return "CL_INVALID_VALUE";
    case CL_INVALID_DEVICE: return "CL_INVALID_DEVICE";
    case CL_INVALID_BUFFER_SIZE: return "CL_INVALID_BUFFER_SIZE";
    case CL_INVALID_KERNEL_ARGS: return "CL_INVALID_KERNEL_ARGS";
    case CL_INVALID_WORK_GROUP_SIZE: return "CL_INVALID_WORK_GROUP_SIZE";
    case CL_INVALID_ARG_SIZE: return "CL_INVALID_ARG_SIZE";
    case -1001: return "CL_PLATFORM_NOT_FOUND_KHR";
  }
  return "CL error";
}

}  // namespace

std::string describe_cl_error(const cl::Error& e) {
  return fmt::format("{} failed: {} ({})", e.what(), cl_error_name(e.err()), e.err());
}

std::vector<OpenClDevice> opencl_devices() {
  std::vector<OpenClDevice> out;
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    return out;  // no ICD or no platform: nothing to list
  }
  for (const cl::Platform& p : platforms) {
    std::vector<cl::Device> devices;
    try {
      p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;
    }
    for (const cl::Device& d : devices) {
      OpenClDevice info;
      info.index = static_cast<int>(out.size());
      info.platform = p.getInfo<CL_PLATFORM_NAME>();
      info.name = d.getInfo<CL_DEVICE_NAME>();
      info.version = d.getInfo<CL_DEVICE_VERSION>();
      info.fp64 = d.getInfo<CL_DEVICE_DOUBLE_FP_CONFIG>() != 0;
      info.is_gpu = (d.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU) != 0;
      info.global_memory_bytes = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
      info.max_allocation_bytes = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
      const std::vector<std::size_t> item_sizes = d.getInfo<CL_DEVICE_MAX_WORK_ITEM_SIZES>();
      info.max_work_group_size = d.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
      if (!item_sizes.empty()) info.max_work_group_size = std::min(info.max_work_group_size, item_sizes[0]);
      info.device = d;
      out.push_back(info);
    }
  }
  return out;
}

std::vector<OpenClDeviceInfo> list_opencl_devices() {
  try {
    const std::vector<OpenClDevice> devices = opencl_devices();
    return std::vector<OpenClDeviceInfo>(devices.begin(), devices.end());
  } catch (const cl::Error& e) {
    throw OpenClUnavailable(fmt::format("OpenCL device discovery failed: {}", describe_cl_error(e)));
  }
}

void check_work_group_size(const OpenClDevice& device, int local_size) {
  if (local_size > 0 && static_cast<std::size_t>(local_size) > device.max_work_group_size)
    throw InputError(about_field("work_group_size"),
                     fmt::format("{{work_group_size}} {}: OpenCL device {} '{}' takes at most {}", local_size,
                                 device.index, device.name, device.max_work_group_size));
}

void check_kernel_work_group_size(const cl::Kernel& kernel, const OpenClDevice& device, int local_size) {
  const std::size_t kernel_max = kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device.device);
  if (local_size > 0 && static_cast<std::size_t>(local_size) > kernel_max)
    throw InputError(about_field("work_group_size"),
                     fmt::format("{{work_group_size}} {}: the Bellman kernel on OpenCL device {} '{}' takes at most {}",
                                 local_size, device.index, device.name, kernel_max));
}

OpenClDevice select_opencl_device(int index) {
  std::vector<OpenClDevice> devices;
  try {
    devices = opencl_devices();
  } catch (const cl::Error& e) {  // a device that fails a query: `auto` falls back to the CPU
    throw OpenClUnavailable(fmt::format("OpenCL device discovery failed: {}", describe_cl_error(e)));
  }
  if (devices.empty()) throw OpenClUnavailable("no OpenCL platform or device is installed");
  if (index >= 0) {
    if (index >= static_cast<int>(devices.size()))
      throw OpenClUnavailable({{"device", "device_list"}, {}, 0},
                              fmt::format("{{device}} {}: there are only {} OpenCL devices (see {{device_list}})",
                                          index, devices.size()));
    if (!devices[index].fp64)
      throw OpenClUnavailable(fmt::format("OpenCL device {} ({}) has no double precision (cl_khr_fp64), which the "
                                          "solver needs",
                                          index, devices[index].name));
    return devices[index];
  }
  for (bool want_gpu : {true, false})
    for (const OpenClDevice& d : devices)
      if (d.fp64 && d.is_gpu == want_gpu) return d;
  throw OpenClUnavailable("no OpenCL device supports double precision (cl_khr_fp64)");
}

}  // namespace hevdp::dp
