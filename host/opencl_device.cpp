#include "host/opencl_device.hpp"

#include <fmt/format.h>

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

std::vector<OpenClDevice> list_opencl_devices() {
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
      info.device = d;
      out.push_back(info);
    }
  }
  return out;
}

OpenClDevice select_opencl_device(int index) {
  const std::vector<OpenClDevice> devices = list_opencl_devices();
  if (devices.empty()) throw OpenClUnavailable("no OpenCL platform or device is installed");
  if (index >= 0) {
    if (index >= static_cast<int>(devices.size()))
      throw OpenClUnavailable(fmt::format("--device {}: there are only {} OpenCL devices (see `hevdp devices`)",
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
