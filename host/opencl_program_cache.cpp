#include "host/opencl_program_cache.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <optional>
#include <system_error>
#include <vector>

#include "host/atomic_write.hpp"
#include "host/fnv1a.hpp"

namespace hevdp::dp {
namespace {

namespace fs = std::filesystem;

// Bumped when the file layout below changes, so old files read as misses.
constexpr char kMagic[] = "hevdp-opencl-program-cache 1\n";
// Entries larger than this are not ours (a PoCL binary of the p2 program is
// about 1 MiB); refused before reading them whole.
constexpr std::uint64_t kMaxEntryBytes = std::uint64_t(1) << 30;

std::mutex stats_mutex;
ProgramCacheStats stats;

void count(int ProgramCacheStats::*field) {
  std::lock_guard<std::mutex> lock(stats_mutex);
  ++(stats.*field);
}

bool turned_off(const char* value) {
  if (!value) return false;
  std::string v(value);
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  return v == "0" || v == "off" || v == "no" || v == "false";
}

// Everything that can change the binary.
std::string cache_key(const OpenClDevice& device, const std::string& source, const std::string& options) {
  const cl::Platform platform(device.device.getInfo<CL_DEVICE_PLATFORM>());
  return fmt::format("platform: {}\nplatform version: {}\ndevice: {}\ndevice version: {}\ndriver version: {}\n"
                     "build options: {}\nsource bytes: {}\n{}",
                     platform.getInfo<CL_PLATFORM_NAME>(), platform.getInfo<CL_PLATFORM_VERSION>(),
                     device.device.getInfo<CL_DEVICE_NAME>(), device.device.getInfo<CL_DEVICE_VERSION>(),
                     device.device.getInfo<CL_DRIVER_VERSION>(), options, source.size(), source);
}

void append_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

bool read_u64(const std::string& in, std::size_t& at, std::uint64_t& v) {
  if (in.size() - at < 8) return false;
  v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<unsigned char>(in[at + i])) << (8 * i);
  at += 8;
  return true;
}

// magic, key size, key, binary size, binary, FNV-1a of key and binary.
std::string encode(const std::string& key, const std::vector<unsigned char>& binary) {
  std::string out = kMagic;
  append_u64(out, key.size());
  out += key;
  append_u64(out, binary.size());
  out.append(reinterpret_cast<const char*>(binary.data()), binary.size());
  append_u64(out, fnv1a(binary.data(), binary.size(), fnv1a(key.data(), key.size())));
  return out;
}

// The binary of an entry for exactly this key, or nothing when the file is
// another key's, truncated, or altered.
std::optional<std::vector<unsigned char>> decode(const std::string& file, const std::string& key) {
  const std::size_t magic = std::strlen(kMagic);
  if (file.compare(0, magic, kMagic) != 0) return std::nullopt;
  std::size_t at = magic;
  std::uint64_t key_size = 0, binary_size = 0, check = 0;
  if (!read_u64(file, at, key_size) || key_size != key.size() || file.size() - at < key_size) return std::nullopt;
  if (file.compare(at, key_size, key) != 0) return std::nullopt;
  at += key_size;
  if (!read_u64(file, at, binary_size) || binary_size == 0 || file.size() - at < binary_size) return std::nullopt;
  std::vector<unsigned char> binary(file.begin() + at, file.begin() + at + binary_size);
  at += binary_size;
  if (!read_u64(file, at, check) || at != file.size()) return std::nullopt;
  if (check != fnv1a(binary.data(), binary.size(), fnv1a(key.data(), key.size()))) return std::nullopt;
  return binary;
}

std::optional<std::string> read_file(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size > kMaxEntryBytes) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::string text(size, '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) return std::nullopt;
  return text;
}

// Through the program's one writer (a temporary beside the entry, flushed and
// renamed over it): readers see the old entry or the whole new one. A cache
// that cannot be written is no error; the caller counts it.
bool write_entry(const fs::path& path, const std::string& bytes) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  try {
    write_file_atomically(path.string(), bytes);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

std::optional<cl::Program> program_from_binary(const cl::Context& context, const OpenClDevice& device,
                                               const std::vector<unsigned char>& binary, const std::string& options) {
  try {
    std::vector<cl_int> status;
    cl::Program program(context, {device.device}, cl::Program::Binaries{binary}, &status);
    if (status.size() != 1 || status[0] != CL_SUCCESS) return std::nullopt;
    program.build({device.device}, options.c_str());
    return program;
  } catch (const cl::Error&) {  // CL_INVALID_BINARY, or a build of the binary that fails
    return std::nullopt;
  }
}

}  // namespace

fs::path opencl_program_cache_dir(const std::string& choice) {
  if (choice == "off") return {};
  if (!choice.empty()) return fs::path(choice);
  if (turned_off(std::getenv("HEVDP_OPENCL_CACHE"))) return {};
  if (const char* dir = std::getenv("HEVDP_OPENCL_CACHE_DIR"); dir && *dir) return fs::path(dir);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "hevdp" / "opencl";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "hevdp" / "opencl";
  return {};
}

ProgramCacheStats opencl_program_cache_stats() {
  std::lock_guard<std::mutex> lock(stats_mutex);
  return stats;
}

cl::Program build_opencl_program(const cl::Context& context, const OpenClDevice& device, const std::string& source,
                                 const std::string& options, const std::string& cache_choice) {
  const fs::path dir = opencl_program_cache_dir(cache_choice);
  std::string key;
  fs::path entry;
  if (!dir.empty()) {
    key = cache_key(device, source, options);
    entry = dir / fmt::format("{:016x}.bin", fnv1a(key.data(), key.size()));
    if (const std::optional<std::string> file = read_file(entry)) {
      const std::optional<std::vector<unsigned char>> binary = decode(*file, key);
      if (binary) {
        if (std::optional<cl::Program> program = program_from_binary(context, device, *binary, options)) {
          count(&ProgramCacheStats::hits);
          return *program;
        }
      }
      count(&ProgramCacheStats::bad_entries);
    }
  }
  cl::Program program(context, source);
  program.build({device.device}, options.c_str());
  count(&ProgramCacheStats::builds);
  if (!dir.empty()) {
    const std::vector<std::vector<unsigned char>> binaries = program.getInfo<CL_PROGRAM_BINARIES>();
    const bool ok = binaries.size() == 1 && !binaries[0].empty() && write_entry(entry, encode(key, binaries[0]));
    count(ok ? &ProgramCacheStats::writes : &ProgramCacheStats::write_failures);
  }
  return program;
}

}  // namespace hevdp::dp
