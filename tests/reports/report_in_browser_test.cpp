// The report as a reader sees it: headless Chromium (Debian's chromium, installed by make deps)
// opens every page of a real report and checks, with the browser's own URL resolution and image
// decoding, that every link resolves to a file and every plot loads as an image; no page may
// reference the network.
#include "pipeline/validation/validate_case.hpp"
#include "reports/html_report.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace cvs {
namespace {

namespace fs = std::filesystem;

// The harness page: loads each report page with XMLHttpRequest (allowed for file:// by the flag
// below), follows every link and decodes every image, then writes its verdict into the page.
const char* const harness_script = R"(
const problems = [];
let pending = 0, checked = 0;
function finish() {
  if (pending > 0) return;
  document.getElementById('out').textContent =
      'RESULT ' + checked + ' checked, ' + problems.length + ' problems\n' + problems.join('\n');
}
function load(url) {
  const request = new XMLHttpRequest();
  try { request.open('GET', url, false); request.send(); } catch (error) { return null; }
  return request.responseText && request.responseText.length > 0 ? request.responseText : null;
}
for (const page of pages) {
  const text = load(page);
  if (text === null) { problems.push('page does not load: ' + page); continue; }
  const base = new URL(page, location.href);
  const document_of_page = new DOMParser().parseFromString(text, 'text/html');
  for (const link of document_of_page.querySelectorAll('a[href]')) {
    const target = new URL(link.getAttribute('href'), base);
    if (target.protocol !== 'file:') { problems.push('network link ' + target.href + ' in ' + page); continue; }
    ++checked;
    if (load(target.href.split('#')[0]) === null) problems.push('broken link ' + target.href + ' in ' + page);
  }
  for (const view of document_of_page.querySelectorAll('svg.side-view')) {
    ++checked;
    const bodies = view.querySelectorAll('ellipse');
    if (bodies.length === 0 || !(bodies[0] instanceof SVGEllipseElement) || !(bodies[0].rx.baseVal.value > 0))
      problems.push('side view without bodies in ' + page);
  }
  for (const element of document_of_page.querySelectorAll('[src]')) {
    const target = new URL(element.getAttribute('src'), base);
    if (target.protocol !== 'file:') { problems.push('network resource ' + target.href + ' in ' + page); continue; }
    ++checked;
    ++pending;
    const image = new Image();
    image.onload = () => { if (image.naturalWidth === 0) problems.push('empty image ' + target.href); --pending; finish(); };
    image.onerror = () => { problems.push('image does not load: ' + target.href + ' in ' + page); --pending; finish(); };
    image.src = target.href;
  }
}
finish();
)";

std::string run_command(const std::string& command) {
  std::array<char, 4096> buffer{};
  std::string output;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return output;
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) output += buffer.data();
  return output;
}

TEST(ReportInBrowser, EveryPagePlotAndLinkResolvesInHeadlessChromium) {
  ASSERT_EQ(std::system("command -v chromium > /dev/null 2>&1"), 0) << "chromium is missing: run make deps";
  const fs::path directory = fs::temp_directory_path() / ("cvs_report_browser_" + std::to_string(::getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  // A real report: verification cases with reference curves, one with scalars, a static air-bag
  // test with simulated curves and no measurements, a head-neck pendulum with its side views, and
  // a failed case.
  std::vector<CaseValidation> validations;
  for (const char* name : {"verification/compound_pendulum", "verification/neck_torsion_fixture_3",
                           "airbag_static/configuration_1_031psi", "head_neck_pendulum/head_0deg_test8"}) {
    const fs::path case_file = fs::path(CVS_SOURCE_DIR) / "cases" / (std::string(name) + ".json");
    validations.push_back(validate_case(case_file, directory / "results" / (std::string(name) + ".h5")));
    ASSERT_TRUE(validations.back().succeeded) << validations.back().error;
  }
  ASSERT_FALSE(validations[2].plots.empty()) << "the simulated curves' plots are among those checked";
  ASSERT_FALSE(validations[3].kinematics.frames.empty()) << "a case with side views is among those checked";
  std::ofstream(directory / "broken.json") << "{\"name\": 1}";
  validations.push_back(validate_case(directory / "broken.json", directory / "results" / "broken.h5"));
  const fs::path report = directory / "report";
  write_html_report(validations, report, {});

  // Every page of the report, for the harness.
  std::ostringstream pages;
  pages << "const pages = [\"index.html\"";
  for (const auto& entry : fs::directory_iterator(report / "cases")) pages << ", \"cases/" << entry.path().filename().string() << "\"";
  pages << "];";
  std::ofstream(report / "browser_check.html") << "<!DOCTYPE html><html><body><pre id=\"out\">running</pre><script>" << pages.str()
                                               << harness_script << "</script></body></html>";
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --allow-file-access-from-files --virtual-time-budget=20000 "
      "--user-data-dir=" + (directory / "profile").string() + " --dump-dom 'file://" + (report / "browser_check.html").string() +
      "' 2>/dev/null";
  const std::string dom = run_command(command);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(dom, match, std::regex("RESULT (\\d+) checked, (\\d+) problems"))) << dom.substr(0, 2000);
  EXPECT_GT(std::stoi(match[1]), 5) << dom;
  EXPECT_EQ(match[2], "0") << dom;
  std::printf("headless chromium: %s checked, %s problems\n", match[1].str().c_str(), match[2].str().c_str());
  fs::remove_all(directory);
}

} // namespace
} // namespace cvs
