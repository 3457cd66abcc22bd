#include "reports/html_report.hpp"

#include "pipeline/comparison/curve_residual.hpp"
#include "pipeline/metrics/curve_score.hpp"
#include "pipeline/metrics/injury_summary.hpp"
#include "tests/reports/report_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

namespace cvs {
namespace {

using namespace report_test;
namespace fs = std::filesystem;

const std::string failed_error = "line 3: expected '<' & '>' around \"name\"";

// A half-sine pulse of `amplitude` over 100 ms from `start`, sampled at 10 kHz over 0..120 ms.
Signal pulse_at(double start, double amplitude) { return half_sine_pulse(start, 0.1, amplitude, 0.12); }

CurveComparison curve(const std::string& channel, const std::string& unit, double shift, double scale) {
  CurveComparison c;
  c.channel = channel;
  c.measured_source = "measured/run4.csv:" + channel;
  c.unit = unit;
  c.cfc = 180;
  c.measured = pulse_at(0.01, 1000.0);
  c.simulated = shift_in_time(pulse_at(0.01, 1000.0 * scale), shift); // a shifted copy
  add_residual_and_corridors(c);
  c.score = score_curves(c.measured, c.simulated);
  return c;
}

// A case that passed, with the files it came from and wrote.
CaseValidation case_from(const std::string& name, const std::string& case_file, const std::string& results_file,
                         const std::string& case_sha256) {
  CaseValidation v = passed_case(name);
  v.case_file = case_file;
  v.results_file = results_file;
  v.case_sha256 = case_sha256;
  return v;
}

CaseValidation pendulum_validation() {
  CaseValidation v = case_from("pendulum/run 4", "cases/pendulum/run4.json", "out/pendulum/run4.h5",
                               "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08");
  v.warnings = {"joint P: stop angle reached <1 ms after the start"};
  v.solver = {.method = "bdf", .relative_tolerance = 1e-6, .absolute_tolerance = 1e-8, .steps = 1234,
              .rhs_evaluations = 4321, .events = 3, .wall_seconds = 0.25};
  v.wall_seconds = 0.4;
  v.curves.push_back(curve("honeycomb.force", "N", 0.001, 1.02));         // close: good or better
  v.curves.push_back(curve("head.acceleration.x", "m/s^2", 0.012, 1.4)); // far: worse
  ScalarComparison scalar;
  scalar.name = "head.peak_acceleration";
  scalar.measured_source = "measured/report/table_4_1.json:run 4";
  scalar.unit = "g";
  scalar.measured = 42.0;
  scalar.uncertainty = 2.0;
  scalar.simulated = 45.0;
  scalar.relative_error = (45.0 - 42.0) / 42.0;
  v.scalars.push_back(scalar);
  InjuryEvaluation injury;
  injury.channel = "head.acceleration.resultant";
  Signal pulse = pulse_at(0.01, 80.0);
  injury.summary = injury_summary(pulse);
  v.injuries.push_back(injury);
  return v;
}

CaseValidation failed_case() {
  CaseValidation v = case_from("broken <case> & co", "cases/broken.json", "", "");
  v.succeeded = false;
  v.error = failed_error;
  return v;
}

CaseValidation verification_case() {
  CaseValidation v = case_from("verification_free_fall", "cases/verification/free_fall.json", "out/verification/free_fall.h5",
                               "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef");
  v.solver = {.method = "adams", .steps = 77};
  return v;
}

std::map<std::string, std::vector<HistoryPoint>> pendulum_history() {
  return {{history_key("pendulum/run 4", "honeycomb.force"),
           {{"v0.2", "2024-05-01T10:00:00Z", 0.71}, {"v0.3", "2024-05-02T10:00:00Z", 0.83},
            {"v0.4-7-gdeadbee", "2024-05-03T10:00:00Z", 0.9}}},
          {history_key("pendulum/run 4", "head.acceleration.x"), {{"v0.4-7-gdeadbee", "2024-05-03T10:00:00Z", 0.5}}}};
}

// Every "http://" or "https://" in `text` is the value of an xmlns attribute.
void expect_no_network_references(const std::string& text, const fs::path& file) {
  const std::regex xmlns_before("xmlns(:[A-Za-z_][A-Za-z0-9_.-]*)?\\s*=\\s*[\"']$");
  for (const char* scheme : {"http://", "https://"}) {
    for (std::size_t at = text.find(scheme); at != std::string::npos; at = text.find(scheme, at + 1)) {
      const std::size_t from = at >= 40 ? at - 40 : 0;
      EXPECT_TRUE(std::regex_search(text.substr(from, at - from), xmlns_before))
          << file << ": a network reference at " << at << ": " << text.substr(from, 80);
    }
  }
}

class HtmlReport : public ::testing::Test {
protected:
  void SetUp() override {
    cases_ = {pendulum_validation(), failed_case(), verification_case()};
    report_ = scratch_.path() / "report";
    write_html_report(cases_, report_, pendulum_history());
    index_ = read_all(report_ / "index.html");
  }

