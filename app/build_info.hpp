// What hevdp was built from: the project version and the source revision
// (`git describe --always --dirty` when CMake configured the build, or
// "unknown ..." outside a git checkout). `hevdp --version` prints them and
// every result folder records them (build_info_json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace hevdp::app {

const char* hevdp_version();   // defined in the generated build_info.cpp
const char* hevdp_revision();
std::string version_text();    // "hevdp 0.1.0 (revision ...)"
nlohmann::ordered_json build_info_json();  // {"version": ..., "revision": ...}

}  // namespace hevdp::app
