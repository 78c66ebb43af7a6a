#include "host/atomic_write.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace hevdp {
namespace {

namespace fs = std::filesystem;

// Writes and flushes `content` to a new file at `path`; throws with the reason.
void write_whole(const fs::path& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
  std::size_t done = 0;
  int error = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (!error && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && !error) error = errno;
  if (error) throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), std::strerror(error)));
}

// Removes what a write created unless it was committed.
struct Scratch {
  fs::path path;
  ~Scratch() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

}  // namespace

fs::path folder_target(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.empty() || p.filename() == "." || p.filename() == "..") p = fs::absolute(p).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  Scratch tmp{target.parent_path() / fmt::format(".{}.tmp-{}", target.filename().string(), ::getpid())};
  write_whole(tmp.path, content);
  std::error_code ec;
  fs::rename(tmp.path, target, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot replace '{}': {}", path, ec.message()));
  tmp.path.clear();
}

void write_folder_atomically(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path target = folder_target(dir);
  std::error_code ec;
  fs::create_directories(target.parent_path().empty() ? "." : target.parent_path(), ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output folder '{}': {}", dir, ec.message()));
  const fs::path staging = target.parent_path() / fmt::format(".{}.partial-{}", target.filename().string(), getpid());
  fs::remove_all(staging, ec);  // a leftover of an earlier process with our pid
  Scratch scratch{staging};
  fs::create_directory(staging, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create '{}': {}", staging.string(), ec.message()));
  for (const auto& [name, content] : files) {
    const fs::path path = staging / name;
    fs::create_directories(path.parent_path(), ec);
    write_whole(path, content);
  }
  if (!fs::exists(target, ec)) {
    fs::rename(staging, target, ec);  // the whole folder at once
    if (ec) throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", staging.string(), dir, ec.message()));
    scratch.path.clear();
    return;
  }
  for (const auto& [name, content] : files) {
    const fs::path to = target / name;
    fs::create_directories(to.parent_path(), ec);
    fs::rename(staging / name, to, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot rename into '{}': {}", to.string(), ec.message()));
  }
}

}  // namespace hevdp
