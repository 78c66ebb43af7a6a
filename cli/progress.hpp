// A progress bar on stderr that appears only once a run has taken a second.
#pragma once

#include <chrono>
#include <string>

namespace hevdp::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  void update(int done, int total);

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// Overall progress of a run of many solves (sweep points, tuning solves): one
// line per finished solve with the time spent and, when the total is known,
// the time left.
class SolveCounter {
 public:
  SolveCounter(std::string label, int total, bool enabled);  // total <= 0: unknown
  void finished(const std::string& what);

 private:
  std::string label_;
  int total_;
  bool enabled_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hevdp::cli
