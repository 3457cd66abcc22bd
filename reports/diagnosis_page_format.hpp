// What the sections of the diagnosis page (reports/diagnosis_page.hpp) share: its page head with
// the style sheet, the text of its numbers (plain text; html_escape is applied where it is
// emitted), a plot's image or why it is missing, and the verdict box.
#pragma once

#include "reports/html_page.hpp"

#include <string>

namespace cvs::diagnosis_report {

// <!DOCTYPE html> up to <body>, with the diagnosis page's style sheet.
std::string page_start(const std::string& title);

std::string number(double value);     // "%.4g"; a dash when not finite
std::string ms(double seconds);        // the time in ms, "%.2f"; a dash when not finite
std::string signed_ms(double seconds); // the same with its sign
std::string with_unit(const std::string& value, const std::string& unit); // "value unit", a dash alone
std::string f_statistic(double value); // "%.3g", ∞ or −∞; a dash for NaN
std::string rating_change(double before, double after); // "0.620 → 0.955"

// The image of `plot` (900 x height pixels), or a notice with its error.
std::string plot_html(const html_page::Plot& plot, const std::string& alt, int height);

// The verdict and its reason in a box coloured by the verdict (explained or not).
std::string verdict_box(const std::string& verdict, const std::string& reason);

} // namespace cvs::diagnosis_report
