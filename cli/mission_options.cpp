#include "cli/mission_options.hpp"

#include "cli/option_checks.hpp"
#include "host/input_error.hpp"
#include "model/vehicles/builtin_vehicles.hpp"

namespace hevdp::cli {
namespace {

dp::UniformRange parse_grid(const std::string& text, const std::string& field) {
  try {
    return dp::parse_range(text, "{" + field + "}");
  } catch (const InputError& e) {
    throw InputError(about_field(field), e.text());
  }
}

}  // namespace

CLI::Option* add_grid_option(CLI::App* cmd, const std::string& name, dp::UniformRange& range, const std::string& field,
                             const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          name, [&range, field](const std::string& text) { range = parse_grid(text, field); }, help)
      ->default_str(range.to_string());
}

CLI::Option* add_grid_option(CLI::App* cmd, const std::string& name, std::optional<dp::UniformRange>& range,
                             const std::string& field, const std::string& help) {
  return cmd->add_option_function<std::string>(
      name, [&range, field](const std::string& text) { range = parse_grid(text, field); }, help);
}

void add_vehicle_option(CLI::App* cmd, std::string& vehicle) {
  cmd->add_option("--vehicle", vehicle,
                  "Built-in vehicle (`hevdp vehicle list`) or vehicle JSON file (default: " +
                      default_builtin_vehicle().name + ")");
}

void add_cycle_options(CLI::App* cmd, app::P2Request& r) {
  auto* cycle = cmd->add_option("--cycle", r.cycle,
                                "Built-in cycle name (`hevdp cycle list`) or CSV file (time_s,speed_kmh); repeat to "
                                "drive several back to back (default: --mission artemis; --model shev: the data's "
                                "WLTP class 3)");
  cmd->add_option("--mission", r.mission,
                  "Built-in mission or cycle by name (`hevdp cycle list`; default: artemis, the paper's)")
      ->excludes(cycle);
}

void add_backend_options(CLI::App* cmd, dp::BackendChoice& backend) {
  cmd->add_option_function<std::string>(
         "--backend", [&backend](const std::string& name) { backend.kind = dp::parse_backend(name); },
         "auto (OpenCL if usable, else CPU), opencl, cpu or reference")
      ->default_str(dp::backend_name(backend.kind));
  cmd->add_option("--device", backend.device, "OpenCL device number from `hevdp devices` (default: first with fp64)")
      ->check(device_number());
  cmd->add_option("--work-group-size", backend.opencl.local_size,
                  "OpenCL work-group size (0: the runtime's choice; default: 64 on GPUs, 2 on CPU devices)")
      ->check(CLI::NonNegativeNumber);  // the request's -1 (its default) has no spelling here
  cmd->add_option("--work-item-lanes", backend.opencl.lanes,
                  "soc states per OpenCL work item, 1 or 8 (vector types; default: 1 on GPUs, 8 on CPU devices)");
  cmd->add_option("--opencl-cache", backend.opencl.program_cache,
                  "Built OpenCL programs: off, or the folder to keep them in (default: $HEVDP_OPENCL_CACHE_DIR, "
                  "else $XDG_CACHE_HOME/hevdp/opencl or ~/.cache/hevdp/opencl; HEVDP_OPENCL_CACHE=off: none)")
      ->check(CLI::NonexistentPath | CLI::ExistingDirectory | CLI::IsMember({"off"}));
}

void add_output_options(CLI::App* cmd, Output& output) {
  cmd->add_flag("-q,--quiet", output.quiet, "No progress display, tables or backend notice (warnings still print)");
  cmd->add_option("--out", output.out, "Output folder")->required();
}

void add_mission_options(CLI::App* cmd, app::P2Request& r, Output& output) {
  add_vehicle_option(cmd, r.vehicle);
  add_cycle_options(cmd, r);
  add_grid_option(cmd, "--soc-grid", r.soc_grid, "soc_grid", "State-of-charge grid LO:STEP:HI");
  add_grid_option(cmd, "--alpha-grid", r.alpha_grid, "alpha_grid", "Torque-split grid LO:STEP:HI (alpha = T_eng / T_d)");
  cmd->add_option("--soc-init", r.soc_init, "Initial state of charge")->capture_default_str();
  cmd->add_option("--soc-final-min", r.soc_final_min, "Lowest final soc (default: --soc-init, charge-sustaining)");
  cmd->add_option("--soc-final-max", r.soc_final_max, "Highest final soc (default: top of --soc-grid)");
  cmd->add_option("--initial-gear", r.initial_gear, "Gear engaged before the first step")->capture_default_str();
  cmd->add_option("--final-soc-penalty", r.final_soc_penalty,
                  "Make the final soc window a terminal cost of G grams per unit soc outside it (default: a "
                  "constraint, through the level-set method)");
  cmd->add_flag("!--no-brake-blending", r.brake_blending,
                "Braking regenerates all the e-machine can (default: alpha in [0, 1] is the friction brakes' share)");
  cmd->add_flag("--clip-infeasible", r.clip_infeasible,
                "Drive steps that need more than the powertrain can deliver at its limit (default: refuse the "
                "mission, naming them)");
  cmd->add_option("--memory-limit-mib", r.memory_limit_mib, "Memory the solve may use (default: what is available)");
  cmd->add_flag("--stored-policy", r.stored_policy,
                "Forward pass with the stored policy of the nearest grid state instead of re-evaluating controls");
  cmd->add_option("--export-dp", r.export_dp,
                  "Also write the grids, stage inputs, cost-to-go, violation and policy of every stage as HDF5 "
                  "(docs/export.md); study: FILE_<strategy>, sweep: FILE_point<i>; not for tune");
  add_backend_options(cmd, r.backend);
  add_output_options(cmd, output);
}

}  // namespace hevdp::cli