  ScratchDirectory scratch_;
  std::vector<CaseValidation> cases_;
  fs::path report_;
  std::string index_;
};

TEST_F(HtmlReport, IndexListsEveryCaseWorstFirst) {
  ASSERT_TRUE(fs::exists(report_ / "index.html"));
  EXPECT_NE(index_.find("<meta charset=\"utf-8\">"), std::string::npos);
  EXPECT_NE(index_.find("3 cases, 1 failed"), std::string::npos);
  EXPECT_NE(index_.find("pendulum/run 4"), std::string::npos);
  EXPECT_NE(index_.find("verification_free_fall"), std::string::npos);

  const double close = cases_[0].curves[0].score.iso18571.overall;
  const double far = cases_[0].curves[1].score.iso18571.overall;
  ASSERT_LT(far, close) << "the test's premise: the further shifted copy rates worse";
  const std::size_t failed_row = index_.find("FAILED");
  const std::size_t far_row = index_.find("<td>head.acceleration.x</td>");
  const std::size_t close_row = index_.find("<td>honeycomb.force</td>");
  const std::size_t verification_row = index_.find("no curve comparisons");
  ASSERT_NE(failed_row, std::string::npos);
  ASSERT_NE(far_row, std::string::npos);
  ASSERT_NE(close_row, std::string::npos);
  ASSERT_NE(verification_row, std::string::npos);
  EXPECT_LT(failed_row, far_row);
  EXPECT_LT(far_row, close_row);
  EXPECT_LT(close_row, verification_row);

  // Both grades are shown with their colour class.
  EXPECT_NE(index_.find("grade-" + cases_[0].curves[0].score.iso18571.grade + "\">" +
                        cases_[0].curves[0].score.iso18571.grade + "</td>"),
            std::string::npos);
  EXPECT_NE(index_.find("head.peak_acceleration"), std::string::npos) << "the scalar comparisons table";
  EXPECT_NE(index_.find("+7.1 %"), std::string::npos) << "its relative error";
}

TEST_F(HtmlReport, FailedCaseIsMarkedAndItsErrorEscaped) {
  EXPECT_NE(index_.find("<span class=\"status-failed\">FAILED</span>: line 3: expected &#39;&lt;&#39; &amp; "
                        "&#39;&gt;&#39; around &quot;name&quot;"),
            std::string::npos);
  EXPECT_NE(index_.find("broken &lt;case&gt; &amp; co"), std::string::npos);
  EXPECT_EQ(index_.find(failed_error), std::string::npos) << "the raw error must not appear";
  EXPECT_EQ(index_.find("broken <case>"), std::string::npos);
  for (const fs::path& page : files_with_extension(report_, ".html")) {
    const std::string html = read_all(page);
    EXPECT_EQ(html.find("<case>"), std::string::npos) << page;
    EXPECT_EQ(html.find(failed_error), std::string::npos) << page;
  }
}

TEST_F(HtmlReport, EveryCaseHasItsPage) {
  std::set<std::string> pages;
  for (const std::string& href : attribute_values(index_, "href"))
    if (href.rfind("cases/", 0) == 0) pages.insert(href);
  EXPECT_EQ(pages.size(), 3u);
  for (const std::string& page : pages) EXPECT_TRUE(fs::is_regular_file(report_ / page)) << page;
  EXPECT_EQ(files_with_extension(report_ / "cases", ".html").size(), 3u);

  const std::string pendulum = read_all(report_ / "cases" / "pendulum_run_4.html");
  for (const char* expected : {"Curve comparisons", "Scalar comparisons", "Injury criteria", "HIC15", "HIC36",
                               "Severity index", "3 ms clip", "Rating history", "Provenance", "9f86d081884c7d659a2f",
                               "v0.4-7-gdeadbee", "out/pendulum/run4.h5", "cases/pendulum/run4.json", "bdf", "4321",
                               "stop angle reached &lt;1 ms", "Sprague", "\u00b12", "measured/report/table_4_1.json"})
    EXPECT_NE(pendulum.find(expected), std::string::npos) << expected;
  EXPECT_NE(pendulum.find("trend-honeycomb.force.svg"), std::string::npos) << "history of 3 points";
  EXPECT_EQ(pendulum.find("trend-head.acceleration.x.svg"), std::string::npos) << "history of 1 point";

  // A case without comparisons shows its status and provenance only.
  const std::string verification = read_all(report_ / "cases" / "verification_free_fall.html");
  EXPECT_NE(verification.find("status-passed"), std::string::npos);
  EXPECT_NE(verification.find("Provenance"), std::string::npos);
  EXPECT_NE(verification.find("adams"), std::string::npos);
  for (const char* absent : {"Curve comparisons", "Scalar comparisons", "Injury criteria", "Rating history", "<img"})
    EXPECT_EQ(verification.find(absent), std::string::npos) << absent;

  const std::string failed = read_all(report_ / "cases" / "broken__case____co.html");
  EXPECT_NE(failed.find("FAILED"), std::string::npos);
  EXPECT_NE(failed.find("expected &#39;&lt;&#39; &amp;"), std::string::npos);
}

TEST_F(HtmlReport, EveryLinkAndImageResolves) {
  std::size_t images = 0;
  for (const fs::path& page : files_with_extension(report_, ".html")) {
    const std::string html = read_all(page);
    EXPECT_EQ(html.find("<script"), std::string::npos) << page;
    std::vector<std::string> targets = attribute_values(html, "href");
    const std::vector<std::string> sources = attribute_values(html, "src");
    images += sources.size();
    targets.insert(targets.end(), sources.begin(), sources.end());
    for (const std::string& target : targets) {
      EXPECT_FALSE(target.empty()) << page;
      EXPECT_EQ(target.find(':'), std::string::npos) << page << ": not a relative file: " << target;
      EXPECT_FALSE(fs::path(target).is_absolute()) << page << ": " << target;
      EXPECT_TRUE(fs::is_regular_file(page.parent_path() / target)) << page << ": " << target << " does not resolve";
    }
  }
  EXPECT_EQ(images, 3u) << "two overlays and one trend";
}

TEST_F(HtmlReport, EverySvgIsSelfContained) {
  const std::vector<fs::path> svgs = files_with_extension(report_, ".svg");
  EXPECT_EQ(svgs.size(), 3u);
  for (const fs::path& svg : svgs) {
    const std::string text = read_all(svg);
    EXPECT_TRUE(text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) << svg;
    EXPECT_NE(text.find("<svg"), std::string::npos) << svg;
    EXPECT_EQ(text.find("<script"), std::string::npos) << svg;
  }
}

TEST_F(HtmlReport, NoNetworkResources) {
  for (const auto& entry : fs::recursive_directory_iterator(report_))
    if (entry.is_regular_file()) expect_no_network_references(read_all(entry.path()), entry.path());
}

TEST_F(HtmlReport, RewritingReplacesTheReportAndKeepsOtherFiles) {
  const std::string user_file = "notes.txt";
  { std::ofstream(report_ / user_file) << "mine"; }
  write_html_report({verification_case()}, report_);

  EXPECT_TRUE(fs::exists(report_ / user_file)) << "files the report did not write are left alone";
  EXPECT_TRUE(fs::exists(report_ / "cases" / "verification_free_fall.html"));
  EXPECT_FALSE(fs::exists(report_ / "cases" / "pendulum_run_4.html")) << "stale page removed";
  EXPECT_FALSE(fs::exists(report_ / "plots" / "pendulum_run_4")) << "stale plots removed";
  EXPECT_NE(read_all(report_ / "index.html").find("1 cases, 0 failed"), std::string::npos);
  expect_no_leftovers(report_);
}

TEST(HtmlReportAgainst, AComparisonPlottedAgainstAChannelSaysSo) {
  ScratchDirectory scratch;
  CaseValidation v = verification_case();
  v.case_name = "airbag_static";
  v.curves.push_back(force_against_stroke());
  CurveComparison fallback = force_against_stroke();
  fallback.channel = "bag.pressure";
  fallback.measured_against_simulated = true;
  fallback.against_source = "simulated penetrator.stroke (static_test.csv has no channel penetrator.stroke)";
  v.curves.push_back(fallback);
  v.curves.push_back(curve("bag.volume", "in^3", 0.001, 1.0)); // over time, as before
  write_html_report({v}, scratch.path() / "report");

  const std::string index = read_all(scratch.path() / "report" / "index.html");
  EXPECT_NE(index.find("<td>penetrator.force against penetrator.stroke</td>"), std::string::npos);
  EXPECT_NE(index.find("<td>bag.volume</td>"), std::string::npos) << "a comparison over time is named as before";
  const std::string page = read_all(scratch.path() / "report" / "cases" / "airbag_static.html");
  EXPECT_NE(page.find("<h3>penetrator.force against penetrator.stroke</h3>"), std::string::npos);
  EXPECT_NE(page.find("Plotted against <span class=\"mono\">penetrator.stroke</span> (in)"), std::string::npos);
  EXPECT_NE(page.find("the measured abscissa from <span class=\"mono\">static_test.csv : penetrator.stroke</span>"),
            std::string::npos);
  EXPECT_NE(page.find("the measured data have no abscissa"), std::string::npos) << "the fallback is said";
  EXPECT_NE(page.find("has no channel penetrator.stroke"), std::string::npos);
  EXPECT_NE(page.find("rating and the metrics are taken over time"), std::string::npos);
  EXPECT_EQ(page.find("Plotted against <span class=\"mono\">bag.volume"), std::string::npos);

  // Each overlay's image has its SVG's size, and every image resolves.
  std::size_t tall = 0, plain = 0;
  const std::regex image("<img class=\"plot\" src=\"\\.\\./([^\"]*)\"[^>]*height=\"([0-9]+)\"");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), image); it != std::sregex_iterator(); ++it) {
    const fs::path svg = scratch.path() / "report" / (*it)[1].str();
    ASSERT_TRUE(fs::is_regular_file(svg)) << svg;
    const std::string height = (*it)[2];
    EXPECT_NE(read_all(svg).find("height=\"" + height + "\""), std::string::npos) << svg;
    (height == "800" ? tall : plain) += 1;
  }
  EXPECT_EQ(tall, 2u);
  EXPECT_EQ(plain, 1u);
}

