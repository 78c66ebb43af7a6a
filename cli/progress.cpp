#include "cli/progress.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <cstdio>

namespace hevdp::cli {

// A redrawn bar only makes sense on a terminal; logs get SolveCounter's lines.
ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled && isatty(fileno(stderr))),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  if (shown_) std::fputs("\n", stderr);
}

void ProgressBar::update(int done, int total) {
  if (!enabled_ || total <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const bool finished = done >= total;
  if (elapsed < 1.0 && !shown_) return;
  if (!finished && shown_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  shown_ = true;
  constexpr int kWidth = 30;
  const double fraction = static_cast<double>(done) / total;
  const int filled = static_cast<int>(fraction * kWidth);
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  fmt::print(stderr, "\r{} [{:<{}}] {:3.0f}%  stage {}/{}  {:.1f} s elapsed, {:.1f} s left ", label_,
             std::string(filled, '#'), kWidth, 100 * fraction, done, total, elapsed, eta);
  std::fflush(stderr);
}

SolveCounter::SolveCounter(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

void SolveCounter::finished(const std::string& what) {
  ++done_;
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (total_ > 0)
    fmt::print(stderr, "{}: {}/{} done ({}), {:.1f} s elapsed, about {:.1f} s left\n", label_, done_, total_, what,
               elapsed, elapsed / done_ * (total_ - done_));
  else
    fmt::print(stderr, "{}: {} done ({}), {:.1f} s elapsed\n", label_, done_, what, elapsed);
}

}  // namespace hevdp::cli
