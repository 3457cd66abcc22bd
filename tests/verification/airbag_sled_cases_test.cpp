// The air-bag sled of the report's Section 5.2 (cases/airbag_sled/): the checks that can be made
// without the lost curves (../shared note, G.4). The 150 ms run completes with the bag full near
// 66 ms (the report: "about 66 milliseconds"); CVS-IV's 1980 bag, which did not count the
// occupant's penetration while deploying, steps by more than 1 psi within 2 ms of full inflation
// (the report's 0 to 1.3 psi in 2 ms), ATB V.3's rises gradually; the head's HIC is above the
// 1109 measured, as CVS-IV's 2120 was; the knees lift the pelvis off the rigid seat (the report's
// least accurate channel); and liner voids, the report's explanation, soften the step.
#include "core/effects/effect_library.hpp"
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/run/case_scalars.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/result_channels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace cvs {
namespace {

constexpr double psi = 6894.757293168; // Pa

// A channel at the first output at or after `time`.
double channel_at(const Results& results, const std::string& name, double time) {
  const auto at = std::lower_bound(results.time.begin(), results.time.end(), time - 1e-9);
  return test::channel(results, name)[static_cast<std::size_t>(at - results.time.begin())];
}

const LoadedCase& airbag_sled_case() {
  static const LoadedCase loaded = load_case(test::committed_case_file("airbag_sled/run_preinflated_bag"));
  return loaded;
}

Model airbag_sled() { return airbag_sled_case().model; }

// A run with the case's scalars (its HIC among them).
Results run_with_scalars(const Model& model) {
  Results results = simulate(model);
  compute_scalars(airbag_sled_case().scalars, results);
  return results;
}

class AirbagSled : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { baseline = new Results(run_with_scalars(airbag_sled())); }
  static void TearDownTestSuite() { delete baseline; }
  static Results* baseline;
};
Results* AirbagSled::baseline = nullptr;

TEST_F(AirbagSled, RunReaches150MsWithTheBagFullNear66MsAsTheReports) {
  EXPECT_NEAR(baseline->time.back(), 0.15, 1e-9);
  EXPECT_TRUE(baseline->solver.stopped_early.empty()) << baseline->solver.stopped_early;
  const double full = test::scalar(*baseline, "bag.time_full");
  EXPECT_GT(full, 0.064);
  EXPECT_LT(full, 0.067);
  EXPECT_EQ(channel_at(*baseline, "bag.pressure", full - 1e-3), 0.0) << "no pressure while deploying";
}

TEST_F(AirbagSled, PressureStepsByMoreThanOnePsiWithinTwoMsOfFullAsTheReports1980BagDid) {
  const double full = test::scalar(*baseline, "bag.time_full");
  const double step = channel_at(*baseline, "bag.pressure", full + 0.002) * psi;
  EXPECT_GT(step, 1.0 * psi);
  // ATB V.3 counts the occupant's penetration while deploying: full sooner, and no step.
  Model atb = airbag_sled();
  atb.airbags[0].accommodate_penetration_during_deployment = true;
  const Results gradual = simulate(atb);
  const double atb_full = test::scalar(gradual, "bag.time_full");
  EXPECT_LT(atb_full, full);
  const double atb_rise = channel_at(gradual, "bag.pressure", atb_full + 0.002) * psi;
  RecordProperty("step_psi", std::to_string(step / psi));
  RecordProperty("atb_rise_psi", std::to_string(atb_rise / psi));
  EXPECT_LT(atb_rise, 0.25 * step);
}

TEST_F(AirbagSled, HeadInjuryCriterionIsAboveTheMeasured1109AsCvsIVsWas) {
  // Report: 2120 predicted, 1109 measured (ratio 1.91).
  const double hic = test::scalar(*baseline, "head.hic");
  RecordProperty("hic", std::to_string(hic));
  EXPECT_GT(hic, 1109.0);
  EXPECT_GE(hic, test::scalar(*baseline, "head.hic36"));
}

TEST_F(AirbagSled, KneesLiftThePelvisOffTheSeatAndBothPanelsCarryLoadsOfOneMagnitude) {
  // The report's failures: the seat's normal load falls to zero after the knees meet the bolster
  // (the pelvis lifted off the seat); the windshield's and the dash's loads nearly equal.
  const double knee_contact = test::scalar(*baseline, "knee_bolster_left_knee.time_of_first_contact");
  ASSERT_GT(knee_contact, 0.0);
  const std::vector<double>& seat = test::channel(*baseline, "seat.force.normal");
  bool lifted = false;
  for (std::size_t k = 0; k < baseline->time.size(); ++k)
    if (baseline->time[k] > knee_contact && seat[k] == 0.0) lifted = true;
  EXPECT_TRUE(lifted);
  const auto peak = [&](const std::string& name) {
    const std::vector<double>& values = test::channel(*baseline, name);
    return *std::max_element(values.begin(), values.end());
  };
  const double windshield = peak("bag.panel_windshield.force.normal"), dash = peak("bag.panel_dash.force.normal");
  EXPECT_GT(windshield, 0.0);
  EXPECT_GT(dash, 0.5 * windshield);
  EXPECT_LT(dash, 2.0 * windshield);
}

TEST_F(AirbagSled, LinerVoidsSoftenTheStepAtFullInflation) {
  // The report's explanation (L2590): voids between liner and bag delayed and smoothed the rise.
  Model voids = airbag_sled();
  enable_effect(voids, {"bag_liner_voids", "bag", test::effect_parameters({0.05})});
  const Results softened = run_with_scalars(voids);
  const double full = test::scalar(*baseline, "bag.time_full");
  EXPECT_NEAR(test::scalar(softened, "bag.time_full"), full, 1e-6) << "the voids do not change the inflation";
  const double step = channel_at(*baseline, "bag.pressure", full + 0.002);
  const double soft = channel_at(softened, "bag.pressure", full + 0.002);
  RecordProperty("hic_with_voids", std::to_string(test::scalar(softened, "head.hic")));
  EXPECT_LT(soft, 0.7 * step);
}

} // namespace
} // namespace cvs
