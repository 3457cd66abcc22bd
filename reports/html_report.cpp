#include "reports/html_report.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/html_page.hpp"
#include "reports/report_case_page.hpp"
#include "reports/report_index_page.hpp"
#include "reports/report_plan.hpp"
#include "reports/text_file.hpp"

#include <set>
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

// Hard links (copies where linking fails) in `staging` of every file already in `directory` that
// the new report neither writes (`written`) nor drops: the previous report's own files (its
// manifest) under cases/ or plots/ go, anything else stays.
void carry_over_other_files(const fs::path& directory, const fs::path& staging, const std::vector<std::string>& written) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) return;
  std::set<std::string> skipped(written.begin(), written.end());
  skipped.insert(report_manifest_name);
  for (const std::string& entry : html_page::read_manifest(directory / report_manifest_name))
    if (removable_report_entry(entry)) skipped.insert(entry);
  for (auto it = fs::recursive_directory_iterator(directory, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path relative = it->path().lexically_relative(directory);
    const fs::path destination = staging / relative;
    const fs::file_status status = it->symlink_status(ec);
    if (fs::is_directory(status)) {
      // Folders come with the files carried; the report's own (cases/, plots/) only so.
      const std::string top = relative.begin()->string();
      if (top != "cases" && top != "plots") fs::create_directories(destination, ec);
      continue;
    }
    if (skipped.count(relative.generic_string()) || fs::exists(fs::symlink_status(destination, ec))) continue;
    fs::create_directories(destination.parent_path(), ec);
    if (fs::is_symlink(status)) {
      fs::copy_symlink(it->path(), destination, ec);
    } else {
      std::error_code link_error;
      fs::create_hard_link(it->path(), destination, link_error);
      if (link_error) fs::copy_file(it->path(), destination, ec);
    }
  }
}

} // namespace

void write_html_report(const std::vector<CaseValidation>& cases, const fs::path& report_directory,
                       const std::map<std::string, std::vector<HistoryPoint>>& history,
                       const std::vector<DiagnosisSummary>& diagnoses) {
  fs::path target = report_directory;
  if (target.filename().empty()) target = target.parent_path();
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path());
    remove_stale_temporaries(target.parent_path());
  }
  replace_directory_atomically(target, [&](const fs::path& staging) {
    fs::create_directories(staging / "cases");
    const std::vector<CasePlan> plans = plan_and_plot(cases, history, staging);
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
      write_text_file(staging / plan.page, case_page(plan), "write_html_report");
      files.push_back(plan.page);
    }
    write_text_file(staging / "index.html", index_page(plans, diagnoses, target), "write_html_report");
    files.push_back("index.html");
    std::string manifest = "# files of the last CVS validation report (write_html_report); do not edit\n";
    for (const std::string& file : files) manifest += file + "\n";
    write_text_file(staging / report_manifest_name, manifest, "write_html_report");
    carry_over_other_files(target, staging, files);
  });
}

} // namespace cvs
