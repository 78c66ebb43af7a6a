#include "app/mission_cycles.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "host/input_error.hpp"
#include "model/cycles/builtin_cycles.hpp"

namespace hevdp::app {

void check_cycle_choice(const std::vector<std::string>& cycle, const std::optional<std::vector<Cycle>>& cycle_given,
                        const std::string& mission) {
  if (!cycle.empty() && !mission.empty())
    throw InputError({{"cycle", "mission"}, {}, 0}, "{cycle} and {mission}: one or the other, not both");
  if (cycle_given && (!cycle.empty() || !mission.empty()))
    throw InputError(about_field("cycle"), "{cycle}: cycles given as objects, with no names or files beside them");
}

Cycle load_cycles(const std::vector<std::string>& cycle, const std::optional<std::vector<Cycle>>& cycle_given,
                  const std::string& mission, RunListener& listener) {
  if (cycle_given) return join_mission(*cycle_given);
  if (cycle.empty()) {
    try {
      return builtin_mission(mission);
    } catch (const InputError& e) {
      throw InputError(about_field("mission"), "{mission} " + mission + ": " + e.text());
    }
  }
  std::vector<Cycle> parts;
  for (const auto& c : cycle) {
    if (is_builtin_cycle(c)) {
      parts.push_back(builtin_cycle(c));
    } else if (std::filesystem::exists(c)) {
      try {
        parts.push_back(load_cycle_csv(c));
      } catch (const InputError& e) {
        throw e.about_field_if_none("cycle");
      }
      const double offset = parts.back().phases.front().time_offset_s;
      if (offset != 0)
        listener.notice(fmt::format("{}: time starts at {:g} s; counted from there (file_time_offset_s in the mission)",
                                    c, offset),
                        false);
    } else {
      throw InputError({{"cycle", "cycle_list"}, {}, 0},
                       "{cycle} " + c + ": no such file, and no built-in cycle of that name ({cycle_list})");
    }
  }
  return join_mission(parts);
}

Cycle join_mission(const std::vector<Cycle>& parts) {
  std::string name;
  for (const Cycle& c : parts) name += (name.empty() ? "" : "+") + c.name;
  return concatenate(parts, name);
}

}  // namespace hevdp::app
