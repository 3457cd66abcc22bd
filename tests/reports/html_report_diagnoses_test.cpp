// The validation report's links to the diagnosis pages of `cvs diagnose`.
#include "pipeline/diagnosis/diagnosis_summary.hpp"
#include "reports/diagnosis_page.hpp"
#include "reports/html_report.hpp"

#include "tests/reports/report_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

namespace cvs {
namespace {

using namespace report_test;
namespace fs = std::filesystem;

// A small diagnosis of one channel, enough for a page.
Diagnosis small_diagnosis(const std::string& case_name, const std::string& verdict) {
  Diagnosis d;
  d.case_name = case_name;
  d.verdict = verdict;
  d.reason = "because <reasons> & more";
  d.rating_before = 0.61;
  d.rating_after = verdict == "explained" ? 0.95 : 0.61;
  d.noise_floor = 0.97;
  d.noise_floor_tolerance = 0.02;
  const Signal measured = half_sine_pulse(0.002, 0.015, 1.0, 0.02);
  const Signal simulated = half_sine_pulse(0.002, 0.015, 1.1, 0.02);
  d.channels.push_back(diagnosed_channel("head.accel.x", "g", measured, simulated));
  if (verdict == "explained") {
    d.found.push_back(EnabledEffect{"joint_stop_hardening", "neck", {}});
    d.fix = {{"effects", nlohmann::json::array({{{"type", "joint_stop_hardening"}, {"on", "neck"}, {"stiffness", 12.5}}})}};
  } else {
    d.fix = {{"effects", nlohmann::json::array()}};
  }
  return d;
}

std::string percent_decoded(const std::string& text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '%' && k + 2 < text.size()) {
      out += static_cast<char>(std::stoi(text.substr(k + 1, 2), nullptr, 16));
      k += 2;
    } else {
      out += text[k];
    }
  }
  return out;
}

class HtmlReportDiagnoses : public ::testing::Test {
protected:
  void SetUp() override {
    out_ = scratch_.path() / "out";
    diagnosis_root_ = out_ / "diagnosis";
    explained_page_ = diagnosis_root_ / "torso_pendulum";
    nested_page_ = diagnosis_root_ / "sled" / "run 7#b"; // a space and '#' must be percent-encoded
    write_diagnosis_page(small_diagnosis("torso_pendulum", "explained"), explained_page_);
    write_diagnosis_page(small_diagnosis("sled/run 7#b", "unexplained"), nested_page_);
    // A half-written page in a hidden staging directory, and an unreadable diagnosis.json.
    fs::create_directories(diagnosis_root_ / ".cvs-diagnosis-staging-abc123");
    { std::ofstream(diagnosis_root_ / ".cvs-diagnosis-staging-abc123" / "index.html") << "<html>"; }
    { std::ofstream(diagnosis_root_ / ".cvs-diagnosis-staging-abc123" / "diagnosis.json") << "{\"case\": \"hidden\"}"; }
    fs::create_directories(diagnosis_root_ / "broken");
    { std::ofstream(diagnosis_root_ / "broken" / "index.html") << "<html>"; }
    { std::ofstream(diagnosis_root_ / "broken" / "diagnosis.json") << "{ not json"; }

    report_ = out_ / "report";
    write_html_report({passed_case("torso_pendulum"), passed_case("sled")}, report_, {},
                      find_diagnosis_summaries(diagnosis_root_));
    index_ = read_all(report_ / "index.html");
  }

  ScratchDirectory scratch_;
  fs::path out_, diagnosis_root_, explained_page_, nested_page_, report_;
  std::string index_;
};

TEST_F(HtmlReportDiagnoses, IndexListsEveryDiagnosisWithVerdict) {
  const std::size_t section = index_.find("<h2>Diagnoses</h2>");
  ASSERT_NE(section, std::string::npos);
  const std::string text = index_.substr(section, index_.find("</table>", section) - section);
  EXPECT_NE(text.find(">torso_pendulum</a>"), std::string::npos) << text;
  EXPECT_NE(text.find(">sled/run 7#b</a>"), std::string::npos) << text;
  EXPECT_NE(text.find("explained"), std::string::npos);
  EXPECT_NE(text.find("unexplained"), std::string::npos);
  EXPECT_NE(text.find("0.610 \u2192 0.950"), std::string::npos) << text;
  EXPECT_NE(text.find("joint_stop_hardening on neck"), std::string::npos) << "the effects of the fix";
  EXPECT_NE(text.find("because &lt;reasons&gt; &amp; more"), std::string::npos) << "the reason, escaped";
  EXPECT_EQ(text.find("<reasons>"), std::string::npos);
  EXPECT_NE(text.find("diagnosis.json is not a JSON object"), std::string::npos) << "the unreadable one";
  EXPECT_EQ(text.find("hidden"), std::string::npos) << "staging directories are skipped";
}

TEST_F(HtmlReportDiagnoses, LinksAreRelativeAndResolve) {
  std::vector<std::string> links;
  for (const std::string& href : attribute_values(index_, "href"))
    if (href.find("diagnosis/") != std::string::npos) links.push_back(href);
  ASSERT_EQ(links.size(), 3u) << "two pages and the unreadable one";
  std::set<std::string> expected{"../diagnosis/torso_pendulum/index.html", "../diagnosis/sled/run%207%23b/index.html",
                                 "../diagnosis/broken/index.html"};
  EXPECT_EQ(std::set<std::string>(links.begin(), links.end()), expected);
  for (const std::string& href : links) {
    EXPECT_EQ(href.find(':'), std::string::npos) << href;
    EXPECT_FALSE(fs::path(href).is_absolute()) << href;
    EXPECT_EQ(href.find('#'), std::string::npos) << href;
    EXPECT_TRUE(fs::is_regular_file(report_ / percent_decoded(href))) << href << " does not resolve";
  }
  EXPECT_TRUE(fs::equivalent(report_ / percent_decoded("../diagnosis/sled/run%207%23b/index.html"),
                             nested_page_ / "index.html"));
}

TEST(HtmlReportDiagnosesEdges, WithoutRootOrPagesThereIsNoSection) {
  ScratchDirectory scratch;
  write_html_report({passed_case("a")}, scratch.path() / "plain");
  EXPECT_EQ(read_all(scratch.path() / "plain" / "index.html").find("Diagnoses"), std::string::npos);
  write_html_report({passed_case("a")}, scratch.path() / "missing", {},
                    find_diagnosis_summaries(scratch.path() / "no such directory"));
  EXPECT_EQ(read_all(scratch.path() / "missing" / "index.html").find("Diagnoses"), std::string::npos);
}

TEST(HtmlReportDiagnosesEdges, RootThatIsItselfAPage) {
  ScratchDirectory scratch;
  write_diagnosis_page(small_diagnosis("single", "explained"), scratch.path() / "page");
  write_html_report({}, scratch.path() / "report", {}, find_diagnosis_summaries(scratch.path() / "page"));
  const std::string index = read_all(scratch.path() / "report" / "index.html");
  EXPECT_NE(index.find("<a href=\"../page/index.html\">single</a>"), std::string::npos);
}

} // namespace
} // namespace cvs
