// A comparison naming several measured tests (replicates): the case loader takes "measured" as
// an array, and the comparison rates the simulated curve against the tests' mean, with each
// test's own rating and the corridor of their spread beside it; closed forms of scaled copies.
#include "pipeline/comparison/compare_case.hpp"
#include "pipeline/metrics/curve_score.hpp"

#include "tests/pipeline/case/case_loader_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

namespace cvs {
namespace replicate_comparison_test {

namespace fs = std::filesystem;
using case_test::CaseLoaderTest;
using case_test::json;

constexpr double sample_interval = 1e-3; // s
constexpr int sample_count = 201;        // 0 to 0.2 s

// A chest deceleration pulse in g.
double pulse(double t) { return 40.0 * std::pow(std::sin(std::numbers::pi * t / 0.2), 2); }

Results chest_results() {
  Results results;
  results.case_name = "replicates";
  Channel chest{"chest.accel.x", "g", "", "", {}};
  for (int k = 0; k < sample_count; ++k) {
    results.time.push_back(k * sample_interval);
    chest.values.push_back(pulse(k * sample_interval));
  }
  results.channels = {chest};
  return results;
}

// A measured test: the pulse times `scale`, in m/s² (converted by the comparison).
fs::path write_test(const fs::path& directory, const std::string& name, double scale, const std::string& channel = "chest.accel.x") {
  const fs::path file = directory / (name + ".csv");
  std::ofstream out(file);
  out.precision(17);
  out << "time [s]," << channel << " [m/s^2]\n";
  for (int k = 0; k < sample_count; ++k) out << k * sample_interval << "," << scale * 9.80665 * pulse(k * sample_interval) << "\n";
  return file;
}

class ReplicateComparison : public CaseLoaderTest {
 protected:
  CurveComparison compared(const std::vector<fs::path>& tests) {
    CurveComparisonRequest request;
    request.channel = "chest.accel.x";
    request.measured = tests.front();
    request.replicate_tests = tests;
    request.measured_channel = "chest.accel.x";
    LoadedCase loaded;
    loaded.comparisons = {request};
    CaseValidation validation;
    compare_with_measurements(loaded, chest_results(), validation);
    return validation.curves.at(0);
  }
};

TEST_F(ReplicateComparison, RatesAgainstTheMeanWithEachTestAndTheSpreadClosedForm) {
  // Scales 0.9, 1.0, 1.2: mean 31/30 of the pulse, sample standard deviation √(7/300) of it.
  const CurveComparison comparison =
      compared({write_test(directory_, "a", 0.9), write_test(directory_, "b", 1.0), write_test(directory_, "c", 1.2)});
  ASSERT_TRUE(comparison.error.empty()) << comparison.error;
  ASSERT_EQ(comparison.replicates.size(), 3u);
  ASSERT_EQ(comparison.spread.size(), comparison.measured.time.size());
  ASSERT_EQ(comparison.simulated.time.size(), comparison.measured.time.size());
  // At the tests' own samples (every 10th of the 10 kHz base), where no interpolation blurs the pulse.
  for (std::size_t k = 0; k < comparison.measured.time.size(); k += 70) {
    const double t = comparison.measured.time[k];
    ASSERT_NEAR(t / sample_interval, std::round(t / sample_interval), 1e-6);
    EXPECT_NEAR(comparison.measured.values[k], 31.0 / 30.0 * pulse(t), 1e-9) << t;
    EXPECT_NEAR(comparison.spread[k], std::sqrt(7.0 / 300.0) * pulse(t), 1e-9) << t;
    EXPECT_NEAR(comparison.replicates[2].measured.values[k], 1.2 * pulse(t), 1e-9) << t;
  }
  // The headline rating is against the mean; the unit test alone (scale 1) rates 1.
  const CurveScore against_mean = score_curves(comparison.measured, comparison.simulated, 1e-4);
  EXPECT_DOUBLE_EQ(comparison.score.iso18571.overall, against_mean.iso18571.overall);
  EXPECT_NEAR(comparison.replicates[1].score.iso18571.overall, 1.0, 1e-9);
  EXPECT_LT(comparison.replicates[2].score.iso18571.overall, comparison.replicates[1].score.iso18571.overall);
  // The spread widens the corridor: at least ISO's own Z against the mean.
  EXPECT_GE(comparison.spread_corridor_rating, comparison.score.iso18571.corridor);
  EXPECT_NE(comparison.measured_source.find("mean of 3 replicate tests"), std::string::npos) << comparison.measured_source;
  EXPECT_NE(comparison.replicates[0].source.find("a.csv"), std::string::npos);
}

TEST_F(ReplicateComparison, ATestWithoutTheChannelNamesItsFile) {
  const CurveComparison comparison = compared({write_test(directory_, "a", 0.9), write_test(directory_, "odd", 1.0, "chest.accel.z")});
  EXPECT_NE(comparison.error.find("odd.csv: no channel chest.accel.x"), std::string::npos) << comparison.error;
}

TEST_F(ReplicateComparison, LoaderTakesAnArrayOfTestsAndRejectsOneAlone) {
  write_test(directory_, "a", 0.9);
  write_test(directory_, "b", 1.1);
  json text = json::parse(case_test::pendulum_case);
  text["comparisons"] = json::parse(R"([{"channel": "chest.accel.x", "measured": ["a.csv", "b.csv"]}])");
  const LoadedCase loaded = load_case(write("case.json", text));
  ASSERT_EQ(loaded.comparisons.size(), 1u);
  ASSERT_EQ(loaded.comparisons[0].replicate_tests.size(), 2u);
  EXPECT_EQ(loaded.comparisons[0].measured, loaded.comparisons[0].replicate_tests[0]);
  EXPECT_EQ(loaded.comparisons[0].replicate_tests[1].filename(), "b.csv");

  text["comparisons"][0]["measured"] = json::array({"a.csv"});
  EXPECT_EQ(error_of(write("case.json", text)),
            file_prefix() + "/comparisons/0/measured: expected one measured file or folder, or an array of two or more replicate tests");
  text["comparisons"][0]["measured"] = json::array({"a.csv", "missing.csv"});
  EXPECT_NE(error_of(write("case.json", text)).find("/comparisons/0/measured/1: no such file or folder"), std::string::npos);
}

TEST_F(ReplicateComparison, ScalarAgainstReplicateTestsIsTheirMeanWithTheirSpreadTable41) {
  // Table 4-1's tests 18 and 19: maximum rearward flexion −25 and −31.5 deg; mean −28.25, s = 6.5/√2.
  const fs::path table = fs::path(CVS_SOURCE_DIR) / "measured/report/table_4_1_pin_spine_free_fall.json";
  Results results = chest_results();
  results.scalars.push_back({"max_rearward_flexion", -0.5, "rad", ""});
  ScalarComparisonRequest request;
  request.scalar = "max_rearward_flexion";
  request.measured = table;
  request.measured_scalar = "test_18.max_rearward_flexion";
  request.replicate_scalars = {"test_18.max_rearward_flexion", "test_19.max_rearward_flexion"};
  LoadedCase loaded;
  loaded.scalar_comparisons = {request};
  CaseValidation validation;
  compare_with_measurements(loaded, results, validation);
  const ScalarComparison& scalar = validation.scalars.at(0);
  ASSERT_TRUE(scalar.error.empty()) << scalar.error;
  constexpr double degree = std::numbers::pi / 180.0;
  ASSERT_EQ(scalar.replicate_values.size(), 2u);
  EXPECT_NEAR(scalar.replicate_values[1], -31.5 * degree, 1e-12);
  EXPECT_NEAR(scalar.measured, -28.25 * degree, 1e-12);
  EXPECT_NEAR(scalar.uncertainty, 6.5 / std::sqrt(2.0) * degree, 1e-12);
  EXPECT_NEAR(scalar.relative_error, (-0.5 + 28.25 * degree) / (28.25 * degree), 1e-12);
  EXPECT_NE(scalar.measured_source.find("the mean of test_18.max_rearward_flexion, test_19.max_rearward_flexion"), std::string::npos);

  // The loader: an array of names, two or more.
  json text = json::parse(case_test::pendulum_case);
  text["scalar_comparisons"] = json::array({{{"scalar", "x"}, {"measured", table.string()},
                                             {"measured_scalar", json::array({"test_18.time_to_impact", "test_19.time_to_impact"})}}});
  const LoadedCase case_with_replicates = load_case(write("case.json", text));
  EXPECT_EQ(case_with_replicates.scalar_comparisons.at(0).replicate_scalars.size(), 2u);
  text["scalar_comparisons"][0]["measured_scalar"] = json::array({"test_18.time_to_impact"});
  EXPECT_EQ(error_of(write("case.json", text)),
            file_prefix() + "/scalar_comparisons/0/measured_scalar: expected one measured scalar's name, or an array of two or more replicate tests' names");
}

} // namespace replicate_comparison_test
} // namespace cvs
