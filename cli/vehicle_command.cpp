// hevdp vehicle list | export: the built-in vehicles, and any vehicle written
// back as JSON with its maps as CSV.
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "cli/output_dir.hpp"
#include "model/builtin_vehicles.hpp"
#include "model/vehicle_io.hpp"

namespace hevdp::cli {

int cmd_vehicle_list() {
  for (const BuiltinVehicle& b : builtin_vehicles())
    fmt::print("{}{}: {}\n", b.name, &b == &default_builtin_vehicle() ? " (default)" : "", b.description);
  return 0;
}

int cmd_vehicle_export(const std::string& vehicle, const std::string& out_dir) {
  check_output_location(out_dir, "--out");
  export_vehicle(choose_vehicle(vehicle, "--vehicle"), vehicle.empty() ? "built-in vehicle" : vehicle, out_dir);
  return 0;
}

// vehicle.json and maps/*.csv as one folder, all or nothing, like every
// result folder (OutputDir).
void export_vehicle(const Vehicle& vehicle, const std::string& source, const std::string& out_dir) {
  validate_vehicle(vehicle, source);
  OutputDir out(out_dir);
  out.add("vehicle.json", vehicle_json_text(vehicle));
  for (const auto& [name, text] : vehicle_maps_csv_files(vehicle)) out.add("maps/" + name, text);
  out.commit();
}

}  // namespace hevdp::cli
