// The application layer's requests (app/requests.hpp): each bad field is
// refused by the request's own check, for every front end, as an InputError
// about that field's id; and a result's tables cross between MPI ranks (JSON)
// and into their CSV text with every double's bits, NaN included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "app/p2_setup.hpp"
#include "app/run_requests.hpp"
#include "app/table.hpp"
#include "cli/error_words.hpp"

namespace hevdp::app {
namespace {

// The field ids of the InputError that `check` throws for `request` (empty: none thrown).
std::vector<std::string> refused_fields(const P2Request& request) {
  try {
    check_p2_request(request);
  } catch (const InputError& e) {
    return e.fields();
  }
  return {};
}

TEST(AppRequest, EachBadFieldIsRefusedNamingItsId) {
  EXPECT_TRUE(refused_fields(P2Request{}).empty());  // the defaults are a valid request
  const std::vector<std::pair<std::string, std::function<void(P2Request&)>>> cases = {
      {"soc_init", [](P2Request& r) { r.soc_init = NAN; }},
      {"soc_init", [](P2Request& r) { r.soc_init = 1.5; }},
      {"soc_final_min", [](P2Request& r) { r.soc_final_min = -0.1; }},
      {"soc_final_max", [](P2Request& r) { r.soc_final_max = INFINITY; }},
      {"final_soc_penalty", [](P2Request& r) { r.final_soc_penalty = -1; }},
      {"memory_limit_mib", [](P2Request& r) { r.memory_limit_mib = 0.5; }},
      {"soc_grid", [](P2Request& r) { r.soc_grid = {0.8, 0.001, 0.4}; }},
      {"alpha_grid", [](P2Request& r) { r.alpha_grid = {0, 0, 2}; }},
      {"cycle", [](P2Request& r) { r.cycle = {"udds"}, r.mission = "artemis"; }},
      {"work_group_size", [](P2Request& r) { r.backend.opencl.local_size = -2; }},
      {"work_item_lanes", [](P2Request& r) { r.backend.opencl.lanes = 3; }},
  };
  for (const auto& [field, spoil] : cases) {
    P2Request r;
    spoil(r);
    const std::vector<std::string> fields = refused_fields(r);
    ASSERT_FALSE(fields.empty()) << field << " was accepted";
    EXPECT_EQ(fields.front(), field);
  }
}

TEST(AppRequest, TheCliWordsARequestsErrorAsItsFlag) {
  P2Request r;
  r.soc_init = 2;
  try {
    check_p2_request(r);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "soc_init: '2' is not a number within [0, 1]");
    EXPECT_EQ(cli::cli_message(e), "--soc-init: '2' is not a number within [0, 1]");
  }
}

TEST(AppRequest, PenaltiesAreCheckedForSolveAndSweep) {
  SolveRequest solve;
  solve.penalties.start_g = -1;
  RunListener silent;
  auto group = single_process();
  try {
    app::solve(solve, silent, *group);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.fields().front(), "start_penalty") << e.what();
  }
  SweepRequest sweep;
  sweep.reserve_penalty = {0, NAN};
  try {
    app::sweep(sweep, silent, *group);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.fields().front(), "reserve_penalty") << e.what();
  }
}

Table sample_table() {
  Table t;
  Column& x = t.add("x", Column::Kind::real);
  x.reals = {0.1, -0.0, 1e-310, NAN, 1.0 / 3.0};  // a subnormal, a signed zero and NaN cross too
  Column& n = t.add("n", Column::Kind::integer);
  n.integers = {1, -2, 3, 4, 1LL << 40};
  Column& s = t.add("mode", Column::Kind::text);
  s.texts = {"a", "b", "", "c", "d"};
  return t;
}

TEST(AppTable, JsonRoundTripKeepsEveryBit) {
  const Table t = sample_table();
  const Table back = table_from_json(nlohmann::ordered_json::parse(table_json(t).dump()));
  ASSERT_EQ(back.columns.size(), 3u);
  const std::vector<double>& a = t.at("x").reals;
  const std::vector<double>& b = back.at("x").reals;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(back.at("n").integers, t.at("n").integers);
  EXPECT_EQ(back.at("mode").texts, t.at("mode").texts);
}

TEST(AppTable, CsvHoldsEachDoublesShortestText) {
  // Written out by hand: the header, then each row; NaN empty only when asked.
  const Table t = sample_table();
  EXPECT_EQ(table_csv(t), "x,n,mode\n0.1,1,a\n-0,-2,b\n1e-310,3,\nnan,4,c\n0.3333333333333333,1099511627776,d\n");
  EXPECT_EQ(table_csv(t, true).substr(0, 36), "x,n,mode\n0.1,1,a\n-0,-2,b\n1e-310,3,\n,");
}

}  // namespace
}  // namespace hevdp::app
