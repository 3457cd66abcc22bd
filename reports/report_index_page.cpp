#include "reports/report_index_page.hpp"

#include "reports/report_diagnoses_section.hpp"
#include "reports/report_format.hpp"
#include "reports/text_escape.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <set>
#include <utility>

namespace cvs::validation_report {

namespace fs = std::filesystem;

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  gmtime_r(&now, &parts);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &parts);
  return buffer;
}

// "; N simulated curves (no measurements)" for a case that plots some, else nothing.
std::string simulated_curves_note(const CasePlan& plan) {
  const std::size_t count = plan.simulated_curves.size();
  if (count == 0) return {};
  return "; " + std::to_string(count) + " simulated curve" + (count == 1 ? "" : "s") + " (no measurements)";
}

// A case rated by scalars only (e.g. the pin-spine runs against Table 4-1): each scalar's error
// beside the "no curve comparisons", worst first; the Scalars table below has the values.
std::string scalar_comparisons_note(const CasePlan& plan) {
  std::vector<const ScalarComparison*> rated;
  std::size_t not_compared = 0;
  for (const ScalarComparison& scalar : plan.validation->scalars) {
    if (scalar.error.empty())
      rated.push_back(&scalar);
    else
      ++not_compared;
  }
  if (rated.empty() && not_compared == 0) return {};
  std::stable_sort(rated.begin(), rated.end(), [](const ScalarComparison* a, const ScalarComparison* b) {
    return std::abs(a->relative_error) > std::abs(b->relative_error);
  });
  std::string note = "; scalars: ";
  for (std::size_t k = 0; k < rated.size(); ++k)
    note += (k > 0 ? ", " : "") + html_escape(rated[k]->name) + " " + html_escape(percent(rated[k]->relative_error));
  if (not_compared > 0) note += std::string(rated.empty() ? "" : ", ") + std::to_string(not_compared) + " not compared";
  return note;
}

} // namespace

