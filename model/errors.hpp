// Error types that map to the CLI's exit codes: InputError (bad input or
// usage, exit 2) and everything else (exit 1). InputError is the engine's
// (host/input_error.hpp), so that the engine depends on nothing in model/.
#pragma once

#include "host/input_error.hpp"
