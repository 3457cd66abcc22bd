#include "reports/html_report.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/gnuplot_plot.hpp"
#include "reports/html_page.hpp"
#include "reports/text_escape.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>
#include <tuple>

namespace cvs {

namespace fs = std::filesystem;

namespace {

using namespace html_page; // what the validation report and the diagnosis pages share

constexpr const char* manifest_name = ".cvs-report-manifest";

const std::string style_sheet = std::string(R"(
body { font-family: sans-serif; font-size: 14px; margin: 1.5em 2em; color: #1a1a1a; background: #ffffff; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #c8c8c8; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
)") + html_page::table_style +
                              R"(.failed { background: #fde3e0; }
.status-failed { color: #b0170a; font-weight: bold; }
.status-passed { color: #1f6e25; font-weight: bold; }
.notice { color: #7a4d00; }
.count { font-size: 1.1em; font-weight: bold; }
img.plot { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
ul.messages li { font-family: monospace; white-space: pre-wrap; }
)";

// ---------------------------------------------------------------------------------------------
// Formatting. Every function returns plain text; html_escape is applied where it is emitted.

std::string number(double value) { return std::isfinite(value) ? format("%.5g", value) : dash; }
std::string percent(double fraction) {
  return std::isfinite(fraction) ? format("%+.1f %%", 100.0 * fraction) : dash;
}
std::string milliseconds(double seconds) { return std::isfinite(seconds) ? format("%.2f ms", 1e3 * seconds) : dash; }
std::string signed_milliseconds(double seconds) {
  return std::isfinite(seconds) ? format("%+.2f ms", 1e3 * seconds) : dash;
}
std::string wall_time(double seconds) { return std::isfinite(seconds) ? format("%.3f s", seconds) : dash; }

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  gmtime_r(&now, &parts);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &parts);
  return buffer;
}

// ---------------------------------------------------------------------------------------------
// HTML building blocks.

std::string link(const std::string& href, const std::string& text) {
  return "<a href=\"" + html_escape(href) + "\">" + html_escape(text) + "</a>";
}
std::string page_start(const std::string& title) { return html_page::page_start(title, style_sheet); }

// ---------------------------------------------------------------------------------------------
// What the pages show and where each file goes (paths relative to the report directory).

struct CurvePlan {
  const CurveComparison* curve = nullptr;
  Plot overlay;
};

struct SimulatedCurvePlan {
  const CurvePlot* curve = nullptr;
  Plot plot;
};

struct TrendPlan {
  std::string channel;
  const std::vector<HistoryPoint>* points = nullptr;
  Plot plot;
};

struct CasePlan {
  const CaseValidation* validation = nullptr;
  std::string slug;
  std::string page; // "cases/<slug>.html"
  std::vector<CurvePlan> curves;
  std::vector<SimulatedCurvePlan> simulated_curves; // the case's plots without measurements
  std::vector<TrendPlan> trends;
};

// What a comparison compares: its channel, and "against <channel>" when it is plotted against one.
std::string comparison_name(const CurveComparison& curve) {
  return curve.against.empty() ? curve.channel : curve.channel + " against " + curve.against;
}

// What a simulated curve shows: its channel, and "against <channel>" when it is drawn against one.
std::string curve_plot_name(const CurvePlot& curve) {
  return curve.against.empty() ? curve.channel : curve.channel + " against " + curve.against;
}

bool rated(const CurveComparison& curve) { return curve.error.empty() && std::isfinite(curve.score.iso18571.overall); }

bool has_finite_sample(const Signal& signal) {
  const std::size_t count = std::min(signal.time.size(), signal.values.size());
  for (std::size_t k = 0; k < count; ++k)
    if (std::isfinite(signal.time[k]) && std::isfinite(signal.values[k])) return true;
  return false;
}

std::vector<CasePlan> plan_and_plot(const std::vector<CaseValidation>& cases,
                                    const std::map<std::string, std::vector<HistoryPoint>>& history,
                                    const fs::path& staging) {
  std::vector<CasePlan> plans;
  UniqueNames case_names;
  for (const CaseValidation& validation : cases) {
    CasePlan plan;
    plan.validation = &validation;
    plan.slug = case_names.take(validation.case_name);
    plan.page = "cases/" + plan.slug + ".html";
    const std::string plot_directory = "plots/" + plan.slug;
    UniqueNames channel_names;
    std::set<std::string> trend_channels;
    for (const CurveComparison& curve : validation.curves) {
      CurvePlan curve_plan;
      curve_plan.curve = &curve;
      const std::string channel_slug = channel_names.take(curve.channel);
      if (has_finite_sample(curve.measured) || has_finite_sample(curve.simulated)) {
        fs::create_directories(staging / plot_directory);
        curve_plan.overlay = draw(staging, plot_directory + "/overlay-" + channel_slug + ".svg",
                                  [&](const fs::path& svg) { plot_overlay_svg(curve, svg); });
      } else {
        curve_plan.overlay.error = "no samples to plot";
      }
      plan.curves.push_back(std::move(curve_plan));

      if (!trend_channels.insert(curve.channel).second) continue; // one trend per channel
      const auto found = history.find(history_key(validation.case_name, curve.channel));
      if (found == history.end() || found->second.size() < 2) continue;
      TrendPlan trend;
      trend.channel = curve.channel;
      trend.points = &found->second;
      fs::create_directories(staging / plot_directory);
      trend.plot = draw(staging, plot_directory + "/trend-" + channel_slug + ".svg", [&](const fs::path& svg) {
        plot_trend_svg(found->second, history_key(validation.case_name, curve.channel), svg);
      });
      plan.trends.push_back(std::move(trend));
    }
    // The simulated curves without measurements; one whose channel is missing shows its error.
    UniqueNames curve_names;
    for (const CurvePlot& curve : validation.plots) {
      SimulatedCurvePlan curve_plan;
      curve_plan.curve = &curve;
      const std::string curve_slug = curve_names.take(curve.against.empty() ? curve.channel
                                                                            : curve.channel + "-against-" + curve.against);
      if (!curve.error.empty()) {
        curve_plan.plot.error = curve.error;
      } else {
        fs::create_directories(staging / plot_directory);
        curve_plan.plot = draw(staging, plot_directory + "/curve-" + curve_slug + ".svg",
                               [&](const fs::path& svg) { plot_curve_svg(curve, svg); });
      }
      plan.simulated_curves.push_back(std::move(curve_plan));
    }
    plans.push_back(std::move(plan));
  }
  return plans;
}

// ---------------------------------------------------------------------------------------------
// Ordering: worst first.

// Failed cases, then comparisons that could not be made, then rated ones by rising overall rating.
int curve_rank(const CurveComparison& curve) { return rated(curve) ? 2 : 1; }

std::vector<const CurvePlan*> curves_worst_first(const CasePlan& plan) {
  std::vector<const CurvePlan*> order;
  for (const CurvePlan& curve : plan.curves) order.push_back(&curve);
  std::stable_sort(order.begin(), order.end(), [](const CurvePlan* a, const CurvePlan* b) {
    const int rank_a = curve_rank(*a->curve), rank_b = curve_rank(*b->curve);
    if (rank_a != rank_b) return rank_a < rank_b;
    if (rank_a == 2 && a->curve->score.iso18571.overall != b->curve->score.iso18571.overall)
      return a->curve->score.iso18571.overall < b->curve->score.iso18571.overall;
    return a->curve->channel < b->curve->channel;
  });
  return order;
}

double scalar_badness(const ScalarComparison& scalar) {
  if (!scalar.error.empty() || !std::isfinite(scalar.relative_error)) return INFINITY;
  return std::abs(scalar.relative_error);
}

// ---------------------------------------------------------------------------------------------
// Shared table rows.

// The metric cells of a curve after its channel cell: overall, grade, corridor, phase, magnitude,
// slope, peak error, time-of-peak error (8 cells).
std::string metric_cells(const CurveComparison& curve) {
  if (!curve.error.empty())
    return "<td colspan=\"8\" class=\"notice\">not compared: " + html_escape(curve.error) + "</td>";
  const Iso18571Rating& r = curve.score.iso18571;
  return td_num(rating(r.overall)) + td_grade(r.grade) + td_num(rating(r.corridor)) + td_num(rating(r.phase)) +
         td_num(rating(r.magnitude)) + td_num(rating(r.slope)) + td_num(percent(curve.score.peak_error)) +
         td_num(signed_milliseconds(curve.score.time_of_peak_error));
}

std::string uncertainty_text(const ScalarComparison& scalar) {
  return std::isfinite(scalar.uncertainty) ? "\u00b1" + number(scalar.uncertainty) : "unknown";
}

std::string status_html(const CaseValidation& validation) {
  return validation.succeeded ? "<span class=\"status-passed\">passed</span>"
                              : "<span class=\"status-failed\">FAILED</span>";
}

// ---------------------------------------------------------------------------------------------
// Diagnosis pages (`cvs diagnose`, reports/diagnosis_page.hpp) to link from index.html.

struct DiagnosisLink {
  std::string case_name, verdict, reason, effects;
  double rating_before = NAN, rating_after = NAN, noise_floor = NAN, noise_floor_tolerance = NAN;
  std::string href;  // relative to the report directory, percent-encoded; empty when none could be made
  std::string error; // why diagnosis.json could not be read
};

// A relative path as a URL path: every byte other than [A-Za-z0-9._~/-] percent-encoded (so that a
// space, '#', '?', '%' or ':' in a directory name cannot change the link's meaning).
std::string url_path(const fs::path& relative) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : relative.generic_string()) {
    const auto byte = static_cast<unsigned char>(c);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '_' || c == '.' || c == '~' || c == '/';
    if (plain) out += c;
    else out += std::string("%") + hex[byte >> 4] + hex[byte & 15];
  }
  return out;
}

bool is_diagnosis_page(const fs::path& directory) {
  std::error_code ec;
  return fs::is_regular_file(directory / "index.html", ec) && fs::is_regular_file(directory / "diagnosis.json", ec);
}

std::string json_text(const nlohmann::json& document, const char* key) {
  const auto found = document.find(key);
  return found != document.end() && found->is_string() ? found->get<std::string>() : std::string();
}

double json_number(const nlohmann::json& document, const char* key) {
  const auto found = document.find(key);
  return found != document.end() && found->is_number() ? found->get<double>() : NAN;
}

DiagnosisLink read_diagnosis_link(const fs::path& page, const fs::path& root, const fs::path& report_directory) {
  DiagnosisLink link;
  std::error_code ec;
  const fs::path name = fs::relative(page, root, ec);
  link.case_name = ec || name.empty() || name == "." ? page.filename().string() : name.generic_string();
  const fs::path href = fs::relative(page / "index.html", report_directory, ec);
  if (!ec && !href.empty() && !href.is_absolute()) link.href = url_path(href);

  std::ifstream in(page / "diagnosis.json", std::ios::binary);
  const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (document.is_discarded() || !document.is_object()) {
    link.error = "diagnosis.json is not a JSON object";
    return link;
  }
  if (const std::string case_name = json_text(document, "case"); !case_name.empty()) link.case_name = case_name;
  link.verdict = json_text(document, "verdict");
  link.reason = json_text(document, "reason");
  link.rating_before = json_number(document, "rating_before");
  link.rating_after = json_number(document, "rating_after");
  link.noise_floor = json_number(document, "noise_floor");
  link.noise_floor_tolerance = json_number(document, "noise_floor_tolerance");
  if (const auto fix = document.find("fix"); fix != document.end() && fix->is_object()) {
    if (const auto effects = fix->find("effects"); effects != fix->end() && effects->is_array())
      for (const nlohmann::json& effect : *effects)
        if (effect.is_object())
          link.effects += (link.effects.empty() ? "" : ", ") + json_text(effect, "type") + " on " + json_text(effect, "on");
  }
  return link;
}

// Every diagnosis page under `root` (see write_html_report), by case name.
std::vector<DiagnosisLink> find_diagnoses(const fs::path& root, const fs::path& report_directory) {
  std::vector<DiagnosisLink> links;
  std::error_code ec;
  if (root.empty() || !fs::is_directory(root, ec)) return links;
  std::vector<fs::path> pages;
  if (is_diagnosis_page(root)) {
    pages.push_back(root);
  } else {
    fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      std::error_code entry_ec;
      if (!it->is_directory(entry_ec)) continue;
      const std::string name = it->path().filename().string();
      if (name.empty() || name.front() == '.') { // staging directories, hidden ones
        it.disable_recursion_pending();
        continue;
      }
      if (is_diagnosis_page(it->path())) {
        pages.push_back(it->path());
        it.disable_recursion_pending();
      } else if (it.depth() >= 5) {
        it.disable_recursion_pending();
      }
    }
  }
  for (const fs::path& page : pages) links.push_back(read_diagnosis_link(page, root, report_directory));
  std::stable_sort(links.begin(), links.end(), [](const DiagnosisLink& a, const DiagnosisLink& b) {
    return std::tie(a.case_name, a.href) < std::tie(b.case_name, b.href);
  });
  return links;
}

std::string diagnoses_section(const std::vector<DiagnosisLink>& diagnoses) {
  if (diagnoses.empty()) return {};
  std::string html = "<h2>Diagnoses</h2>\n<p>Pages of <code>cvs diagnose</code>: where a case fails against its "
                     "measured curves, which effect of the library is missing, and the fix.</p>\n<table>\n";
  html += header_row({"Case", "Verdict", "Rating before \u2192 after", "Noise floor", "Effects found", "Reason"});
  for (const DiagnosisLink& d : diagnoses) {
    const std::string name = or_dash(d.case_name);
    html += "<tr><td>" + (d.href.empty() ? html_escape(name) : link(d.href, name)) + "</td>";
    if (!d.error.empty()) {
      html += "<td colspan=\"5\" class=\"notice\">" + html_escape(d.error) + "</td></tr>\n";
      continue;
    }
    const std::string verdict_class =
        d.verdict == "explained" ? "status-passed" : d.verdict == "unexplained" ? "notice" : "";
    html += "<td><span class=\"" + verdict_class + "\">" + html_escape(or_dash(d.verdict)) + "</span></td>" +
            td_num(rating(d.rating_before) + " \u2192 " + rating(d.rating_after)) +
            td_num(rating(d.noise_floor) + " \u00b1 " + rating(d.noise_floor_tolerance)) +
            td(d.effects.empty() ? "none" : d.effects) + td(or_dash(d.reason)) + "</tr>\n";
  }
  html += "</table>\n";
  return html;
}

// ---------------------------------------------------------------------------------------------
// index.html

// "; N simulated curves (no measurements)" for a case that plots some, else nothing.
std::string simulated_curves_note(const CasePlan& plan) {
  const std::size_t count = plan.simulated_curves.size();
  if (count == 0) return {};
  return "; " + std::to_string(count) + " simulated curve" + (count == 1 ? "" : "s") + " (no measurements)";
}

std::string index_page(const std::vector<CasePlan>& plans, const std::vector<DiagnosisLink>& diagnoses) {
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
                "; no curve comparisons" + simulated_curves_note(*row.plan) + "</td></tr>\n";
        break;
      default:
        html += "<tr>" + case_cell + td(comparison_name(*row.curve)) + metric_cells(*row.curve) + "</tr>\n";
    }
  }
  html += "</table>\n";
  html += diagnoses_section(diagnoses);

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

