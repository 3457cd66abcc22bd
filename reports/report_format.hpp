// What the pages of the validation report (reports/html_report.hpp) share: the page head with its
// style sheet, the text of its numbers (plain text; html_escape is applied where it is emitted),
// the names of what a comparison or a plot shows, and the table cells of a curve, a scalar and a
// case's status.
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "reports/html_page.hpp"

#include <string>

namespace cvs::validation_report {

// <!DOCTYPE html> up to <body>, with the report's style sheet.
std::string page_start(const std::string& title);

std::string number(double value);                // "%.5g"; a dash when not finite (as all below)
std::string percent(double fraction);            // 0.071 as "+7.1 %"
std::string milliseconds(double seconds);        // "12.34 ms"
std::string signed_milliseconds(double seconds); // "+12.34 ms"
std::string wall_time(double seconds);           // "0.250 s"

// <a href="href">text</a>, both escaped.
std::string link(const std::string& href, const std::string& text);

// What a comparison compares: its channel, and "against <channel>" when it is plotted against one.
std::string comparison_name(const CurveComparison& curve);
// What a simulated curve shows: its channel, and "against <channel>" when it is drawn against one.
std::string curve_plot_name(const CurvePlot& curve);
// Whether the comparison was made and has a finite overall rating.
bool rated(const CurveComparison& curve);

// The metric cells of a curve after its channel cell: overall, grade, corridor, phase, magnitude,
// slope, peak error, time-of-peak error (8 cells), or one cell saying why it was not compared.
std::string metric_cells(const CurveComparison& curve);
// "±2" for a scalar's known uncertainty, else "unknown".
std::string uncertainty_text(const ScalarComparison& scalar);
// "passed" or "FAILED", coloured.
std::string status_html(const CaseValidation& validation);

} // namespace cvs::validation_report