TEST(HtmlReportSimulatedCurves, EachPlotWithoutMeasurementsHasItsImageOrItsError) {
  ScratchDirectory scratch;
  CaseValidation v = verification_case();
  v.case_name = "airbag_static";
  v.plots.push_back(force_against_stroke_plot());
  CurvePlot missing;
  missing.channel = "<bag>.pressure";
  missing.against = "penetrator.stroke";
  missing.error = "the results have no channel <bag>.pressure & co";
  v.plots.push_back(missing);
  const fs::path report = scratch.path() / "report";
  write_html_report({v}, report);

  const std::string page = read_all(report / "cases" / "airbag_static.html");
  const std::size_t section = page.find("<h2>Simulated curves (no measurements)</h2>");
  ASSERT_NE(section, std::string::npos);
  EXPECT_LT(section, page.find("<h2>Provenance</h2>"));
  EXPECT_NE(page.find("<h3>penetrator.force against penetrator.stroke</h3>", section), std::string::npos);

  // The plot's image: under the section, its SVG in the report, of the size the page gives.
  const std::regex image("<img class=\"plot\" src=\"\\.\\./([^\"]*)\"[^>]*height=\"([0-9]+)\"");
  std::smatch match;
  const std::string after_section = page.substr(section);
  ASSERT_TRUE(std::regex_search(after_section, match, image));
  EXPECT_EQ(attribute_values(page, "src").size(), 1u) << "one image: the erroneous plot has none";
  const fs::path svg = report / match[1].str();
  ASSERT_TRUE(fs::is_regular_file(svg)) << svg;
  EXPECT_NE(svg.filename().string().find("penetrator.force"), std::string::npos) << svg;
  const std::string svg_text = read_all(svg);
  EXPECT_NE(svg_text.find("height=\"" + match[2].str() + "\""), std::string::npos);
  EXPECT_NE(svg_text.find("simulated (no measured curve)"), std::string::npos);

  // The erroneous plot: its heading and its error, escaped.
  EXPECT_NE(page.find("<h3>&lt;bag&gt;.pressure against penetrator.stroke</h3>"), std::string::npos);
  EXPECT_NE(page.find("Not plotted: the results have no channel &lt;bag&gt;.pressure &amp; co"), std::string::npos);
  EXPECT_EQ(page.find("<bag>"), std::string::npos) << "the raw error must not appear";

  // The index counts the case's simulated curves and does not take the missing channel for a
  // plot gnuplot could not draw.
  const std::string index = read_all(report / "index.html");
  EXPECT_NE(index.find("no curve comparisons; 2 simulated curves (no measurements)"), std::string::npos);
  EXPECT_NE(index.find("<th>Simulated curves (no measurements)</th>"), std::string::npos);
  EXPECT_EQ(index.find("could not be drawn"), std::string::npos);
}

