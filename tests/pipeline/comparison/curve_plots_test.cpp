// The simulated curves a case plots without measurements (its "plots"): compare_case takes them
// from the results as they are, with their abscissa at the same times, and a missing channel or
// abscissa gives that plot an error naming it while the case and the other plots go on.
#include "pipeline/comparison/compare_case.hpp"
#include "pipeline/validation/validate_case.hpp"

#include "tests/reports/report_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;

constexpr int plot_sample_count = 1001; // 0 to 1 s every ms

// A static test's results: the stroke out to 6 in and back, the force stiffer on loading.
Results stroke_and_force_results() {
  Results results;
  Channel force{"penetrator.force", "lb", "", "", {}};
  Channel stroke{"penetrator.stroke", "in", "", "", {}};
  for (int k = 0; k < plot_sample_count; ++k) {
    const double t = k * 1e-3;
    const double s = 6.0 * std::sin(std::numbers::pi * t);
    results.time.push_back(t);
    stroke.values.push_back(s);
    force.values.push_back(40.0 * s + 30.0 * std::sin(2.0 * std::numbers::pi * t));
  }
  results.channels = {force, stroke};
  return results;
}

CaseValidation plotted(const std::vector<PlotRequest>& requests, const Results& results) {
  LoadedCase loaded;
  loaded.plots = requests;
  CaseValidation validation;
  compare_with_measurements(loaded, results, validation);
  return validation;
}

TEST(CurvePlots, ComparingACaseFillsEachPlotFromTheResults) {
  const Results results = stroke_and_force_results();
  const CaseValidation validation =
      plotted({{"penetrator.force", "penetrator.stroke"}, {"penetrator.stroke", ""}}, results);
  ASSERT_EQ(validation.plots.size(), 2u);
  EXPECT_TRUE(validation.curves.empty()) << "plots are not comparisons";

  const CurvePlot& loop = validation.plots[0];
  ASSERT_EQ(loop.error, "");
  EXPECT_EQ(loop.channel, "penetrator.force");
  EXPECT_EQ(loop.unit, "lb");
  EXPECT_EQ(loop.against, "penetrator.stroke");
  EXPECT_EQ(loop.against_unit, "in");
  EXPECT_EQ(loop.curve.time, results.time);
  EXPECT_EQ(loop.curve.values, results.channels[0].values) << "unfiltered, as simulated";
  EXPECT_EQ(loop.abscissa.time, loop.curve.time) << "the abscissa at the curve's times";
  EXPECT_EQ(loop.abscissa.values, results.channels[1].values);

  const CurvePlot& over_time = validation.plots[1];
  ASSERT_EQ(over_time.error, "");
  EXPECT_EQ(over_time.unit, "in");
  EXPECT_TRUE(over_time.against.empty());
  EXPECT_TRUE(over_time.abscissa.time.empty()) << "against time: no abscissa channel";
  EXPECT_EQ(over_time.curve.values, results.channels[1].values);
}

TEST(CurvePlots, AMissingChannelOrAbscissaIsThatPlotsErrorNamingIt) {
  const CaseValidation validation = plotted({{"bag.pressure", "penetrator.stroke"},
                                             {"penetrator.force", "penetrator.displacement"},
                                             {"penetrator.force", "penetrator.stroke"}},
                                            stroke_and_force_results());
  ASSERT_EQ(validation.plots.size(), 3u);

  const CurvePlot& no_channel = validation.plots[0];
  EXPECT_NE(no_channel.error.find("no channel bag.pressure"), std::string::npos) << no_channel.error;
  EXPECT_EQ(no_channel.channel, "bag.pressure") << "the report still says what was to be plotted";
  EXPECT_EQ(no_channel.against, "penetrator.stroke");
  EXPECT_TRUE(no_channel.curve.time.empty());

  const CurvePlot& no_abscissa = validation.plots[1];
  EXPECT_NE(no_abscissa.error.find("no channel penetrator.displacement to plot penetrator.force against"),
            std::string::npos)
      << no_abscissa.error;
  EXPECT_TRUE(no_abscissa.curve.time.empty()) << "no half-made plot";
  EXPECT_TRUE(no_abscissa.abscissa.time.empty());

  EXPECT_EQ(validation.plots[2].error, "") << "the other plots go on";
  EXPECT_EQ(validation.plots[2].curve.time.size(), static_cast<std::size_t>(plot_sample_count));
}

TEST(CurvePlots, AStaticAirbagCasePlotsItsLoopsAgainstTheStroke) {
  report_test::ScratchDirectory scratch;
  const fs::path case_file = fs::path(CVS_SOURCE_DIR) / "cases/airbag_static/configuration_1_031psi.json";
  const CaseValidation validation = validate_case(case_file, scratch.path() / "results.h5");
  ASSERT_TRUE(validation.succeeded) << validation.error;
  ASSERT_EQ(validation.plots.size(), 4u);
  for (const CurvePlot& plot : validation.plots) {
    SCOPED_TRACE(plot.channel);
    ASSERT_EQ(plot.error, "");
    EXPECT_EQ(plot.against, "penetrator.stroke");
    ASSERT_EQ(plot.abscissa.values.size(), plot.curve.values.size());
    ASSERT_GT(plot.abscissa.values.size(), 10u);
    // The stroke goes out to 6 in and comes back: a loop, not a one-way sweep.
    const auto farthest = std::max_element(plot.abscissa.values.begin(), plot.abscissa.values.end());
    EXPECT_NEAR(*farthest, 6.0, 0.01);
    EXPECT_NEAR(plot.abscissa.values.front(), 0.0, 0.01);
    EXPECT_NEAR(plot.abscissa.values.back(), 0.0, 0.01);
    EXPECT_NE(farthest, plot.abscissa.values.end() - 1);
  }
}

} // namespace
} // namespace cvs
