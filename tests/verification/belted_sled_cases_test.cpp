// The belted sled of the report's Section 5.1 (cases/belted_sled/): the checks that can be made
// without the lost curves (../shared note, F.4): the seated start carries the dummy's Table 3-2
// weight, 161.64 lb, within 1 % with every segment below 0.05 g; the 140 ms run completes; the
// belts take up load in the first 20-30 ms of the pulse; the friction set the report rejected,
// 0.1 along / 1.0 across the belt at every point and the tie point, slips more and moves the tie
// point further than the 0.5 / 0.5 set of run R2050G (L2349); and the standard two-point belt of
// run R2049K stops where its fixed point leaves the tangent points.
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace cvs {
namespace {

constexpr double pound = 4.4482216152605; // N
constexpr double table_3_2_weight = 161.64 * pound;

double sled_scalar(const Results& results, const std::string& name) {
  if (const Scalar* scalar = results.find_scalar(name)) return scalar->value;
  ADD_FAILURE() << "no scalar " << name;
  return 0.0;
}

const std::vector<double>& sled_channel(const Results& results, const std::string& name) {
  const Channel* found = results.find_channel(name);
  if (!found) throw std::runtime_error("no channel " + name);
  return found->values;
}

class BeltedSled : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    harness = new Results(simulate(load_case(test::committed_case_file("belted_sled/run2049_harness")).model));
    low_friction = new Results(simulate(load_case(test::committed_case_file("belted_sled/run2049_low_friction")).model));
  }
  static void TearDownTestSuite() {
    delete harness;
    delete low_friction;
  }
  static Results* harness;
  static Results* low_friction;
};
Results* BeltedSled::harness = nullptr;
Results* BeltedSled::low_friction = nullptr;

TEST_F(BeltedSled, SeatedStartCarriesTheTable32WeightWithinOnePercentBelowFiveHundredthsOfG) {
  EXPECT_NEAR(sled_scalar(*harness, "seating.weight"), table_3_2_weight, 1e-4 * table_3_2_weight);
  EXPECT_NEAR(sled_scalar(*harness, "seating.vertical_force"), table_3_2_weight, 0.01 * table_3_2_weight);
  EXPECT_LT(sled_scalar(*harness, "seating.largest_acceleration"), 0.05 * 9.80665);
}

TEST_F(BeltedSled, RunReaches140MsAndTheBeltsTakeLoadInTheFirst20To30Ms) {
  ASSERT_FALSE(harness->time.empty());
  EXPECT_NEAR(harness->time.back(), 0.14, 1e-9);
  // First time any anchor carries 100 lb.
  double onset = -1.0;
  for (const std::string belt : {"lap_left", "lap_right", "shoulder"}) {
    const std::vector<double>& force = sled_channel(*harness, "belt." + belt + ".force");
    for (std::size_t i = 0; i < force.size(); ++i)
      if (force[i] > 100.0 * pound) {
        onset = onset < 0.0 ? harness->time[i] : std::min(onset, harness->time[i]);
        break;
      }
  }
  EXPECT_GT(onset, 0.015);
  EXPECT_LT(onset, 0.035);
}

TEST_F(BeltedSled, ReportsRejectedFrictionSlipsMoreAndMovesTheTiePointFurtherThanR2050G) {
  // L2349: with 0.1 along / 1.0 across the belt, the tie point too, the runs gave "excessive
  // slippage of the belt and erratic behavior of the tie point"; R2050G's 0.5 along everywhere and
  // 0.5 at the tie point was "very satisfactory". Slip: webbing slid through the body points, summed
  // over the three belts; the tie point's travel: the path its latch plate slides on the pelvis.
  ASSERT_NEAR(low_friction->time.back(), 0.14, 1e-9);
  double slip = 0.0, slip_low = 0.0;
  for (const std::string belt : {"lap_left", "lap_right", "shoulder"}) {
    slip += sled_channel(*harness, "belt." + belt + ".slip_travel").back();
    slip_low += sled_channel(*low_friction, "belt." + belt + ".slip_travel").back();
  }
  EXPECT_GT(slip_low, 1.2 * slip);
  EXPECT_GT(sled_channel(*low_friction, "latch_plate.travel").back(),
            1.2 * sled_channel(*harness, "latch_plate.travel").back());
  // (The report says nothing of the chest. A harder chest load, 37.5 against 24.3 g, came with
  // balances stopped short of their equilibrium; converged, the two sets load it alike.)
}