TEST(HtmlReportSimulatedCurves, ACaseWithoutPlotsHasNoSuchSection) {
  ScratchDirectory scratch;
  write_html_report({verification_case()}, scratch.path() / "report");
  const std::string page = read_all(scratch.path() / "report" / "cases" / "verification_free_fall.html");
  EXPECT_EQ(page.find("Simulated curves"), std::string::npos);
  const std::string index = read_all(scratch.path() / "report" / "index.html");
  EXPECT_NE(index.find("no curve comparisons</td>"), std::string::npos);
}

TEST(HtmlReportScalars, ACaseRatedByScalarsOnlyShowsTheirErrorsOnTheFrontPageWorstFirst) {
  // Like the pin-spine runs against Table 4-1, or the air-bag sled's HIC against 1109.
  CaseValidation v = verification_case();
  for (const auto& [name, error] : std::vector<std::pair<std::string, double>>{{"HIC36", 0.071}, {"time_full", -0.25}}) {
    ScalarComparison scalar;
    scalar.name = name;
    scalar.relative_error = error;
    v.scalars.push_back(scalar);
  }
  ScalarComparison missing;
  missing.name = "peak";
  missing.error = "no channel";
  v.scalars.push_back(missing);
  ScratchDirectory scratch;
  write_html_report({v}, scratch.path() / "report");
  const std::string index = read_all(scratch.path() / "report" / "index.html");
  EXPECT_NE(index.find("no curve comparisons; scalars: time_full -25.0 %, HIC36 +7.1 %, 1 not compared</td>"),
            std::string::npos)
      << index;
}

