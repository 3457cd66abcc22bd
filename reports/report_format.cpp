#include "reports/report_format.hpp"

#include "reports/text_escape.hpp"

#include <cmath>

namespace cvs::validation_report {

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

const std::string style_sheet = std::string(R"(
body { font-family: sans-serif; font-size: 14px; margin: 1.5em 2em; color: #1a1a1a; background: #ffffff; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #c8c8c8; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
)") + html_page::table_style +
                              R"(.failed { background: #fde3e0; }
.status-failed { color: #b0170a; font-weight: bold; }
.status-passed { color: #1f6e25; font-weight: bold; }
.status-stopped { color: #9a5b00; font-weight: bold; }
.notice { color: #7a4d00; }
.count { font-size: 1.1em; font-weight: bold; }
img.plot { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
ul.messages li { font-family: monospace; white-space: pre-wrap; }
)";

} // namespace

std::string page_start(const std::string& title) { return html_page::page_start(title, style_sheet); }

std::string number(double value) { return std::isfinite(value) ? format("%.5g", value) : dash; }
std::string percent(double fraction) {
  return std::isfinite(fraction) ? format("%+.1f %%", 100.0 * fraction) : dash;
}
std::string milliseconds(double seconds) { return std::isfinite(seconds) ? format("%.2f ms", 1e3 * seconds) : dash; }
std::string signed_milliseconds(double seconds) {
  return std::isfinite(seconds) ? format("%+.2f ms", 1e3 * seconds) : dash;
}
std::string wall_time(double seconds) { return std::isfinite(seconds) ? format("%.3f s", seconds) : dash; }

std::string link(const std::string& href, const std::string& text) {
  return "<a href=\"" + html_escape(href) + "\">" + html_escape(text) + "</a>";
}

std::string comparison_name(const CurveComparison& curve) {
  return curve.against.empty() ? curve.channel : curve.channel + " against " + curve.against;
}

std::string curve_plot_name(const CurvePlot& curve) {
  return curve.against.empty() ? curve.channel : curve.channel + " against " + curve.against;
}

bool rated(const CurveComparison& curve) { return curve.error.empty() && std::isfinite(curve.score.iso18571.overall); }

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
  if (!validation.succeeded) return "<span class=\"status-failed\">FAILED</span>";
  // A run that stopped before its end time (its channels end there) is not a pass.
  if (!validation.solver.stopped_early.empty()) return "<span class=\"status-stopped\">stopped early</span>";
  // A run whose physics went wrong: its ratings are shown, not trusted.
  if (!validation.gates.empty()) return "<span class=\"status-stopped\">physics gate tripped</span>";
  return "<span class=\"status-passed\">passed</span>";
}

} // namespace cvs::validation_report
