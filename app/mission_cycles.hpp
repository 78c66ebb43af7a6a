// Which cycle a run drives, for every model: cycle objects (Python), built-in
// cycles' names and CSV files driven back to back, or a built-in mission.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/run_listener.hpp"
#include "model/cycles/cycle.hpp"

namespace hevdp::app {

// The fields {cycle} and {mission}: one or the other; cycle objects with no
// names or files beside them. InputError naming them.
void check_cycle_choice(const std::vector<std::string>& cycle, const std::optional<std::vector<Cycle>>& cycle_given,
                        const std::string& mission);
// The cycles given (objects, or names and files back to back), else the
// built-in mission `mission`; InputError naming {cycle} or {mission}. A name
// wins over a file of the same name in the working folder (./NAME reads the file).
Cycle load_cycles(const std::vector<std::string>& cycle, const std::optional<std::vector<Cycle>>& cycle_given,
                  const std::string& mission, RunListener& listener);
// Cycles driven back to back, named by their names joined with '+'.
Cycle join_mission(const std::vector<Cycle>& parts);

}  // namespace hevdp::app