TEST(HtmlReportStatus, ARunThatStoppedEarlyIsNotShownAsPassedAndItsPageSaysWhy) {
  CaseValidation v = verification_case();
  v.solver.stopped_early = "standard belt lap: at t = 0.1110 s its fixed point on LT has fallen outside the tangent points";
  ScratchDirectory scratch;
  write_html_report({v}, scratch.path() / "report");
  const std::string index = read_all(scratch.path() / "report" / "index.html");
  EXPECT_NE(index.find("<span class=\"status-stopped\">stopped early</span>"), std::string::npos);
  EXPECT_EQ(index.find("status-passed\">passed"), std::string::npos) << index;
  const std::string page = read_all(scratch.path() / "report" / "cases" / "verification_free_fall.html");
  EXPECT_NE(page.find("stopped early</span>: standard belt lap: at t = 0.1110 s"), std::string::npos);
}

TEST(HtmlReportEdges, NoCasesAndDuplicateNames) {
  ScratchDirectory scratch;
  write_html_report({}, scratch.path() / "empty");
  EXPECT_NE(read_all(scratch.path() / "empty" / "index.html").find("0 cases, 0 failed"), std::string::npos);

  // Names that reduce to the same file name get distinct pages.
  CaseValidation a = verification_case(), b = verification_case();
  a.case_name = "a/b";
  b.case_name = "a_b";
  write_html_report({a, b}, scratch.path() / "dup");
  EXPECT_TRUE(fs::exists(scratch.path() / "dup" / "cases" / "a_b.html"));
  EXPECT_TRUE(fs::exists(scratch.path() / "dup" / "cases" / "a_b-2.html"));
}

} // namespace
} // namespace cvs
