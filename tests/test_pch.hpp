// The headers most test programs parse, precompiled once for all of them
// (tests/CMakeLists.txt): GoogleTest, nlohmann/json and fmt, the solver's and
// the tests' own support. Parsing these took more than half of building a
// test program. A test file still includes what it uses: this list only
// saves the compiler the work, and a test built without it (another
// compiler, CMAKE_DISABLE_PRECOMPILE_HEADERS) compiles the same.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "host/dp_solver.hpp"
#include "host/input_error.hpp"
#include "model/p2/p2_results.hpp"
#include "model/p2/p2_solve.hpp"
#include "test_support.hpp"
