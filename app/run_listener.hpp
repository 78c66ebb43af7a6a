// What a run tells its front end while it runs: notices and warnings, each
// solve's backward pass, and the solves of a run of many (a sweep's points, a
// tuning's trials). The application layer prints nothing itself: the CLI
// shows these on stderr (cli/console_listener.hpp), Python hands progress to
// its callback, a library user may ignore them all (the default listener).
#pragma once

#include <string>

#include "host/dp_stop.hpp"

namespace hevdp::app {

class RunListener {
 public:
  virtual ~RunListener() = default;
  // Its text names fields as {id} (word_notice in host/input_error.hpp).
  // Warnings concern the result (a final soc outside its window); the rest
  // says what runs (which backend, a vehicle's stored factors).
  virtual void notice(const std::string& text, bool warning) { (void)text, (void)warning; }
  // Whether progress() is worth calling: a solve runs no progress relay at
  // all when nobody listens.
  virtual bool wants_progress() const { return false; }
  // Stage `done` of `total` of the backward pass of `solve` (0 at its start).
  virtual void progress(const std::string& solve, int done, int total) { (void)solve, (void)done, (void)total; }
  // A run of many solves begins (`total` of them; 0 when not known) and ends.
  virtual void solves_begin(const std::string& run, int total) { (void)run, (void)total; }
  virtual void solve_finished(const std::string& run, const std::string& solve) { (void)run, (void)solve; }
  virtual void solves_end(const std::string& run) { (void)run; }
  // Once set, every solve of the run throws dp::Stopped within a stage or so; null: never.
  const dp::StopFlag* stop = nullptr;
};

// Brackets a run of many solves (solves_begin ... solves_end), also when it throws.
class SolveRun {
 public:
  SolveRun(RunListener& listener, std::string run, int total) : listener_(listener), run_(std::move(run)) {
    listener_.solves_begin(run_, total);
  }
  ~SolveRun() { listener_.solves_end(run_); }
  SolveRun(const SolveRun&) = delete;
  SolveRun& operator=(const SolveRun&) = delete;
  void finished(const std::string& solve) { listener_.solve_finished(run_, solve); }

 private:
  RunListener& listener_;
  std::string run_;
};

}  // namespace hevdp::app
