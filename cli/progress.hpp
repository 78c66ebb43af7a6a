// Progress on stderr. On a terminal: one status line, redrawn in place, with
// the run as a whole (a sweep's or a tuning's solves) and the backward pass of
// the solve under way (stages done, stages per second, time left). Anywhere
// else (a log file, a pipe): a plain line every kLogInterval at most, so logs
// stay short. -q (enabled = false) prints nothing.
#pragma once

#include <chrono>
#include <string>

namespace hevdp::cli {

constexpr std::chrono::seconds kLogInterval{5};

// One solve's backward pass; on a terminal it shows once the solve has taken a second.
class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  bool enabled() const { return enabled_; }
  void update(int done, int total);

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// A run of many solves (sweep points, tuning solves): solves done, time spent
// and, when the total is known, the time left.
class SolveCounter {
 public:
  SolveCounter(std::string label, int total, bool enabled);  // total <= 0: unknown
  ~SolveCounter();
  SolveCounter(const SolveCounter&) = delete;
  SolveCounter& operator=(const SolveCounter&) = delete;
  void finished(const std::string& what);

 private:
  std::string label_;
  int total_;
  bool enabled_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// Ends a status line left on the terminal, so that a message printed next
// starts on a line of its own.
void end_progress_line();

}  // namespace hevdp::cli
