// The paper's study on the paper's mission at the default grid: the
// fuel-optimal run is charge-sustaining with a plausible consumption, and each
// penalty strategy of `hevdp study` meets its target at a fuel cost.
#include <gtest/gtest.h>

#include <filesystem>

#include "model/default_vehicle.hpp"
#include "model/p2_solve.hpp"
#include "test_support.hpp"
#include "model/p2_study.hpp"

namespace hevdp {
namespace {

using testing::cpu_backend;

Cycle artemis_mission() {
  const std::string dir = std::string(HEVDP_SHARED_DATA) + "/cycles/";
  // No skip: a missing data folder is a failure (load_cycle_csv throws).
  return concatenate({load_cycle_csv(dir + "artemis_urban.csv"), load_cycle_csv(dir + "artemis_rural_road.csv"),
                      load_cycle_csv(dir + "artemis_motorway_130.csv")},
                     "artemis");
}

TEST(ArtemisStudy, StrategiesMeetThePaperTargets) {
  const Cycle mission = artemis_mission();
  ASSERT_EQ(mission.n_intervals(), 3143);
  const Vehicle vehicle = default_vehicle();
  std::vector<P2Summary> s;
  for (const Strategy& strategy : paper_strategies(StudyFactors{})) {
    P2Options o;  // the default grid
    o.penalties = strategy.penalties;
    s.push_back(solve_p2(vehicle, mission, o, cpu_backend(), strategy.name).summary);
    ASSERT_TRUE(s.back().feasible) << strategy.name;
    EXPECT_GE(s.back().soc_final, o.soc_init) << strategy.name;
  }
  // a) A 1300 kg car with a 0.9 l engine uses about 6-7 l/100km on this
  // mission without hybridisation; a full hybrid under DP saves 15-35 %
  // (the paper: 4.58). Outside 3.8-6.0 l/100km the model is wrong.
  EXPECT_GT(s[0].fuel_l_per_100km, 3.8);
  EXPECT_LT(s[0].fuel_l_per_100km, 6.0);
  EXPECT_GT(s[0].gear_shifts_per_min, 1.0);    // unconstrained DP shifts often
  EXPECT_GT(s[0].engine_starts_per_min, 0.67);  // and starts the engine often
  // b), c), d): the paper's targets, each at a fuel cost.
  EXPECT_LT(s[1].gear_shifts_per_min, 1.0);
  EXPECT_LT(s[2].engine_starts_per_min, 0.67);
  EXPECT_GE(s[3].torque_reserve_mean, 0.65);
  EXPECT_GT(s[3].torque_reserve_mean, s[0].torque_reserve_mean);
  for (int i = 1; i < 4; ++i) EXPECT_GT(s[i].fuel_g, s[0].fuel_g) << s[i].name;
}

}  // namespace
}  // namespace hevdp
