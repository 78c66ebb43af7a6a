#include "cli/console_listener.hpp"

#include <fmt/format.h>

#include "cli/error_words.hpp"
#include "host/input_error.hpp"

namespace hevdp::cli {

ConsoleListener::ConsoleListener(bool quiet, const app::ProcessGroup& group)
    : talk_(!quiet && group.is_root()),
      prefix_(group.size() > 1 ? fmt::format("rank {}: ", group.rank()) : std::string()) {}

void ConsoleListener::notice(const std::string& text, bool warning) {
  if (!warning && !talk_) return;
  end_progress_line();
  fmt::print(stderr, "hevdp: {}{}{}\n", prefix_, warning ? "warning: " : "", word_notice(text, cli_option_name));
}

void ConsoleListener::progress(const std::string& solve, int done, int total) {
  if (!talk_) return;
  if (!bar_ || solve != solve_) {
    bar_.reset();  // the one before ends first: its line is not left behind
    bar_ = std::make_unique<ProgressBar>(solve, true);
    solve_ = solve;
  }
  bar_->update(done, total);
  if (done == total) bar_.reset();
}

void ConsoleListener::solves_begin(const std::string& run, int total) {
  counters_[run] = std::make_unique<SolveCounter>(run, total, talk_);
}

void ConsoleListener::solve_finished(const std::string& run, const std::string& solve) {
  if (auto it = counters_.find(run); it != counters_.end()) it->second->finished(solve);
}

void ConsoleListener::solves_end(const std::string& run) { counters_.erase(run); }

}  // namespace hevdp::cli
