#include "reports/gnuplot_plot.hpp"

#include "pipeline/curve_score.hpp"
#include "tests/reports/report_test_support.hpp"
#include "reports/text_escape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <regex>

namespace cvs {
namespace {

using namespace report_test;
namespace fs = std::filesystem;

Signal half_sine(double start, double amplitude, double end = 0.12) {
  Signal signal;
  for (int k = 0; k * 1e-4 <= end + 1e-12; ++k) {
    const double t = k * 1e-4;
    const double phase = (t - start) / 0.1;
    signal.time.push_back(t);
    signal.values.push_back(phase > 0.0 && phase < 1.0 ? amplitude * std::sin(std::numbers::pi * phase) : 0.0);
  }
  return signal;
}

CurveComparison comparison(const std::string& channel) {
  CurveComparison c;
  c.channel = channel;
  c.unit = "N";
  c.cfc = 180;
  c.measured = half_sine(0.01, 1000.0);
  c.simulated = half_sine(0.013, 1100.0);
  c.score = score_curves(c.measured, c.simulated);
  return c;
}

bool is_svg(const std::string& text) {
  return (text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) && text.find("<svg") != std::string::npos &&
         text.find("</svg>") != std::string::npos;
}

std::vector<std::string> directory_names(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  return names;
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

TEST(GnuplotPlot, OverlayOfAFailedComparisonSaysNotRated) {
  ScratchDirectory scratch;
  CurveComparison c = comparison("x");
  c.error = "the curves do not overlap";
  c.simulated = {};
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