// ---------------------------------------------------------------------------------------------
// cases/<case>.html

std::string plot_html(const Plot& plot, const std::string& alt, int height = 600) {
  if (!plot.file.empty())
    return "<p><img class=\"plot\" src=\"../" + html_escape(plot.file) + "\" alt=\"" + html_escape(alt) +
           "\" width=\"900\" height=\"" + std::to_string(height) + "\"></p>\n";
  return "<p class=\"notice\">No plot: " + html_escape(plot.error) + "</p>\n";
}

std::string curve_details(const CurvePlan& plan) {
  const CurveComparison& curve = *plan.curve;
  const CurveScore& score = curve.score;
  const Iso18571Rating& r = score.iso18571;
  std::string html = "<h3>" + html_escape(or_dash(comparison_name(curve))) + "</h3>\n";
  html += "<p>Measured: <span class=\"mono\">" + html_escape(or_dash(curve.measured_source)) + "</span>; unit " +
          html_escape(or_dash(curve.unit)) + "; " + (curve.cfc > 0 ? "CFC " + html_escape(number(curve.cfc)) : "unfiltered") +
          "; weight " + html_escape(number(curve.weight)) + ".</p>\n";
  if (!curve.against.empty()) {
    // The abscissa of the plot, and where the measured one comes from.
    const std::string unit = curve.against_unit.empty() ? std::string() : " (" + curve.against_unit + ")";
    html += "<p>Plotted against <span class=\"mono\">" + html_escape(curve.against) + "</span>" + html_escape(unit);
    if (curve.measured_against_simulated)
      html += ", the simulated abscissa unfiltered; <span class=\"notice\">the measured data have no abscissa, so the "
              "measured curve is drawn against the simulated one</span> (<span class=\"mono\">" +
              html_escape(curve.against_source) + "</span>)";
    else if (!curve.against_source.empty())
      html += ", the simulated abscissa unfiltered; the measured abscissa from <span class=\"mono\">" +
              html_escape(curve.against_source) + "</span>";
    html += ". The ISO/TS 18571 rating and the metrics are taken over time.</p>\n";
  }
  if (!curve.error.empty())
    html += "<p class=\"notice\">Not compared: " + html_escape(curve.error) + "</p>\n";
  html += plot_html(plan.overlay, "measured and simulated " + comparison_name(curve), overlay_svg_height(curve));
  if (!curve.error.empty()) return html;

  const double interval = score.samples > 1 ? (score.end - score.start) / static_cast<double>(score.samples - 1) : 0.0;
  html += "<table class=\"keys\">\n";
  html += key_row("ISO/TS 18571 overall R", html_escape(rating(r.overall)) + " <span class=\"" + grade_class(r.grade) +
                                                "\">" + html_escape(or_dash(r.grade)) + "</span>");
  html += key_row("Corridor Z", html_escape(rating(r.corridor)));
  html += key_row("Phase EP", html_escape(rating(r.phase)));
  html += key_row("Magnitude EM", html_escape(rating(r.magnitude)));
  html += key_row("Slope ES", html_escape(rating(r.slope)));
  html += key_row("Phase shift", html_escape(std::to_string(r.phase_shift_samples) + " samples (" +
                                             signed_milliseconds(r.phase_shift_samples * interval) + ")"));
  html += key_row("Peak error", html_escape(percent(score.peak_error)));
  html += key_row("Time-of-peak error", html_escape(signed_milliseconds(score.time_of_peak_error)));
  html += key_row("Sprague & Geers M / P / C",
                  html_escape(number(score.sprague_geers.magnitude) + " / " + number(score.sprague_geers.phase) + " / " +
                              number(score.sprague_geers.comprehensive)));
  html += key_row("Normalised RMS error", html_escape(unsigned_percent(score.normalized_rms_error)));
  html += key_row("Scored range", html_escape(milliseconds(score.start) + " to " + milliseconds(score.end) + ", " +
                                              std::to_string(score.samples) + " samples"));
  html += "</table>\n";
  return html;
}

