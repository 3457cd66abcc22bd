#include "reports/html_report.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/html_page.hpp"
#include "reports/report_case_page.hpp"
#include "reports/report_index_page.hpp"
#include "reports/report_plan.hpp"
#include "reports/text_file.hpp"

#include <system_error>

namespace cvs {

namespace fs = std::filesystem;

namespace {

using namespace validation_report; // the report's plan and pages

constexpr const char* report_manifest_name = ".cvs-report-manifest";

// A manifest entry this generator may remove: relative, under cases/ or plots/, no "." or "..".
bool removable_report_entry(const std::string& entry) {
  const fs::path path(entry);
  if (path.empty() || path.is_absolute()) return false;
  bool first = true;
  for (const fs::path& part : path) {
    const std::string text = part.string();
    if (text.empty() || text == "." || text == "..") return false;
    if (first && text != "cases" && text != "plots") return false;
    first = false;
  }
  return !first;
}

} // namespace

void write_html_report(const std::vector<CaseValidation>& cases, const fs::path& report_directory,
                       const std::map<std::string, std::vector<HistoryPoint>>& history,
                       const std::vector<DiagnosisSummary>& diagnoses) {
  fs::create_directories(report_directory);
  TemporaryDirectory staging(report_directory, ".cvs-report-staging-");
  fs::create_directories(staging.path() / "cases");

  const std::vector<CasePlan> plans = plan_and_plot(cases, history, staging.path());

  // Files in publishing order: plots, then the pages that show them, then the index.
  std::vector<std::string> files;
  for (const CasePlan& plan : plans) {
    for (const CurvePlan& curve : plan.curves)
      if (!curve.overlay.file.empty()) files.push_back(curve.overlay.file);
    for (const TrendPlan& trend : plan.trends)
      if (!trend.plot.file.empty()) files.push_back(trend.plot.file);
    for (const SimulatedCurvePlan& curve : plan.simulated_curves)
      if (!curve.plot.file.empty()) files.push_back(curve.plot.file);
  }
  for (const CasePlan& plan : plans) {
    write_text_file(staging.path() / plan.page, case_page(plan), "write_html_report");
    files.push_back(plan.page);
  }
  write_text_file(staging.path() / "index.html", index_page(plans, diagnoses, report_directory), "write_html_report");
  files.push_back("index.html");

  html_page::publish(staging.path(), report_directory, files, report_manifest_name,
                     "# files of the last CVS validation report (write_html_report); do not edit", removable_report_entry);

  // Plot directories left empty.
  std::error_code ec;
  if (fs::is_directory(report_directory / "plots", ec)) {
    std::vector<fs::path> directories;
    for (const auto& entry : fs::directory_iterator(report_directory / "plots", ec))
      if (entry.is_directory(ec) && !entry.is_symlink(ec)) directories.push_back(entry.path());
    for (const fs::path& directory : directories)
      if (fs::is_empty(directory, ec)) fs::remove(directory, ec);
  }
}

} // namespace cvs
