// Error types that map to the CLI's exit codes: InputError (bad input or
// usage, exit 2) and everything else (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace hevdp {

// Bad input: a file, field, option or grid the user can fix. The message
// names the file and line or field.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hevdp
