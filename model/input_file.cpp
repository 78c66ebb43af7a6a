#include "model/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "model/errors.hpp"

namespace hevdp {

std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  std::error_code ignored;
  // An ifstream opens a directory without complaint and then reads nothing.
  if (std::filesystem::is_directory(path, ignored)) throw InputError(path + ": cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open for reading: {}", path, std::strerror(errno)));
  // Read one byte past the cap, whatever the file claims to be (devices and
  // FIFOs report no size).
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n > max_bytes)
    throw InputError(fmt::format("{}: more than {} MiB, the limit for a {}", path, max_bytes >> 20, kind));
  text.resize(n);
  return text;
}

}  // namespace hevdp
