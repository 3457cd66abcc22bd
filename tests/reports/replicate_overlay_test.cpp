// The overlay of a comparison against replicate tests: the spread band and each test drawn under
// the mean, the key and rating line saying so; nothing added for a single test.
#include "reports/replicate_overlay.hpp"

#include "pipeline/comparison/curve_residual.hpp"
#include "pipeline/metrics/curve_score.hpp"
#include "reports/gnuplot_plot.hpp"
#include "tests/reports/report_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace cvs {
namespace replicate_overlay_test {

using namespace report_test;

// Two tests at 0.9 and 1.1 of a pulse, their mean the pulse, and a simulated curve 5 % high.
CurveComparison replicate_comparison() {
  CurveComparison c;
  c.channel = "chest.accel.x";
  c.unit = "g";
  c.measured = half_sine_pulse(0.01, 0.1, 40.0, 0.12);
  c.simulated = half_sine_pulse(0.01, 0.1, 42.0, 0.12);
  for (const double scale : {0.9, 1.1}) {
    ReplicateCurve replicate;
    replicate.source = "test_" + std::to_string(scale);
    replicate.measured = c.measured;
    for (double& value : replicate.measured.values) value *= scale;
    replicate.score = score_curves(replicate.measured, c.simulated);
    c.replicates.push_back(replicate);
  }
  for (double value : c.measured.values) c.spread.push_back(0.1 * std::abs(value) * std::sqrt(2.0));
  c.spread_corridor_rating = 0.987;
  add_residual_and_corridors(c);
  c.score = score_curves(c.measured, c.simulated);
  return c;
}

TEST(ReplicateOverlay, AppendsTheBandAndEachTestAsDataSetsAndClauses) {
  const CurveComparison c = replicate_comparison();
  std::string data;
  std::vector<std::string> clauses;
  EXPECT_EQ(append_replicate_layers(c, 3, data, clauses), 3);
  ASSERT_EQ(clauses.size(), 3u);
  EXPECT_NE(clauses[0].find("data index 3 using 1:2:3 with filledcurves"), std::string::npos) << clauses[0];
  EXPECT_NE(clauses[0].find("mean \u00b1 s of 2 tests"), std::string::npos);
  EXPECT_NE(clauses[2].find("data index 5"), std::string::npos);
  // Three data sets, each ended by two blank lines.
  std::size_t ends = 0;
  for (std::size_t at = data.find("\n\n\n"); at != std::string::npos; at = data.find("\n\n\n", at + 3)) ++ends;
  EXPECT_EQ(ends, 3u);
  EXPECT_EQ(replicate_rating_line(c).rfind("against the mean; corridor widened by the spread 0.987; each test R = ", 0), 0u)
      << replicate_rating_line(c);
}

TEST(ReplicateOverlay, ASingleTestAddsNothing) {
  CurveComparison c = replicate_comparison();
  c.replicates.clear();
  std::string data;
  std::vector<std::string> clauses;
  EXPECT_EQ(append_replicate_layers(c, 3, data, clauses), 0);
  EXPECT_TRUE(data.empty());
  EXPECT_TRUE(replicate_rating_line(c).empty());
  EXPECT_EQ(measured_title(c), "'measured'");
}

TEST(ReplicateOverlay, TheOverlayDrawsTheBandEachTestAndTheirRatings) {
  ScratchDirectory scratch;
  plot_overlay_svg(replicate_comparison(), scratch.path() / "x.svg");
  const std::string text = read_all(scratch.path() / "x.svg");
  EXPECT_NE(text.find("mean \u00b1 s of 2 tests"), std::string::npos);
  EXPECT_NE(text.find("<title>each test</title>"), std::string::npos);
  EXPECT_NE(text.find("measured (mean)"), std::string::npos);
  EXPECT_NE(text.find("corridor widened by the spread 0.987"), std::string::npos);
  EXPECT_NE(text.find("inner corridor"), std::string::npos) << "ISO's corridors stay about the mean";
}

} // namespace replicate_overlay_test
} // namespace cvs