std::string index_page(const std::vector<CasePlan>& plans, const std::vector<DiagnosisSummary>& diagnoses,
                       const fs::path& report_directory) {
  std::size_t failed = 0, compared = 0, not_compared = 0, plot_failures = 0;
  std::map<std::string, std::size_t> grades;
  std::set<std::string> versions;
  for (const CasePlan& plan : plans) {
    if (!plan.validation->succeeded) ++failed;
    if (!plan.validation->code_version.empty()) versions.insert(plan.validation->code_version);
    for (const CurvePlan& curve : plan.curves) {
      if (rated(*curve.curve)) ++compared, ++grades[curve.curve->score.iso18571.grade];
      else ++not_compared;
      if (curve.overlay.file.empty() && curve.overlay.error != "no samples to plot") ++plot_failures;
    }
    for (const TrendPlan& trend : plan.trends)
      if (trend.plot.file.empty()) ++plot_failures;
    for (const SimulatedCurvePlan& curve : plan.simulated_curves)
      if (curve.plot.file.empty() && curve.curve->error.empty()) ++plot_failures;
  }

  std::string html = page_start("CVS validation report");
  html += "<h1>CVS validation report</h1>\n";
  std::string version_text;
  for (const std::string& version : versions) version_text += (version_text.empty() ? "" : ", ") + version;
  html += "<p>Generated " + html_escape(utc_now()) + "; code version " + html_escape(or_dash(version_text)) + ".</p>\n";
  html += "<p class=\"count\">" + std::to_string(plans.size()) + " cases, " + std::to_string(failed) + " failed</p>\n";
  html += "<p>" + std::to_string(compared) + " curve comparisons rated";
  for (const char* grade : {"excellent", "good", "fair", "poor"})
    html += std::string(", ") + "<span class=\"" + grade_class(grade) + "\">" + std::to_string(grades[grade]) + " " +
            grade + "</span>";
  html += "; " + std::to_string(not_compared) + " not compared.</p>\n";
  if (plot_failures > 0)
    html += "<p class=\"notice\">" + std::to_string(plot_failures) +
            " plots could not be drawn; the case pages give the reasons.</p>\n";

  // Summary, worst first.
  struct Row {
    int rank;      // 0 failed case, 1 comparison not made, 2 rated, 3 case without curve comparisons
    double overall;
    const CasePlan* plan;
    const CurveComparison* curve;
  };
  std::vector<Row> rows;
  for (const CasePlan& plan : plans) {
    if (!plan.validation->succeeded) rows.push_back({0, 0.0, &plan, nullptr});
    for (const CurvePlan& curve : plan.curves)
      rows.push_back({curve_rank(*curve.curve), curve.curve->score.iso18571.overall, &plan, curve.curve});
    if (plan.validation->succeeded && plan.curves.empty()) rows.push_back({3, 0.0, &plan, nullptr});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.rank != b.rank) return a.rank < b.rank;
    if (a.rank == 2 && a.overall != b.overall) return a.overall < b.overall;
    const std::string& case_a = a.plan->validation->case_name;
    const std::string& case_b = b.plan->validation->case_name;
    if (case_a != case_b) return case_a < case_b;
    return a.curve && b.curve && a.curve->channel < b.curve->channel;
  });

  html += "<h2>Cases and compared channels, worst first</h2>\n<table>\n";
  html += header_row({"Case", "Channel", "ISO 18571 overall", "Grade", "Corridor", "Phase", "Magnitude", "Slope",
                      "Peak error", "Time-of-peak error"});
  for (const Row& row : rows) {
    const std::string case_cell = "<td>" + link(row.plan->page, row.plan->validation->case_name) + "</td>";
    switch (row.rank) {
      case 0:
        html += "<tr class=\"failed\">" + case_cell + "<td colspan=\"9\"><span class=\"status-failed\">FAILED</span>: " +
                html_escape(or_dash(row.plan->validation->error)) + "</td></tr>\n";
        break;
      case 3:
        html += "<tr>" + case_cell + "<td colspan=\"9\">" + status_html(*row.plan->validation) +
                "; no curve comparisons" + scalar_comparisons_note(*row.plan) + simulated_curves_note(*row.plan) +
                "</td></tr>\n";
        break;
      default:
        html += "<tr>" + case_cell + td(comparison_name(*row.curve)) + metric_cells(*row.curve) + "</tr>\n";
    }
  }
  html += "</table>\n";
  html += diagnoses_section(diagnoses, report_directory);

  // Scalars, worst first.
  std::vector<std::pair<const CasePlan*, const ScalarComparison*>> scalars;
  for (const CasePlan& plan : plans)
    for (const ScalarComparison& scalar : plan.validation->scalars) scalars.emplace_back(&plan, &scalar);
  std::stable_sort(scalars.begin(), scalars.end(), [](const auto& a, const auto& b) {
    return scalar_badness(*a.second) > scalar_badness(*b.second);
  });
  html += "<h2>Scalar comparisons, worst first</h2>\n";
  if (scalars.empty()) {
    html += "<p>No scalar comparisons.</p>\n";
  } else {
    html += "<table>\n" + header_row({"Case", "Scalar", "Measured", "Uncertainty", "Simulated", "Unit", "Relative error"});
    for (const auto& [plan, scalar] : scalars) {
      html += "<tr><td>" + link(plan->page, plan->validation->case_name) + "</td>" + td(scalar->name);
      if (!scalar->error.empty())
        html += "<td colspan=\"5\" class=\"notice\">not compared: " + html_escape(scalar->error) + "</td>";
      else
        html += td_num(number(scalar->measured)) + td_num(uncertainty_text(*scalar)) + td_num(number(scalar->simulated)) +
                td(scalar->unit) + td_num(percent(scalar->relative_error));
      html += "</tr>\n";
    }
    html += "</table>\n";
  }

  // Every case.
  html += "<h2>Cases</h2>\n<table>\n" +
          header_row({"Case", "Status", "Curves", "Simulated curves (no measurements)", "Scalars", "Injury channels",
                      "Code version", "Wall time"});
  for (const CasePlan& plan : plans) {
    const CaseValidation& v = *plan.validation;
    html += std::string(v.succeeded ? "<tr>" : "<tr class=\"failed\">") + "<td>" + link(plan.page, v.case_name) +
            "</td><td>" + status_html(v) + "</td>" + td_num(std::to_string(v.curves.size())) +
            td_num(std::to_string(v.plots.size())) + td_num(std::to_string(v.scalars.size())) + td_num(std::to_string(v.injuries.size())) +
            td(or_dash(v.code_version)) + td_num(wall_time(v.wall_seconds)) + "</tr>\n";
  }
  html += "</table>\n";
  html += page_end();
  return html;
}

} // namespace cvs::validation_report