// The simulated curves without measurements: each one's plot, or why there is none.
std::string simulated_curves_section(const CasePlan& plan) {
  if (plan.simulated_curves.empty()) return {};
  std::string html = "<h2>Simulated curves (no measurements)</h2>\n";
  html += "<p>Drawn from the results, unfiltered; there is no measured curve to compare them with.</p>\n";
  for (const SimulatedCurvePlan& simulated : plan.simulated_curves) {
    const CurvePlot& curve = *simulated.curve;
    html += "<h3>" + html_escape(or_dash(curve_plot_name(curve))) + "</h3>\n";
    if (!curve.error.empty()) {
      html += "<p class=\"notice\">Not plotted: " + html_escape(curve.error) + "</p>\n";
      continue;
    }
    html += plot_html(simulated.plot, "simulated " + curve_plot_name(curve));
  }
  return html;
}

std::string case_page(const CasePlan& plan) {
  const CaseValidation& v = *plan.validation;
  std::string html = page_start(v.case_name + " \u2014 CVS validation");
  html += "<p><a href=\"../index.html\">\u2190 all cases</a></p>\n";
  html += "<h1>" + html_escape(or_dash(v.case_name)) + "</h1>\n";
  if (v.succeeded)
    html += "<p>Status: <span class=\"status-passed\">passed</span></p>\n";
  else
    html += "<p class=\"failed\">Status: <span class=\"status-failed\">FAILED</span>: " + html_escape(or_dash(v.error)) +
            "</p>\n";

  if (!v.warnings.empty()) {
    html += "<h2>Warnings and messages</h2>\n<ul class=\"messages\">\n";
    for (const std::string& warning : v.warnings) html += "<li>" + html_escape(warning) + "</li>\n";
    html += "</ul>\n";
  }

  if (!plan.curves.empty()) {
    const auto order = curves_worst_first(plan);
    html += "<h2>Curve comparisons, worst first</h2>\n<table>\n";
    html += header_row({"Channel", "ISO 18571 overall", "Grade", "Corridor", "Phase", "Magnitude", "Slope", "Peak error",
                        "Time-of-peak error"});
    for (const CurvePlan* curve : order)
      html += "<tr>" + td(comparison_name(*curve->curve)) + metric_cells(*curve->curve) + "</tr>\n";
    html += "</table>\n";
    for (const CurvePlan* curve : order) html += curve_details(*curve);
  }
  html += simulated_curves_section(plan);

  if (!v.scalars.empty()) {
    html += "<h2>Scalar comparisons</h2>\n<table>\n";
    html += header_row({"Scalar", "Measured source", "Measured", "Uncertainty", "Simulated", "Unit", "Relative error"});
    for (const ScalarComparison& scalar : v.scalars) {
      html += "<tr>" + td(scalar.name) + "<td class=\"mono\">" + html_escape(or_dash(scalar.measured_source)) + "</td>";
      if (!scalar.error.empty())
        html += "<td colspan=\"5\" class=\"notice\">not compared: " + html_escape(scalar.error) + "</td>";
      else
        html += td_num(number(scalar.measured)) + td_num(uncertainty_text(scalar)) + td_num(number(scalar.simulated)) +
                td(scalar.unit) + td_num(percent(scalar.relative_error));
      html += "</tr>\n";
    }
    html += "</table>\n";
  }

  if (!v.injuries.empty()) {
    html += "<h2>Injury criteria</h2>\n<table>\n";
    html += header_row({"Channel (g)", "HIC15", "HIC15 t1", "HIC15 t2", "HIC36", "HIC36 t1", "HIC36 t2",
                        "Severity index", "3 ms clip (cumulative)", "3 ms clip (single peak)"});
    for (const InjuryEvaluation& injury : v.injuries) {
      const InjurySummary& s = injury.summary;
      html += "<tr>" + td(injury.channel) + td_num(number(s.hic15.value)) + td_num(milliseconds(s.hic15.t1)) +
              td_num(milliseconds(s.hic15.t2)) + td_num(number(s.hic36.value)) + td_num(milliseconds(s.hic36.t1)) +
              td_num(milliseconds(s.hic36.t2)) + td_num(number(s.severity_index)) +
              td_num(number(s.three_ms_clip) + " g") + td_num(number(s.three_ms_clip_single) + " g") + "</tr>\n";
    }
    html += "</table>\n";
  }

  if (!plan.trends.empty()) {
    html += "<h2>Rating history</h2>\n";
    for (const TrendPlan& trend : plan.trends) {
      html += "<h3>" + html_escape(or_dash(trend.channel)) + "</h3>\n";
      html += plot_html(trend.plot, "ISO/TS 18571 rating history of " + trend.channel);
      html += "<table>\n" + header_row({"Code version", "Created (UTC)", "ISO 18571 overall", "Grade"});
      for (const HistoryPoint& point : *trend.points)
        html += "<tr>" + td(or_dash(point.code_version)) + td(or_dash(point.created_utc)) +
                td_num(rating(point.overall)) +
                (std::isfinite(point.overall) ? td_grade(iso18571_grade(point.overall)) : td(dash)) + "</tr>\n";
      html += "</table>\n";
    }
  }

  const SolverStatistics& solver = v.solver;
  std::string effects;
  for (const std::string& effect : v.effects) effects += (effects.empty() ? "" : ", ") + effect;
  html += "<h2>Provenance</h2>\n<table class=\"keys\">\n";
  html += key_row("Case file", mono(v.case_file.string()));
  html += key_row("Case SHA-256", mono(v.case_sha256));
  html += key_row("Code version", mono(v.code_version));
  html += key_row("Results file", mono(v.results_file.string()));
  html += key_row("Effects", html_escape(effects.empty() ? "none" : effects));
  html += key_row("Solver method", html_escape(or_dash(solver.method)));
  html += key_row("Tolerances (relative / absolute)",
                  html_escape(number(solver.relative_tolerance) + " / " + number(solver.absolute_tolerance)));
  html += key_row("Steps", html_escape(std::to_string(solver.steps)));
  html += key_row(solver.method == "quasi_static" ? "Newton iterations (KINSOL)" : "Right-hand side evaluations",
                  html_escape(std::to_string(solver.rhs_evaluations)));
  html += key_row("Events", html_escape(std::to_string(solver.events)));
  html += key_row("Reinitialisations", html_escape(std::to_string(solver.reinitializations)));
  html += key_row("Solver wall time", html_escape(wall_time(solver.wall_seconds)));
  html += key_row("Case wall time", html_escape(wall_time(v.wall_seconds)));
  html += "</table>\n";
  html += page_end();
  return html;
}

// ---------------------------------------------------------------------------------------------
// Publishing.

// A manifest entry this generator may remove: relative, under cases/ or plots/, no "." or "..".
bool removable(const std::string& entry) {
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
                       const fs::path& diagnosis_root) {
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
    html_page::write_text(staging.path() / plan.page, case_page(plan), "write_html_report");
    files.push_back(plan.page);
  }
  html_page::write_text(staging.path() / "index.html", index_page(plans, find_diagnoses(diagnosis_root, report_directory)),
                        "write_html_report");
  files.push_back("index.html");

  html_page::publish(staging.path(), report_directory, files, manifest_name,
                     "# files of the last CVS validation report (write_html_report); do not edit", removable);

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
