#include "reports/diagnosis_page.hpp"

#include "pipeline/diagnosis/diagnose.hpp"
#include "pipeline/diagnosis/diagnosis_json.hpp"
#include "tests/reports/report_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>

namespace cvs {
namespace {

using namespace report_test;
namespace fs = std::filesystem;

const std::string escaped_channel = "head.accel<x>"; // a '<' that the page must escape

// A measured pulse and a simulated one late, high and ringing at 400 Hz, over 0..`duration` s.
ChannelDiagnosis channel(const std::string& name, const std::string& unit, double amplitude, double duration = 0.05) {
  ChannelDiagnosis c = diagnosed_channel(name, unit, half_sine_pulse(0.005, 0.03, amplitude, duration),
                                         half_sine_pulse(0.007, 0.03, 1.2 * amplitude, duration, 400.0, 0.05 * amplitude));
  c.measured_source = "measured/run4/run4.mme : " + name;
  c.cfc = 1000;
  c.noise_floor = {0.97, 0.01, 0.02 * amplitude, 8};
  return c;
}

Diagnosis sample_diagnosis() {
  Diagnosis d;
  d.case_name = "torso_pendulum_run25";
  d.case_file = "cases/torso_pendulum/run25.json";
  d.measured_source = "measured/run25";
  d.code_version = "v0.5-1-gabcdef0";
  d.channels.push_back(channel(escaped_channel, "m/s^2", 300.0));
  d.channels.push_back(channel("chest.force", "N", 2000.0));
  d.energy = energy_balance("chest.force / chest.deflection", ImpactEnergy{120.0, 40.0, 0.05, 0.02},
                            ImpactEnergy{130.0, 70.0, 0.045, 0.019});
  d.rating_before = 0.62;
  d.noise_floor = 0.97;
  d.noise_floor_spread = 0.01;
  d.noise_floor_tolerance = 0.03;
  d.verdict = "explained";
  d.reason = "joint_stop_hardening on neck lifts the rating from 0.620 to 0.955 (noise floor 0.970)";

  DiagnosisSearch search;
  search.depth = 1;
  search.rating_before = 0.62;
  search.verdict = d.verdict;
  search.reason = d.reason;

  CandidateDiagnosis best;
  best.effect = "joint_stop_hardening";
  best.on = "neck";
  best.parameters = {{"stiffness", "N*m/rad", 1234.5, 56.0, true, false},
                     {"angle", "deg", 30.0, 0.0, false, false},
                     {"damping", "N*m*s/rad", 10.0, 4.0, true, true}};
  best.rating_before = 0.62;
  best.rating_after = 0.955;
  best.f_statistic = 42.0;
  best.claimed = true;
  best.channels = {{escaped_channel, 0.6, 0.95}, {"chest.force", 0.64, 0.96}};
  best.evidence = {"head.accel<x>: window 7.0-12.0 ms (40 % of its error) mended",
                   "chest.force: residual spectrum peak at 400 Hz removed"};
  for (const ChannelDiagnosis& c : d.channels) {
    Signal fitted = c.measured;
    for (std::size_t k = 0; k < fitted.values.size(); ++k)
      fitted.values[k] = 0.9 * c.measured.values[k] + 0.1 * c.simulated.values[k]; // close to the measured curve
    best.simulated.push_back(fitted);
    best.residuals.push_back(residual_of(c.measured, fitted));
  }
  best.evaluations = 57;

  CandidateDiagnosis failed;
  failed.effect = "accelerometer_mount_resonance";
  failed.on = "head";
  failed.rating_before = 0.62;
  failed.rating_after = 0.62;
  failed.error = "does not change the compared channels";

  search.candidates = {best, failed};
  d.searches.push_back(search);
  d.found.push_back(EnabledEffect{"joint_stop_hardening", "neck", {}});
  d.fix = {{"effects", nlohmann::json::array({{{"type", "joint_stop_hardening"}, {"on", "neck"}, {"stiffness", 1234.5},
                                                {"angle", 30}, {"damping", 10}}})}};
  d.rating_after = 0.955;
  d.wall_seconds = 12.5;
  return d;
}

class DiagnosisPage : public ::testing::Test {
protected:
  void SetUp() override {
    diagnosis_ = sample_diagnosis();
    page_ = scratch_.path() / "out" / "diagnosis" / diagnosis_.case_name; // created by the writer
    write_diagnosis_page(diagnosis_, page_);
    index_ = read_all(page_ / "index.html");
  }

