#include "app/summary_cache.hpp"

#include <fmt/format.h>

#include "app/report.hpp"

namespace hevdp::app {

P2Summary SummaryCache::get(const Penalties& p) {
  auto it = known_.find(key(p));
  if (it != known_.end()) return it->second;
  if (group_ && group_->size() > 1) {
    prefetch({p});  // one rank solves, the others hear the result
    return known_.at(key(p));
  }
  return known_.emplace(key(p), solve_(p)).first->second;
}

void SummaryCache::prefetch(const std::vector<Penalties>& points) {
  std::vector<Penalties> missing;
  for (const Penalties& p : points)
    if (!known_.count(key(p))) missing.push_back(p);
  if (missing.empty()) return;
  std::unique_ptr<ProcessGroup> alone;
  ProcessGroup* group = group_;
  if (!group) {
    alone = single_process();
    group = alone.get();
  }
  const std::vector<P2Summary> solved = run_distributed<P2Summary>(
      *group, static_cast<int>(missing.size()), [&](int i) { return solve_(missing[i]); }, encode_summary,
      decode_summary);
  for (size_t i = 0; i < missing.size(); ++i) known_.emplace(key(missing[i]), solved[i]);
}

SummaryCache::Solve tuning_solve(P2Solver& solver, RunListener& listener, SolveRun& counter) {
  return [&solver, &listener, &counter](const Penalties& p) {
    const std::string label = fmt::format("tune ({}, {}, {} g)", p.gear_g, p.start_g, p.reserve_g);
    const P2Summary s = run_one(solver, p, listener, label).summary;
    counter.finished(label);
    return s;
  };
}

}  // namespace hevdp::app