TEST_F(BeltedSled, LowerFrictionAlongTheBeltAloneSlipsMoreAndMovesTheTiePointFurther) {
  // Which of the two changes does it: R2050G's case with only the body points' friction along the
  // belt lowered to 0.1 (the tie point keeps 0.5) slips more through the points, and its latch
  // plate travels further.
  Model model = load_case(test::committed_case_file("belted_sled/run2049_harness")).model;
  for (HarnessBelt& belt : model.harnesses[0].belts)
    for (BeltPoint& point : belt.points) point.friction_along = 0.1;
  const Results slippery = simulate(model);
  ASSERT_NEAR(slippery.time.back(), 0.14, 1e-9);
  double slip = 0.0, slip_slippery = 0.0;
  for (const std::string belt : {"lap_left", "lap_right", "shoulder"}) {
    slip += sled_channel(*harness, "belt." + belt + ".slip_travel").back();
    slip_slippery += sled_channel(slippery, "belt." + belt + ".slip_travel").back();
  }
  EXPECT_GT(slip_slippery, 1.2 * slip);
  EXPECT_GT(sled_channel(slippery, "latch_plate.travel").back(), sled_channel(*harness, "latch_plate.travel").back());
}

// A set-up that once ended in NaN: the buckle held in the vehicle beside the hip (both belts
// anchored there, as a rigid stalk holds it), the lap belt's points kept on the pelvis (ATB
// KEEP). Its lap belt bottoms out its limiter and is stretched past the webbing function's end,
// where the force is held; slip then drained one stretch's webbing to nothing (strain 5257 at
// 107 ms, then 0/0). Every stretch now keeps 1e-6 m of webbing, and a point never comes back onto
// a neighbour: the run completes and every channel stays finite.
TEST(BeltedSledBuckleInTheVehicle, LapBeltPastItsWebbingEndStaysFinite) {
  const auto file = test::committed_case_file("belted_sled/run2049_harness");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json json = nlohmann::json::parse(text.str());
  nlohmann::json& harness = json["harnesses"][0];
  harness.erase("tie_points");
  const nlohmann::json buckle = {{"anchor", "vehicle"}, {"position", {3.0, -7.5, 1.5}}};
  nlohmann::json lap, shoulder;
  for (const auto& belt : harness["belts"]) {
    if (belt["name"] == "lap_right") lap = belt;
    if (belt["name"] == "shoulder") shoulder = belt;
  }
  lap["name"] = "lap";
  lap["to"] = buckle;
  lap["points"].push_back({{"segment", "LT"}, {"ellipsoid", "E1"}, {"position", {3.0, -5.5, 2.5}}});
  for (auto& point : lap["points"]) point["keep"] = true;
  shoulder["to"] = buckle;
  harness["belts"] = nlohmann::json::array({lap, shoulder});
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& output : json["outputs"])
    if (output.value("kind", "") != "tie_point" && output.value("kind", "") != "belt") outputs.push_back(output);
  outputs.push_back({{"name", "belt.lap"}, {"kind", "belt"}, {"belt", "lap"}});
  outputs.push_back({{"name", "belt.shoulder"}, {"kind", "belt"}, {"belt", "shoulder"}});
  json["outputs"] = outputs;
  const Results results = simulate(load_case(file, json.dump()).model);
  ASSERT_NEAR(results.time.back(), 0.14, 1e-9);
  EXPECT_GT(*std::max_element(sled_channel(results, "belt.lap.strain").begin(), sled_channel(results, "belt.lap.strain").end()), 1.0);
  for (const Channel& channel : results.channels)
    for (double value : channel.values) ASSERT_TRUE(std::isfinite(value)) << channel.name;
}

TEST(BeltedSledStandardBelt, RunStopsWhereAFixedPointLeavesTheTangentPointsAndKeepsItsResults) {
  // The report's R2049K: the standard belt "was not designed to model a three-point belt" and the
  // runs failed on "the location of the fixed point falling outside of the tangent points" (L2343).
  const Results results = simulate(load_case(test::committed_case_file("belted_sled/run2049_standard_belt")).model);
  const std::string& stop = results.solver.stopped_early;
  ASSERT_FALSE(stop.empty()) << "the run went through its 200 ms";
  EXPECT_EQ(stop.rfind("standard belt ", 0), 0u) << stop;
  EXPECT_NE(stop.find("outside the tangent points"), std::string::npos) << stop;
  EXPECT_NE(std::find(results.messages.begin(), results.messages.end(), stop), results.messages.end());
  // Stopped inside the pulse's aftermath with the belts loaded; every channel kept up to then.
  ASSERT_FALSE(results.time.empty());
  EXPECT_GT(results.time.back(), 0.05);
  EXPECT_LT(results.time.back(), 0.2);
  for (const Channel& channel : results.channels) EXPECT_EQ(channel.values.size(), results.time.size()) << channel.name;
  const std::vector<double>& lap = sled_channel(results, "belt.lap.force");
  EXPECT_GT(*std::max_element(lap.begin(), lap.end()), 500.0 * pound);
}

} // namespace
} // namespace cvs
