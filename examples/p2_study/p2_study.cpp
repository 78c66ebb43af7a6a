// The paper's four strategies (fuel-optimal, then one driveability penalty
// each) for a vehicle loaded from JSON on a mission of cycles driven back to
// back, with the study's default factors (those stored for the built-in
// vehicle it is, else the default built-in's), on one P2Solver.
//   p2_study VEHICLE.json CYCLE.csv... [--soc-grid LO:STEP:HI]
#include <hevdp/p2.hpp>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s VEHICLE.json CYCLE.csv... [--soc-grid LO:STEP:HI]\n", argv[0]);
    return 2;
  }
  try {
    const hevdp::Vehicle vehicle = hevdp::load_vehicle_json(argv[1]);
    hevdp::P2Options options;  // the CLI's grids and soc window unless told otherwise
    std::vector<hevdp::Cycle> parts;
    for (int i = 2; i < argc; ++i) {
      if (std::strcmp(argv[i], "--soc-grid") == 0 && i + 1 < argc)
        options.soc_grid = hevdp::dp::parse_range(argv[++i], "--soc-grid");
      else
        parts.push_back(hevdp::load_cycle_csv(argv[i]));
    }
    const hevdp::Cycle mission = hevdp::concatenate(parts, "mission");

    hevdp::SolveSettings settings;
    settings.backend.kind = hevdp::dp::Backend::cpu;
    hevdp::P2Solver solver(vehicle, mission, options, settings);
    std::printf("%s on %s: %.0f s, %.2f km\n", vehicle.name.c_str(), mission.name.c_str(), mission.duration_s(),
                mission.distance_m() / 1000);
    std::printf("%-24s %10s %8s %10s %10s %8s\n", "strategy", "l/100km", "soc end", "shifts/min", "starts/min",
                "reserve");
    const hevdp::BuiltinVehicle* builtin = hevdp::builtin_matching(vehicle);
    const hevdp::StudyFactors factors =
        hevdp::stored_study_factors(builtin ? builtin->name : hevdp::default_builtin_vehicle().name);
    for (const hevdp::Strategy& s : hevdp::paper_strategies(factors)) {
      const hevdp::P2Summary r = solver.solve(s.penalties, s.name).summary;
      if (!r.feasible) throw std::runtime_error(s.name + ": no feasible strategy on this grid");
      std::printf("%-24s %10.3f %8.4f %10.3f %10.3f %8.3f\n", s.name.c_str(), r.fuel_l_per_100km, r.soc_final,
                  r.gear_shifts_per_min, r.engine_starts_per_min, r.torque_reserve_mean);
    }
  } catch (const hevdp::InputError& e) {
    std::fprintf(stderr, "p2_study: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "p2_study: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
