#include "reports/diagnosis_page_format.hpp"

#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "reports/text_escape.hpp"

#include <cmath>

namespace cvs::diagnosis_report {

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

const std::string style_sheet = std::string(R"(
body { font-family: sans-serif; font-size: 14px; margin: 1.5em 2em; color: #1a1a1a; background: #ffffff; max-width: 1200px; }
h1 { font-size: 1.6em; margin-bottom: 0.3em; }
h2 { font-size: 1.3em; margin-top: 1.8em; border-bottom: 1px solid #c8c8c8; }
h3 { font-size: 1.1em; margin-top: 1.5em; }
h4 { font-size: 1.0em; margin-top: 1.2em; }
)") + html_page::table_style +
                              R"(.verdict { border: 2px solid; border-radius: 4px; padding: 0.7em 1em; margin: 0.8em 0 1.2em 0; font-size: 1.05em; }
.verdict-explained { background: #e3f4e0; border-color: #3f8f45; }
.verdict-unexplained { background: #fdf0d2; border-color: #c68a00; }
.verdict .word { font-weight: bold; text-transform: uppercase; letter-spacing: 0.04em; }
tr.claimed td { background: #eaf6e7; }
tr.greyed td { color: #8a8a8a; background: #f6f6f6; }
.yes { color: #1f6e25; font-weight: bold; }
.notice { color: #7a4d00; }
.error { color: #8a1408; font-family: monospace; white-space: pre-wrap; }
.at-bound { color: #8a1408; font-weight: bold; }
ul.compact { margin: 0; padding-left: 1.2em; }
ul.plain { margin: 0.2em 0 0 0; padding-left: 0; list-style: none; font-size: 0.92em; }
td.rating { white-space: nowrap; font-variant-numeric: tabular-nums; }
td.evidence { min-width: 22em; }
td.parameters { min-width: 16em; }
details summary { cursor: pointer; color: #1f5fa8; }
img.plot { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
pre.fix { background: #f5f7fa; border: 1px solid #c8d2e0; padding: 0.8em 1em; overflow-x: auto; }
pre.lead { background: #fbf7ee; border: 1px dashed #c68a00; padding: 0.8em 1em; overflow-x: auto; }
)";


} // namespace

std::string page_start(const std::string& title) { return html_page::page_start(title, style_sheet); }

std::string number(double value) { return std::isfinite(value) ? format("%.4g", value) : dash; }
std::string ms(double seconds) { return std::isfinite(seconds) ? format("%.2f", 1e3 * seconds) : dash; }
std::string signed_ms(double seconds) { return std::isfinite(seconds) ? format("%+.2f", 1e3 * seconds) : dash; }
std::string with_unit(const std::string& value, const std::string& unit) {
  return unit.empty() || value == dash ? value : value + " " + unit;
}
std::string f_statistic(double value) {
  if (std::isnan(value)) return dash;
  if (std::isinf(value)) return value > 0 ? "\u221e" : "\u2212\u221e";
  return format("%.3g", value);
}
std::string rating_change(double before, double after) { return rating(before) + " \u2192 " + rating(after); }

std::string plot_html(const Plot& plot, const std::string& alt, int height) {
  if (!plot.file.empty())
    return "<p><img class=\"plot\" src=\"" + html_escape(plot.file) + "\" alt=\"" + html_escape(alt) +
           "\" width=\"900\" height=\"" + std::to_string(height) + "\"></p>\n";
  return "<p class=\"notice\">No plot: " + html_escape(or_dash(plot.error)) + "</p>\n";
}

std::string verdict_box(const std::string& verdict, const std::string& reason) {
  const std::string css = verdict_reaches_floor(verdict) ? "verdict verdict-explained" : "verdict verdict-unexplained";
  return "<div class=\"" + css + "\"><span class=\"word\">" + html_escape(or_dash(verdict)) + "</span>: " +
         html_escape(or_dash(reason)) + "</div>\n";
}

} // namespace cvs::diagnosis_report
