#include "cli/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace hevdp::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// stderr as the progress objects share it: the status line on a terminal (the
// run's part stays while solves come and go), the pace of log lines elsewhere.
struct Display {
  bool terminal = isatty(fileno(stderr)) != 0;
  std::string run_status;  // SolveCounter's part of the status line
  bool line_open = false;  // a status line without its newline is on screen
  Clock::time_point last_log = Clock::now();

  void draw(const std::string& text) {
    fmt::print(stderr, "\r\x1b[K{}", text);  // carriage return, erase the line, redraw
    std::fflush(stderr);
    line_open = true;
  }
  void end_line() {
    if (!line_open) return;
    std::fputs("\n", stderr);
    line_open = false;
  }
  // At most one plain line per kLogInterval, whoever prints it.
  bool log_due(Clock::time_point now) {
    if (now - last_log < kLogInterval) return false;
    last_log = now;
    return true;
  }
  void log(const std::string& text) { fmt::print(stderr, "hevdp: {}\n", text); }
};

Display& display() {
  static Display d;
  return d;
}

std::string time_left(double seconds) { return fmt::format("{:.1f} s left", seconds); }

}  // namespace

void end_progress_line() { display().end_line(); }

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), start_(Clock::now()), last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  // Under a run's status the next solve redraws the line; a lone solve's stays.
  if (shown_ && display().run_status.empty()) display().end_line();
}

void ProgressBar::update(int done, int total) {
  if (!enabled_ || total <= 0 || done <= 0) return;
  Display& d = display();
  const auto now = Clock::now();
  const double elapsed = seconds_between(start_, now);
  const double rate = elapsed > 0 ? done / elapsed : 0;  // stages per second
  const double left = rate > 0 ? (total - done) / rate : 0;
  const std::string counts = fmt::format("stage {}/{}, {:.0f} stages/s, {}", done, total, rate, time_left(left));
  if (!d.terminal) {
    if (d.log_due(now)) d.log(fmt::format("{}: backward pass {} ({:.0f} %)", label_, counts, 100.0 * done / total));
    return;
  }
  const bool finished = done >= total;
  if (!shown_ && elapsed < 1.0) return;
  if (shown_ && !finished && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  shown_ = true;
  constexpr int kWidth = 24;
  const int filled = static_cast<int>(static_cast<double>(done) / total * kWidth);
  d.draw(fmt::format("{}{} [{:<{}}] {}", d.run_status.empty() ? "" : d.run_status + " | ", label_,
                     std::string(filled, '#'), kWidth, counts));
}

SolveCounter::SolveCounter(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), start_(Clock::now()) {}

SolveCounter::~SolveCounter() {
  if (!enabled_) return;
  display().run_status.clear();
  display().end_line();
}

void SolveCounter::finished(const std::string& what) {
  ++done_;
  if (!enabled_) return;
  Display& d = display();
  const auto now = Clock::now();
  const double elapsed = seconds_between(start_, now);
  const std::string count = total_ > 0 ? fmt::format("{} {}/{} solves", label_, done_, total_)
                                       : fmt::format("{} {} solves", label_, done_);
  const std::string when = total_ > 0 ? fmt::format("{:.1f} s elapsed, about {}", elapsed,
                                                    time_left(elapsed / done_ * (total_ - done_)))
                                      : fmt::format("{:.1f} s elapsed", elapsed);
  if (!d.terminal) {
    if (d.log_due(now)) d.log(fmt::format("{}, {} (last: {})", count, when, what));
    return;
  }
  d.run_status = fmt::format("{}, {}", count, when);
  d.draw(fmt::format("{} (last: {})", d.run_status, what));
}

}  // namespace hevdp::cli
