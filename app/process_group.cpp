#include "app/process_group.hpp"

#include <cstdlib>
#include <nlohmann/json.hpp>

namespace hevdp::app {
namespace {

class SingleProcess : public ProcessGroup {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> gather(const std::string& mine) override { return {mine}; }
  std::string broadcast(const std::string& from_root) override { return from_root; }
  [[noreturn]] void abort(int exit_code) override { std::exit(exit_code); }
};

}  // namespace

std::unique_ptr<ProcessGroup> single_process() { return std::make_unique<SingleProcess>(); }

std::vector<std::string> run_distributed(ProcessGroup& group, int n, const std::function<std::string(int)>& work) {
  nlohmann::json mine = nlohmann::json::array();
  for (int i = group.rank(); i < n; i += group.size()) mine.push_back(work(i));
  nlohmann::json all = nlohmann::json::array();
  if (group.is_root()) {
    const std::vector<std::string> parts = group.gather(mine.dump());
    std::vector<nlohmann::json> by_rank;
    for (const auto& p : parts) by_rank.push_back(nlohmann::json::parse(p));
    for (int i = 0; i < n; ++i) all.push_back(by_rank[i % group.size()][i / group.size()]);
  } else {
    group.gather(mine.dump());
  }
  const nlohmann::json result = nlohmann::json::parse(group.broadcast(all.dump()));
  return result.get<std::vector<std::string>>();
}

}  // namespace hevdp::app
