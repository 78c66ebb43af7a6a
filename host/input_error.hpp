// The error a user can fix: a file, field, option or grid (the CLI's exit
// code 2). It lives with the engine, which raises it for grids, problems and
// backends; everything else that fails is another std::exception (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace hevdp {

// The message names the file and line, the field or the option.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hevdp
