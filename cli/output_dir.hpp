// Writes a result folder completely or not at all: every file goes to a
// temporary sibling first and is renamed into place only once all are written.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hevdp::cli {

class OutputDir {
 public:
  explicit OutputDir(std::string dir);
  OutputDir(OutputDir&&) = default;
  ~OutputDir();  // removes staged files that were never committed
  void add(const std::string& file_name, const std::string& content);
  void commit();  // creates the folder, writes every file, renames them into place

 private:
  std::string dir_;
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> staged_;
};

// A result folder's files in memory, in writing order: what a command writes
// into --out, and what the Python module hands over (and saves).
struct ResultFiles {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  void add(const std::string& file_name, const std::string& content) { files.emplace_back(file_name, content); }
  const std::string& at(const std::string& file_name) const;  // throws std::out_of_range
  void write(const std::string& dir) const;                   // all or nothing (OutputDir)
};

}  // namespace hevdp::cli
