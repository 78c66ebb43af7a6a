#include "cli/output_dir.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "model/errors.hpp"

namespace fs = std::filesystem;

namespace hevdp::cli {
namespace {

// The target as a path with a last component to stage beside ("out/", "." and
// ".." have none).
fs::path target_path(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.empty() || p.filename() == "." || p.filename() == "..") p = fs::absolute(p).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

}  // namespace

void check_output_location(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(fmt::format("{} '': give a folder name", option));
  const fs::path target = target_path(dir);
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(fmt::format("{} {}: exists and is not a folder", option, dir));
  fs::path existing = fs::exists(st) ? target : target.parent_path();
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec))
    throw InputError(fmt::format("{} {}: '{}' is not a folder", option, dir, existing.string()));
  const fs::path probe = existing / fmt::format(".hevdp-probe-{}", getpid());
  if (::mkdir(probe.c_str(), 0700) != 0)
    throw InputError(fmt::format("{} {}: cannot create a folder in '{}': {}", option, dir, existing.string(),
                                 std::strerror(errno)));
  ::rmdir(probe.c_str());
}

OutputDir::OutputDir(std::string dir) : dir_(std::move(dir)) {}

OutputDir::~OutputDir() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
}

void OutputDir::add(const std::string& file_name, const std::string& content) {
  files_.emplace_back(file_name, content);
}

void OutputDir::commit() {
  const fs::path target = target_path(dir_);
  std::error_code ec;
  fs::create_directories(target.parent_path().empty() ? "." : target.parent_path(), ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output folder '{}': {}", dir_, ec.message()));
  const fs::path staging = target.parent_path() / fmt::format(".{}.partial-{}", target.filename().string(), getpid());
  fs::remove_all(staging, ec);  // a leftover of an earlier process with our pid
  staging_ = staging.string();
  fs::create_directory(staging, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create '{}': {}", staging_, ec.message()));
  for (const auto& [name, content] : files_) {
    const fs::path path = staging / name;
    fs::create_directories(path.parent_path(), ec);
    std::ofstream out(path, std::ios::binary);
    out << content;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
  }
  if (!fs::exists(target, ec)) {
    fs::rename(staging, target, ec);  // the whole folder at once
    if (ec) throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", staging_, dir_, ec.message()));
    staging_.clear();
    return;
  }
  for (const auto& [name, content] : files_) {
    const fs::path to = target / name;
    fs::create_directories(to.parent_path(), ec);
    fs::rename(staging / name, to, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot rename into '{}': {}", to.string(), ec.message()));
  }
  fs::remove_all(staging, ec);
  staging_.clear();
}

const std::string& ResultFiles::at(const std::string& file_name) const {
  for (const auto& [name, content] : files)
    if (name == file_name) return content;
  throw std::out_of_range("no result file " + file_name);
}

void ResultFiles::write(const std::string& dir) const {
  OutputDir out(dir);
  for (const auto& [name, content] : files) out.add(name, content);
  out.commit();
}

}  // namespace hevdp::cli