  ScratchDirectory scratch_;
  Diagnosis diagnosis_;
  fs::path page_;
  std::string index_;
};

TEST_F(DiagnosisPage, IndexShowsVerdictChannelsCandidatesAndFix) {
  ASSERT_TRUE(fs::is_regular_file(page_ / "index.html"));
  EXPECT_NE(index_.find("<meta charset=\"utf-8\">"), std::string::npos);
  EXPECT_NE(index_.find("<title>torso_pendulum_run25 \u2014 diagnosis: explained</title>"), std::string::npos);
  EXPECT_NE(index_.find("verdict verdict-explained"), std::string::npos);
  EXPECT_NE(index_.find("lifts the rating from 0.620 to 0.955"), std::string::npos) << "the reason";
  EXPECT_NE(index_.find("0.620 \u2192 0.955"), std::string::npos) << "rating before -> after";
  EXPECT_NE(index_.find("0.970 \u00b1 0.030"), std::string::npos) << "noise floor +- tolerance";
  for (const char* section : {"Where it fails", "Which effect is missing", "The fix", "Event timing",
                              "Residual spectrum", "Windows outside the inner corridor", "Impact energy balance"})
    EXPECT_NE(index_.find(section), std::string::npos) << section;
  EXPECT_NE(index_.find("head.accel&lt;x&gt;"), std::string::npos);
  EXPECT_NE(index_.find("chest.force"), std::string::npos);
  EXPECT_NE(index_.find("joint_stop_hardening"), std::string::npos);
  EXPECT_NE(index_.find("accelerometer_mount_resonance"), std::string::npos);
  EXPECT_NE(index_.find("stiffness = 1234 \u00b1 56 N*m/rad"), std::string::npos) << "a parameter with its uncertainty";
  EXPECT_NE(index_.find("(at bound)"), std::string::npos);
  EXPECT_NE(index_.find("(fixed)"), std::string::npos);
  EXPECT_NE(index_.find("<td class=\"yes\">yes</td>"), std::string::npos) << "claimed";
  EXPECT_NE(index_.find("residual spectrum peak at 400 Hz removed"), std::string::npos) << "evidence";
  EXPECT_NE(index_.find("chest.deflection"), std::string::npos) << "energy channels";

  // The fix, in a <pre> block with the instruction.
  EXPECT_NE(index_.find("Paste the <code>\"effects\"</code> entries"), std::string::npos);
  EXPECT_NE(index_.find("and rerun <code>cvs validate</code>"), std::string::npos);
  EXPECT_EQ(index_.find("A model value is off"), std::string::npos) << "no correction in this fix";
  const std::size_t pre = index_.find("<pre class=\"fix\">");
  ASSERT_NE(pre, std::string::npos);
  const std::size_t pre_end = index_.find("</pre>", pre);
  ASSERT_NE(pre_end, std::string::npos);
  const std::string fix = index_.substr(pre, pre_end - pre);
  EXPECT_NE(fix.find("&quot;effects&quot;"), std::string::npos) << fix;
  EXPECT_NE(fix.find("1234.5"), std::string::npos) << fix;
}

TEST_F(DiagnosisPage, FailedCandidateIsGreyedWithItsError) {
  const std::size_t row = index_.find("<tr class=\"greyed\">");
  ASSERT_NE(row, std::string::npos);
  const std::size_t end = index_.find("</tr>", row);
  const std::string text = index_.substr(row, end - row);
  EXPECT_NE(text.find("accelerometer_mount_resonance"), std::string::npos);
  EXPECT_NE(text.find("does not change the compared channels"), std::string::npos);
  EXPECT_LT(index_.find("<tr class=\"claimed\">"), row) << "best first, failed last";
}

TEST_F(DiagnosisPage, JsonIsTheDiagnosis) {
  const nlohmann::json json = nlohmann::json::parse(read_all(page_ / "diagnosis.json"));
  EXPECT_EQ(json.at("verdict"), "explained");
  ASSERT_TRUE(json.at("candidates").is_array());
  EXPECT_EQ(json.at("candidates").size(), 2u);
  EXPECT_EQ(json.at("candidates")[0].at("effect"), "joint_stop_hardening");
  EXPECT_EQ(json.at("channels").size(), 2u);
  EXPECT_EQ(json.at("channels")[0].at("channel"), escaped_channel);
  EXPECT_EQ(json, to_json(diagnosis_));
}

TEST_F(DiagnosisPage, EveryLinkAndImageResolves) {
  EXPECT_EQ(index_.find("<script"), std::string::npos);
  std::vector<std::string> targets = attribute_values(index_, "href");
  const std::vector<std::string> sources = attribute_values(index_, "src");
  targets.insert(targets.end(), sources.begin(), sources.end());
  EXPECT_EQ(sources.size(), 6u) << "overlay, residual and spectrum of two channels";
  for (const std::string& target : targets) {
    EXPECT_FALSE(target.empty());
    EXPECT_EQ(target.find(':'), std::string::npos) << "not a relative file: " << target;
    EXPECT_FALSE(fs::path(target).is_absolute()) << target;
    EXPECT_TRUE(fs::is_regular_file(page_ / target)) << target << " does not resolve";
  }
  EXPECT_NE(std::find(targets.begin(), targets.end(), "diagnosis.json"), targets.end());
  EXPECT_EQ(index_.find("No plot:"), std::string::npos) << "gnuplot drew every plot";
}

TEST_F(DiagnosisPage, SvgsAreSelfContainedAndEscaped) {
  const std::vector<fs::path> svgs = files_with_extension(page_, ".svg");
  EXPECT_EQ(svgs.size(), 6u);
  for (const fs::path& svg : svgs) {
    EXPECT_EQ(svg.parent_path().filename(), "plots") << svg;
    const std::string text = read_all(svg);
    EXPECT_NE(text.find("<svg"), std::string::npos) << svg;
    EXPECT_EQ(text.find("<script"), std::string::npos) << svg;
    EXPECT_EQ(text.find("accel<x>"), std::string::npos) << svg << ": the channel name unescaped";
    for (const char* scheme : {"http://", "https://"})
      for (std::size_t at = text.find(scheme); at != std::string::npos; at = text.find(scheme, at + 1)) {
        const std::size_t from = at >= 40 ? at - 40 : 0;
        EXPECT_NE(text.substr(from, at - from).find("xmlns"), std::string::npos)
            << svg << ": a network reference: " << text.substr(from, 80);
      }
  }
}

TEST_F(DiagnosisPage, TextFromTheDataIsEscaped) {
  EXPECT_EQ(index_.find("accel<x>"), std::string::npos) << "the raw channel name must not appear";
  EXPECT_EQ(index_.find("<x>"), std::string::npos);
  EXPECT_NE(index_.find("head.accel&lt;x&gt;: window 7.0-12.0 ms"), std::string::npos) << "evidence escaped";
}

TEST_F(DiagnosisPage, RewritingRemovesStalePlotsAndLeavesNoStaging) {
  Diagnosis one = diagnosis_;
  one.channels.pop_back();
  for (CandidateDiagnosis& candidate : one.searches[0].candidates)
    if (!candidate.simulated.empty()) {
      candidate.simulated.pop_back();
      candidate.residuals.pop_back();
    }
  { std::ofstream(page_ / "notes.txt") << "mine"; }
  write_diagnosis_page(one, page_);
  EXPECT_EQ(files_with_extension(page_, ".svg").size(), 3u) << "the plots of chest.force are gone";
  EXPECT_TRUE(fs::exists(page_ / "notes.txt")) << "files the page did not write are left alone";
  const std::string html = read_all(page_ / "index.html");
  EXPECT_EQ(html.find("<h3>chest.force</h3>"), std::string::npos);
  EXPECT_NE(html.find("<h3>head.accel&lt;x&gt;</h3>"), std::string::npos);
  expect_no_leftovers(page_);
}

TEST_F(DiagnosisPage, LongCurvesAreDecimated) {
  Diagnosis d = diagnosis_;
  d.channels = {channel("chest.force", "N", 2000.0, 2.0)}; // 20001 samples
  d.searches[0].candidates[0].simulated = {d.channels[0].simulated};
  d.searches[0].candidates[0].residuals = {d.channels[0].residual};
  const fs::path page = scratch_.path() / "long";
  write_diagnosis_page(d, page);
  const std::vector<fs::path> svgs = files_with_extension(page, ".svg");
  EXPECT_EQ(svgs.size(), 3u);
  for (const fs::path& svg : svgs) EXPECT_LT(fs::file_size(svg), 600'000u) << svg;
}

TEST(DiagnosisPageEdges, UnexplainedWithoutFix) {
  ScratchDirectory scratch;
  Diagnosis d = sample_diagnosis();
  d.verdict = d.searches[0].verdict = "unexplained";
  d.reason = d.searches[0].reason = "no candidate explains this: the best reaches 0.700 < 0.940";
  d.searches[0].candidates[0].claimed = false;
  d.searches[0].candidates[0].error = "fit failed: <nan> objective";
  d.found.clear();
  d.fix = {{"effects", nlohmann::json::array()}};
  d.rating_after = d.rating_before;
  d.energy.reset();
  write_diagnosis_page(d, scratch.path());
  const std::string html = read_all(scratch.path() / "index.html");
  EXPECT_NE(html.find("diagnosis: unexplained"), std::string::npos);
  EXPECT_NE(html.find("verdict verdict-unexplained"), std::string::npos);
  EXPECT_NE(html.find("no fix to paste"), std::string::npos);
  EXPECT_EQ(html.find("<pre"), std::string::npos);
  EXPECT_EQ(html.find("Impact energy balance"), std::string::npos);
  EXPECT_NE(html.find("fit failed: &lt;nan&gt; objective"), std::string::npos);
  // No candidate without error: the overlay shows measured and baseline only, still drawn.
  EXPECT_EQ(html.find("best candidate"), std::string::npos);
  EXPECT_EQ(attribute_values(html, "src").size(), 6u);
}

TEST(DiagnosisPageEdges, UnexplainedShowsItsPartialClaimsAsLeadsNeverAsAFix) {
  ScratchDirectory scratch;
  Diagnosis d = sample_diagnosis();
  d.verdict = "unexplained";
  d.reason = "joint_stop_hardening on neck lifts the rating from 0.610 to 0.800 but leaves 40 times the noise's residual";
  d.found.clear();
  d.fix = {{"effects", nlohmann::json::array()}};
  d.leads = nlohmann::json::array({{{"type", "joint_stop_hardening"}, {"on", "neck"}, {"onset", 12.5}}});
  write_diagnosis_page(d, scratch.path());
  const std::string html = read_all(scratch.path() / "index.html");
  EXPECT_NE(html.find("no fix to paste"), std::string::npos);
  EXPECT_NE(html.find("Leads, not a fix"), std::string::npos);
  EXPECT_NE(html.find("<pre class=\"lead\">"), std::string::npos);
  EXPECT_NE(html.find("joint_stop_hardening"), std::string::npos);
  EXPECT_EQ(html.find("<pre class=\"fix\">"), std::string::npos);
  EXPECT_EQ(html.find("and rerun <code>cvs validate</code>"), std::string::npos);
}

TEST(DiagnosisPageEdges, AFixWithoutAnExplainedVerdictIsNotOfferedForPasting) {
  ScratchDirectory scratch;
  Diagnosis d = sample_diagnosis(); // found and fix set
  d.verdict = "unexplained";
  write_diagnosis_page(d, scratch.path());
  const std::string html = read_all(scratch.path() / "index.html");
  EXPECT_EQ(html.find("and rerun <code>cvs validate</code>"), std::string::npos);
  EXPECT_EQ(html.find("<pre class=\"fix\">"), std::string::npos);
}

// A parameter verdict: the fix gives the corrected model values, the page says a model value is
// off (green, as an explained verdict), and alternatives the data cannot tell apart are named.
TEST(DiagnosisPageEdges, AParameterVerdictOffersTheCorrectedValuesAndNamesAlternatives) {
  ScratchDirectory scratch;
  Diagnosis d = sample_diagnosis();
  d.verdict = "parameter";
  d.reason = "segment_weight_scale on HEAD lifts the rating from 0.862 to 0.977, at the noise floor (0.975)";
  d.found = {EnabledEffect{"segment_weight_scale", "HEAD", {1.15}}};
  const nlohmann::json correction = {{"correction", "segment_weight_scale"}, {"on", "HEAD"}, {"factor", 1.15},
                                     {"corrected", {{"weight", {{"was", 9.67}, {"now", 11.1205}, {"unit", "lb"}}}}}};
  d.fix = {{"effects", nlohmann::json::array()}, {"parameters", nlohmann::json::array({correction})}};
  write_diagnosis_page(d, scratch.path());
  std::string html = read_all(scratch.path() / "index.html");
  EXPECT_NE(html.find("verdict verdict-explained"), std::string::npos);
  EXPECT_NE(html.find("A model value is off, not a mechanism missing"), std::string::npos);
  EXPECT_EQ(html.find("Paste the <code>\"effects\"</code> entries"), std::string::npos) << "no effect to paste";
  EXPECT_NE(html.find("<pre class=\"fix\">"), std::string::npos);
  EXPECT_NE(html.find("11.1205"), std::string::npos);
  EXPECT_EQ(html.find("cannot tell the fix from its alternatives"), std::string::npos);
  // With an equally good alternative.
  d.fix["alternatives"] = nlohmann::json::array({{{"correction", "joint_stiffness_scale"}, {"on", "NP"}, {"factor", 0.9}}});
  write_diagnosis_page(d, scratch.path() / "alternatives");
  html = read_all(scratch.path() / "alternatives" / "index.html");
  EXPECT_NE(html.find("cannot tell the fix from its alternatives"), std::string::npos);
  EXPECT_NE(html.find("joint_stiffness_scale"), std::string::npos);
}

TEST(DiagnosisPageEdges, NothingMissingSaysThereIsNothingToFix) {
  ScratchDirectory scratch;
  Diagnosis d = sample_diagnosis();
  d.verdict = d.searches[0].verdict = "nothing_missing";
  d.searches[0].candidates.clear();
  d.found.clear();
  d.fix = {{"effects", nlohmann::json::array()}};
  write_diagnosis_page(d, scratch.path());
  const std::string html = read_all(scratch.path() / "index.html");
  EXPECT_NE(html.find("verdict verdict-explained"), std::string::npos);
  EXPECT_NE(html.find("Nothing to fix"), std::string::npos);
  EXPECT_EQ(html.find("<pre class=\"fix\">"), std::string::npos);
}

TEST(DiagnosisPageEdges, PlotThatGnuplotCannotDrawShowsTheError) {
  ScratchDirectory scratch;
  const char* old_path = std::getenv("PATH");
  const std::optional<std::string> saved = old_path ? std::optional<std::string>(old_path) : std::nullopt;
  ::setenv("PATH", (scratch.path() / "nowhere").c_str(), 1);
  try {
    write_diagnosis_page(sample_diagnosis(), scratch.path() / "page");
  } catch (...) {
    saved ? ::setenv("PATH", saved->c_str(), 1) : ::unsetenv("PATH");
    throw;
  }
  saved ? ::setenv("PATH", saved->c_str(), 1) : ::unsetenv("PATH");
  const std::string html = read_all(scratch.path() / "page" / "index.html");
  EXPECT_NE(html.find("No plot: diagnosis plot: cannot run gnuplot"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(scratch.path() / "page" / "diagnosis.json"));
}

} // namespace
} // namespace cvs
