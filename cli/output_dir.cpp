#include "cli/output_dir.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace hevdp::cli {

OutputDir::OutputDir(std::string dir) : dir_(std::move(dir)) {}

OutputDir::~OutputDir() {
  std::error_code ec;
  for (const auto& path : staged_) fs::remove(path, ec);
}

void OutputDir::add(const std::string& file_name, const std::string& content) { files_.emplace_back(file_name, content); }

void OutputDir::commit() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output folder '{}': {}", dir_, ec.message()));
  for (const auto& [name, content] : files_) {
    const std::string tmp = (fs::path(dir_) / ("." + name + ".tmp")).string();
    staged_.push_back(tmp);
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", tmp));
  }
  for (size_t i = 0; i < files_.size(); ++i) {
    fs::rename(staged_[i], fs::path(dir_) / files_[i].first, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot rename '{}': {}", staged_[i], ec.message()));
  }
  staged_.clear();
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
