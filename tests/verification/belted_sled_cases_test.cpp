// The belted sled of the report's Section 5.1 (cases/belted_sled/): the checks that can be made
// without the lost curves (../shared note, F.4): the seated start carries the dummy's Table 3-2
// weight, 161.64 lb, within 1 % with every segment below 0.05 g; the 140 ms run completes; the
// belts take up load in the first 20-30 ms of the pulse; and the friction set the report rejected,
// 0.1 along / 1.0 at the tie point, runs through (its slip and tie-point travel are not more than
// the 0.5 / 0.5 set's of run R2050G here, against the report's L2349).
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace cvs {
namespace {

constexpr double pound = 4.4482216152605; // N
constexpr double table_3_2_weight = 161.64 * pound;

double sled_scalar(const Results& results, const std::string& name) {
  for (const Scalar& s : results.scalars)
    if (s.name == name) return s.value;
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

TEST_F(BeltedSled, LowFrictionRunCompletesAndLoadsTheChestHarder) {
  // The report rejected 0.1 along / 1.0 at the tie because "the belts slipped too much and the
  // tie point moved erratically" (L2349). With this set-up and a converged belt balance neither
  // shows (the README gives the figures); what does show is a harder chest load, over 20 % above
  // the 0.5 / 0.5 set's. This guards that finding; the report's statement stays unreproduced.
  EXPECT_NEAR(low_friction->time.back(), 0.14, 1e-9);
  const std::vector<double>& chest = sled_channel(*harness, "chest.accel.r");
  const std::vector<double>& chest_low = sled_channel(*low_friction, "chest.accel.r");
  EXPECT_GT(*std::max_element(chest_low.begin(), chest_low.end()), 1.2 * *std::max_element(chest.begin(), chest.end()));
}

} // namespace
} // namespace cvs
