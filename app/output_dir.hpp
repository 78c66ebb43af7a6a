// Writes a result folder completely or not at all, through the program's one
// writer (host/atomic_write.hpp): every file is written into a hidden staging
// folder beside the target first (`.NAME.partial-PID`), and only once all are
// written does the staging folder become the target (one rename, when the
// target does not exist yet) or its files are renamed into the existing
// target. A failed write removes the staging folder.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hevdp::app {

// Throws InputError about `field` (its id, as "out") when `dir` cannot become an output folder:
// empty, an existing file, below a file, or where no folder can be created
// (it tries one). Called before solving, so that a long run does not end on it.
void check_output_location(const std::string& dir, const std::string& field);

class OutputDir {
 public:
  explicit OutputDir(std::string dir);
  // `file_name` may contain '/' for a file in a subfolder.
  void add(const std::string& file_name, const std::string& content);
  void commit();

 private:
  std::string dir_;
  std::vector<std::pair<std::string, std::string>> files_;
};

// A result folder's files in memory, in writing order: what a command writes
// into --out, and what the Python module hands over (and saves).
struct ResultFiles {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  void add(const std::string& file_name, const std::string& content) { files.emplace_back(file_name, content); }
  const std::string& at(const std::string& file_name) const;  // throws std::out_of_range
  void write(const std::string& dir) const;                   // all or nothing (OutputDir)
};

}  // namespace hevdp::app
