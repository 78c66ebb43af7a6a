// The CLI's run listener: notices and warnings on stderr in the CLI's words
// (--soc-grid for {soc_grid}), the backward pass of the solve under way and
// the solves of a run on a progress line (cli/progress.hpp). -q keeps only
// the warnings; ranks other than the root show only their warnings, prefixed
// with the rank.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "app/process_group.hpp"
#include "app/run_listener.hpp"
#include "cli/progress.hpp"

namespace hevdp::cli {

class ConsoleListener : public app::RunListener {
 public:
  ConsoleListener(bool quiet, const app::ProcessGroup& group);
  void notice(const std::string& text, bool warning) override;
  bool wants_progress() const override { return talk_; }
  void progress(const std::string& solve, int done, int total) override;
  void solves_begin(const std::string& run, int total) override;
  void solve_finished(const std::string& run, const std::string& solve) override;
  void solves_end(const std::string& run) override;

 private:
  bool talk_;
  std::string prefix_;  // "rank N: " when there are several
  std::string solve_;   // the solve the bar shows
  std::unique_ptr<ProgressBar> bar_;
  std::map<std::string, std::unique_ptr<SolveCounter>> counters_;
};

}  // namespace hevdp::cli
