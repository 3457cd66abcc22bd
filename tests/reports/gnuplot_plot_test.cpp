#include "reports/gnuplot_plot.hpp"

#include "pipeline/comparison/curve_residual.hpp"
#include "pipeline/metrics/curve_score.hpp"
#include "tests/reports/report_test_support.hpp"
#include "reports/text_escape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>
#include <sstream>

namespace cvs {
namespace {

using namespace report_test;
namespace fs = std::filesystem;

CurveComparison comparison(const std::string& channel) {
  CurveComparison c;
  c.channel = channel;
  c.unit = "N";
  c.cfc = 180;
  c.measured = half_sine_pulse(0.01, 0.1, 1000.0, 0.12);
  c.simulated = half_sine_pulse(0.013, 0.1, 1100.0, 0.12);
  add_residual_and_corridors(c);
  c.score = score_curves(c.measured, c.simulated);
  return c;
}

bool is_svg(const std::string& text) {
  return (text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) && text.find("<svg") != std::string::npos &&
         text.find("</svg>") != std::string::npos;
}

// The points of the line drawn for the curve titled `title` (its key sample left out), in SVG
// pixels, in the order gnuplot drew them: every path of that curve's group in the curve's colour.
std::vector<std::pair<double, double>> drawn_points(const std::string& svg, const std::string& title) {
  const std::size_t group = svg.find("<title>" + title + "</title>");
  if (group == std::string::npos) return {};
  const std::size_t next_group = svg.find("<g id=\"gnuplot_plot", group);
  const std::string body = svg.substr(group, next_group == std::string::npos ? std::string::npos : next_group - group);
  // Scanned by hand: std::regex recurses once per character of a long path's d='...' and
  // overflows the stack under AddressSanitizer.
  std::vector<std::pair<double, double>> points;
  std::string colour;
  bool key_sample = true;
  const std::string path_start = "<path stroke='";
  for (std::size_t at = body.find(path_start); at != std::string::npos; at = body.find(path_start, at + 1)) {
    const std::size_t colour_start = at + path_start.size();
    const std::size_t colour_end = body.find('\'', colour_start);
    const std::size_t d_start = body.find("d='", colour_end);
    if (colour_end == std::string::npos || d_start == std::string::npos) break;
    const std::string stroke = body.substr(colour_start, colour_end - colour_start);
    // Only blanks may stand between the stroke and d.
    if (body.find_first_not_of(" \t\n", colour_end + 1) != d_start) continue;
    const std::size_t d_end = body.find('\'', d_start + 3);
    if (d_end == std::string::npos) break;
    if (colour.empty()) colour = stroke;
    if (stroke != colour) continue;
    std::istringstream d(body.substr(d_start + 3, d_end - d_start - 3));
    for (std::string word; d >> word;) {
      const char command = word.front();
      if (command != 'M' && command != 'L') continue;
      const std::size_t comma = word.find(',');
      if (comma == std::string::npos) continue;
      if (key_sample && command == 'M' && !points.empty()) key_sample = false, points.clear(); // the key's, first
      points.emplace_back(std::stod(word.substr(1, comma - 1)), std::stod(word.substr(comma + 1)));
    }
  }
  return points;
}

std::vector<std::string> directory_names(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  return names;
}

// Whether `points` go out to their largest abscissa in the middle of the curve and come back to
// where they started, as a loading and unloading loop does.
void expect_out_and_back(const std::vector<std::pair<double, double>>& points) {
  ASSERT_GT(points.size(), 500u);
  std::size_t farthest = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (points[k].first > points[farthest].first) farthest = k;
  EXPECT_GT(farthest, points.size() / 4);
  EXPECT_LT(farthest, 3 * points.size() / 4);
  const double width = points[farthest].first - points.front().first;
  EXPECT_GT(width, 400.0) << "the loop spans the panel";
  EXPECT_NEAR(points.back().first, points.front().first, 0.02 * width) << "and comes back";
  EXPECT_GT(std::abs(points[points.size() / 4].second - points[3 * points.size() / 4].second), 5.0)
      << "loading and unloading differ at the same stroke";
}

TEST(GnuplotPlot, OverlayIsASelfContainedSvgWithTheTitleEscaped) {
  ScratchDirectory scratch;
  const fs::path directory = scratch.path() / "it's a \"dir\" $HOME `x`"; // quoting must survive this
  fs::create_directories(directory);
  const fs::path svg = directory / "overlay.svg";
  plot_overlay_svg(comparison("a_b & <c>.force"), svg);

  const std::string text = read_all(svg);
  EXPECT_TRUE(is_svg(text));
  EXPECT_NE(text.find("a_b &amp; &lt;c>.force [N], CFC 180"), std::string::npos) << "title printed literally";
  EXPECT_NE(text.find("ISO/TS 18571 R = "), std::string::npos);
  EXPECT_NE(text.find("time (ms)"), std::string::npos);
  EXPECT_NE(text.find("simulated \u2212 measured (N)"), std::string::npos) << "residual panel";
  EXPECT_EQ(text.find("<script"), std::string::npos);
  EXPECT_EQ(directory_names(directory), std::vector<std::string>{"overlay.svg"}) << "no temporary file is left";
}

TEST(GnuplotPlot, OverTimeTheOverlayKeepsItsCorridorsAndItsSize) {
  ScratchDirectory scratch;
  plot_overlay_svg(comparison("honeycomb.force"), scratch.path() / "x.svg");
  const std::string text = read_all(scratch.path() / "x.svg");
  EXPECT_NE(text.find("width=\"900\" height=\"600\""), std::string::npos);
  EXPECT_NE(text.find("inner corridor"), std::string::npos);
  EXPECT_NE(text.find("outer corridor"), std::string::npos);
  EXPECT_NE(text.find("honeycomb.force (N)"), std::string::npos) << "the value axis";
  EXPECT_EQ(text.find("plotted against"), std::string::npos);
  EXPECT_EQ(overlay_svg_height(comparison("x")), 600);
}

TEST(GnuplotPlot, OverlayAgainstAChannelPlotsBothCurvesAgainstIt) {
  ScratchDirectory scratch;
  const CurveComparison loop = force_against_stroke();
  plot_overlay_svg(loop, scratch.path() / "loop.svg");
  const std::string text = read_all(scratch.path() / "loop.svg");
  EXPECT_TRUE(is_svg(text));
  EXPECT_NE(text.find("width=\"900\" height=\"800\""), std::string::npos);
  EXPECT_EQ(overlay_svg_height(loop), 800);
  EXPECT_NE(text.find("penetrator.stroke (in)"), std::string::npos) << "the abscissa's label";
  EXPECT_NE(text.find("plotted against penetrator.stroke; rated over time"), std::string::npos);
  EXPECT_NE(text.find("ISO/TS 18571 R = "), std::string::npos) << "the rating, over time, still shown";
  EXPECT_NE(text.find("time (ms)"), std::string::npos) << "the panels over time";
  EXPECT_NE(text.find("simulated \u2212 measured (lb)"), std::string::npos) << "the residual panel";
  EXPECT_EQ(text.find("inner corridor"), std::string::npos) << "corridors are defined over time";

  // Both curves drawn against the stroke as loops: out to the largest stroke and back, in time
  // order (a curve sorted by its abscissa would only go one way).
  for (const std::string title : {"measured", "simulated"}) {
    SCOPED_TRACE(title);
    expect_out_and_back(drawn_points(text, title));
  }

}

TEST(GnuplotPlot, OverlayAgainstTheSimulatedAbscissaSaysSo) {
  ScratchDirectory scratch;
  CurveComparison loop = force_against_stroke();
  loop.measured_against_simulated = true;
  loop.measured_against = loop.simulated_against;
  plot_overlay_svg(loop, scratch.path() / "loop.svg");
  const std::string text = read_all(scratch.path() / "loop.svg");
  EXPECT_NE(text.find("measured, against the simulated penetrator.stroke"), std::string::npos);
  EXPECT_GT(drawn_points(text, "measured, against the simulated penetrator.stroke").size(), 500u);
}

TEST(GnuplotPlot, OverlayAgainstAChannelWithoutAbscissaSamplesStillDrawsTime) {
  ScratchDirectory scratch;
  CurveComparison loop = force_against_stroke();
  for (Signal* abscissa : {&loop.measured_against, &loop.simulated_against})
    for (double& value : abscissa->values) value = std::nan("");
  plot_overlay_svg(loop, scratch.path() / "loop.svg");
  const std::string text = read_all(scratch.path() / "loop.svg");
  EXPECT_NE(text.find("no abscissa sample to plot"), std::string::npos);
  EXPECT_NE(text.find("time (ms)"), std::string::npos);
}

TEST(GnuplotPlot, PairedPointsKeepTheTimeOrder) {
  const Signal stroke{{0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 3.0, 6.0, 3.0, 0.0}};
  const Signal force{{0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 150.0, 300.0, 100.0, std::nan("")}};
  const std::vector<gnuplot::Point> points = gnuplot::paired_points(stroke, force);
  const std::vector<gnuplot::Point> expected{{0.0, 0.0}, {3.0, 150.0}, {6.0, 300.0}, {3.0, 100.0}};
  EXPECT_EQ(points, expected) << "loading, then unloading; the missing sample left out";
}

TEST(GnuplotPlot, SimulatedCurveAgainstAChannelIsOneLabelledLoop) {
  ScratchDirectory scratch;
  const CurvePlot plot = force_against_stroke_plot();
  plot_curve_svg(plot, scratch.path() / "curve.svg");
  const std::string text = read_all(scratch.path() / "curve.svg");
  EXPECT_TRUE(is_svg(text));
  EXPECT_NE(text.find("width=\"900\" height=\"600\""), std::string::npos);
  EXPECT_NE(text.find("penetrator.force (lb) against penetrator.stroke (in), simulated (no measured curve)"),
            std::string::npos)
      << "the title";
  EXPECT_NE(text.find(">penetrator.stroke (in)<"), std::string::npos) << "the abscissa's label";
  EXPECT_NE(text.find(">penetrator.force (lb)<"), std::string::npos) << "the value's label";
  EXPECT_EQ(text.find("measured<"), std::string::npos) << "no measured curve";
  EXPECT_EQ(text.find("corridor"), std::string::npos);
  EXPECT_EQ(text.find("time (ms)"), std::string::npos) << "not against time";
  EXPECT_EQ(text.find("<script"), std::string::npos);
  expect_out_and_back(drawn_points(text, "simulated"));
  EXPECT_EQ(directory_names(scratch.path()), std::vector<std::string>{"curve.svg"}) << "no temporary file is left";
}

TEST(GnuplotPlot, SimulatedCurveWithoutAbscissaIsAgainstTimeInMilliseconds) {
  ScratchDirectory scratch;
  CurvePlot plot = force_against_stroke_plot();
  plot.against.clear();
  plot.against_unit.clear();
  plot.abscissa = {};
  plot_curve_svg(plot, scratch.path() / "curve.svg");
  const std::string text = read_all(scratch.path() / "curve.svg");
  EXPECT_NE(text.find("penetrator.force (lb) against time (ms), simulated (no measured curve)"), std::string::npos);
  EXPECT_EQ(curve_plot_title(plot), "penetrator.force (lb) against time (ms), simulated (no measured curve)");
  // Over time the curve only goes forward, 0 to 1000 ms.
  const auto points = drawn_points(text, "simulated");
  ASSERT_GT(points.size(), 500u);
  for (std::size_t k = 1; k < points.size(); ++k) ASSERT_GE(points[k].first, points[k - 1].first) << k;
}

TEST(GnuplotPlot, SimulatedCurveWithoutAFiniteSampleIsRejected) {
  ScratchDirectory scratch;
  CurvePlot plot = force_against_stroke_plot();
  for (double& value : plot.abscissa.values) value = std::nan("");
  EXPECT_THROW(plot_curve_svg(plot, scratch.path() / "curve.svg"), std::invalid_argument) << "no abscissa sample";
  EXPECT_THROW(plot_curve_svg(CurvePlot{}, scratch.path() / "curve.svg"), std::invalid_argument) << "no sample";
  EXPECT_FALSE(fs::exists(scratch.path() / "curve.svg"));
}

TEST(GnuplotPlot, OverlayOfAFailedComparisonSaysNotRated) {
  ScratchDirectory scratch;
  CurveComparison c = comparison("x");
  c.error = "the curves do not overlap";
  c.simulated = {};
  add_residual_and_corridors(c);
  plot_overlay_svg(c, scratch.path() / "x.svg");
  const std::string text = read_all(scratch.path() / "x.svg");
  EXPECT_TRUE(is_svg(text));
  EXPECT_NE(text.find("not rated: the curves do not overlap"), std::string::npos);
  EXPECT_EQ(text.find("residual"), std::string::npos) << "no residual without a simulated curve";
}

TEST(GnuplotPlot, OverlayWithoutSamplesIsRejected) {
  ScratchDirectory scratch;
  CurveComparison c;
  c.channel = "empty";
  c.measured.time = {0.0, 1.0};
  c.measured.values = {std::nan(""), std::nan("")};
  EXPECT_THROW(plot_overlay_svg(c, scratch.path() / "x.svg"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(scratch.path() / "x.svg"));
}

TEST(GnuplotPlot, TrendShowsEveryVersion) {
  ScratchDirectory scratch;
  const std::vector<HistoryPoint> history = {{"v0.1_alpha", "2024-05-01T10:00:00Z", 0.61},
                                             {"v0.2", "2024-05-02T10:00:00Z", std::nan("")},
                                             {"v0.3-2-gabc \"dirty\"", "2024-05-03T10:00:00Z", 0.95}};
  plot_trend_svg(history, "case/honeycomb.force", scratch.path() / "trend.svg");
  const std::string text = read_all(scratch.path() / "trend.svg");
  EXPECT_TRUE(is_svg(text));
  EXPECT_NE(text.find("case/honeycomb.force"), std::string::npos);
  EXPECT_NE(text.find("v0.1_alpha"), std::string::npos) << "versions printed literally";
  EXPECT_NE(text.find("2024-05-03"), std::string::npos);
  EXPECT_NE(text.find("excellent"), std::string::npos);
}

TEST(GnuplotPlot, TrendWithoutARatingIsRejected) {
  ScratchDirectory scratch;
  EXPECT_THROW(plot_trend_svg({}, "t", scratch.path() / "t.svg"), std::invalid_argument);
  EXPECT_THROW(plot_trend_svg({{"v1", "", std::nan("")}}, "t", scratch.path() / "t.svg"), std::invalid_argument);
}

TEST(GnuplotPlot, GnuplotFailureGivesItsExitStatusAndScript) {
  ScratchDirectory scratch;
  // The output directory does not exist: gnuplot cannot open its output and exits with 1.
  try {
    plot_overlay_svg(comparison("x"), scratch.path() / "missing" / "x.svg");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("exit status 1"), std::string::npos) << message;
    std::smatch match;
    ASSERT_TRUE(std::regex_search(message, match, std::regex("script (/[^ ]*plot\\.gp)"))) << message;
    const fs::path script = match[1].str();
    EXPECT_TRUE(fs::exists(script)) << "the script is kept for inspection";
    EXPECT_TRUE(fs::exists(script.parent_path() / "data.dat"));
    fs::remove_all(script.parent_path());
  }
}

// A batch draws the same SVGs in one gnuplot run as drawing each alone does, byte for byte but
// for the stroke colour gnuplot's SVG driver carries from the previous plot into the first, empty
// group after the definitions (drawn in no colour, so not seen).
TEST(GnuplotPlot, ABatchDrawsEachPlotAsDrawingItAloneDoes) {
  ScratchDirectory scratch;
  fs::create_directories(scratch.path() / "alone");
  fs::create_directories(scratch.path() / "batch");
  const std::vector<std::string> channels = {"a", "b", "c"};
  for (const std::string& channel : channels) plot_overlay_svg(comparison(channel), scratch.path() / "alone" / (channel + ".svg"));
  {
    gnuplot::SvgBatch batch;
    for (const std::string& channel : channels) plot_overlay_svg(comparison(channel), scratch.path() / "batch" / (channel + ".svg"));
    EXPECT_TRUE(directory_names(scratch.path() / "batch").empty()) << "queued, not drawn, until finish";
    EXPECT_TRUE(batch.finish().empty());
  }
  const std::regex carried("(</defs>\n<g fill=\"none\" color=\"#FFFFFF\" stroke=\")[^\"]*\"");
  const auto normalised = [&](const std::string& svg) { return std::regex_replace(svg, carried, "$1carried\"",
                                                                                 std::regex_constants::format_first_only); };
  for (const std::string& channel : channels) {
    const std::string alone = read_all(scratch.path() / "alone" / (channel + ".svg"));
    EXPECT_TRUE(is_svg(alone));
    EXPECT_NE(normalised(alone), alone) << "the carried colour is where the comparison expects it";
    EXPECT_EQ(normalised(read_all(scratch.path() / "batch" / (channel + ".svg"))), normalised(alone)) << channel;
  }
  EXPECT_EQ(directory_names(scratch.path() / "batch").size(), channels.size()) << "no temporary left";
}

// One plot that gnuplot cannot draw: the batch's run fails, each plot is drawn alone, the good
// ones appear and the bad one's failure names its own script.
TEST(GnuplotPlot, ABatchWithAFailingPlotDrawsTheOthersAndReportsIt) {
  ScratchDirectory scratch;
  std::map<fs::path, std::string> failures;
  {
    gnuplot::SvgBatch batch;
    plot_overlay_svg(comparison("good"), scratch.path() / "good.svg");
    plot_overlay_svg(comparison("bad"), scratch.path() / "missing" / "bad.svg");
    failures = batch.finish();
  }
  EXPECT_TRUE(is_svg(read_all(scratch.path() / "good.svg")));
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures.begin()->first, fs::absolute(scratch.path() / "missing" / "bad.svg"));
  EXPECT_NE(failures.begin()->second.find("exit status 1"), std::string::npos) << failures.begin()->second;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(failures.begin()->second, match, std::regex("script (/[^ ]*plot\\.gp)")));
  fs::remove_all(fs::path(match[1].str()).parent_path());
}

TEST(GnuplotPlot, PathWithAControlCharacterIsRejected) {
  ScratchDirectory scratch;
  EXPECT_THROW(plot_overlay_svg(comparison("x"), scratch.path() / "a\nb.svg"), std::invalid_argument);
}

TEST(TextEscape, EscapesMarkupAndRepairsUtf8) {
  EXPECT_EQ(html_escape("<a href=\"x\">Tom & 'Jerry'</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
  EXPECT_EQ(html_escape("\u00b15 \u00b0C"), "\u00b15 \u00b0C") << "valid UTF-8 is kept";
  EXPECT_EQ(sanitize_utf8("a\xff" "b"), "a\uFFFD" "b");
  EXPECT_EQ(sanitize_utf8("\xC0\xAF"), "\uFFFD\uFFFD") << "overlong form";
  EXPECT_EQ(sanitize_utf8("\xED\xA0\x80"), "\uFFFD\uFFFD\uFFFD") << "surrogate";
  EXPECT_EQ(sanitize_utf8("tab\tline\nbell\a"), "tab\tline\nbell\uFFFD");
  EXPECT_EQ(sanitize_utf8("\xE2\x82"), "\uFFFD\uFFFD") << "truncated sequence";
}

} // namespace
} // namespace cvs
