// A cache of built OpenCL program binaries, so that repeated runs do not
// rebuild the program (1.0 to 1.8 s a run on PoCL with its own kernel cache
// off; docs/opencl.md has the measurement). An entry is keyed on everything that can change the
// binary: the program source, the platform, the device, its version and
// driver version, and the build options; the file holds the whole key and is
// compared in full on load (no trust in a hash alone). A missing, truncated or
// corrupt entry, or one the driver refuses, is rebuilt from source and
// rewritten atomically (a temporary file renamed over it), so a crash while
// writing leaves the old entry or none. Results do not depend on the cache:
// a binary built from the same source with the same options is the same
// program (tests/opencl_program_cache_test.cpp compares the bits).
//
// Location: $XDG_CACHE_HOME/hevdp/opencl, else ~/.cache/hevdp/opencl
// (the XDG base directory convention). HEVDP_OPENCL_CACHE=off (or 0, no)
// turns the cache off; HEVDP_OPENCL_CACHE_DIR names another folder; a
// caller's choice (OpenClOptions::program_cache, the CLI's --opencl-cache)
// comes before both.
#pragma once

#include <CL/opencl.hpp>
#include <filesystem>
#include <string>

#include "host/opencl_device.hpp"

namespace hevdp::dp {

// Where the cache lives now, or an empty path when it is turned off (or no
// location can be found: neither XDG_CACHE_HOME nor HOME set). choice: the
// caller's, as OpenClOptions::program_cache ("" the default, "off", a folder).
std::filesystem::path opencl_program_cache_dir(const std::string& choice = "");

// What the builds of this process did, for the tests and the log.
struct ProgramCacheStats {
  int hits = 0;         // loaded from the cache
  int builds = 0;       // built from source (a miss, a bad entry or the cache off)
  int bad_entries = 0;  // entries that were there but unusable, and were rebuilt
  int writes = 0;       // entries written
  int write_failures = 0;  // entries that could not be written (the build still succeeded)
};
ProgramCacheStats opencl_program_cache_stats();

// The program built for `device` from `source` with `options`: from the
// cache when it holds a usable entry, else built (and stored). Throws
// cl::BuildError as cl::Program::build does when the source does not build.
cl::Program build_opencl_program(const cl::Context& context, const OpenClDevice& device, const std::string& source,
                                 const std::string& options, const std::string& cache_choice = "");

}  // namespace hevdp::dp
