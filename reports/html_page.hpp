// What the static HTML pages of the reports share: the validation report (reports/html_report.hpp)
// and the diagnosis pages (reports/diagnosis_page.hpp). Formatting helpers return plain text;
// the HTML building blocks escape what they are given as text (html_escape) and take HTML only
// where a parameter says so. Publishing moves a staged page set into place under a manifest.
#pragma once

#include <exception>
#include <filesystem>
#include <map>
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace cvs::html_page {

inline constexpr const char* dash = "\u2014"; // what a page shows for a missing value

// ---------------------------------------------------------------------------------------------
// Formatting (plain text).

// `value` through snprintf with `pattern` (which takes one double).
std::string format(const char* pattern, double value);
// "0.873"; a dash when not finite.
std::string rating(double value);
// 0.123 as "12.3 %"; a dash when not finite.
std::string unsigned_percent(double fraction);
// `text`, or a dash when it is empty.
std::string or_dash(const std::string& text);
// The CSS classes of an ISO/TS 18571 grade: "grade grade-<grade>" for the four grades, else "grade".
std::string grade_class(const std::string& grade);

// ---------------------------------------------------------------------------------------------
// HTML building blocks.

std::string td(const std::string& text);            // <td>text</td>
std::string td_num(const std::string& text);        // a right-aligned number cell
std::string td_grade(const std::string& grade);     // a grade cell coloured by grade_class
std::string mono(const std::string& text);          // <span class="mono">, a dash when empty
std::string header_row(std::initializer_list<const char*> names); // names are HTML
std::string key_row(const std::string& key, const std::string& value_html);

// The style rules of tables, numbers, code and grades both page sets use (a part of a style sheet).
extern const char* const table_style;

// <!DOCTYPE html> up to <body>, with the escaped `title` and `style_sheet` inline.
std::string page_start(const std::string& title, const std::string& style_sheet);
const char* page_end(); // </body></html>

// ---------------------------------------------------------------------------------------------
// File names.

// `text` reduced to [A-Za-z0-9._-] (others become '_'), at most 80 characters, never empty,
// hidden, "." or "..".
std::string slug_of(std::string_view text);

// Unique slugs, compared without case so that case-insensitive file systems do not merge them:
// the second "a" becomes "a-2".
class UniqueNames {
public:
  std::string take(std::string_view text);

private:
  std::set<std::string> used_;
};

// ---------------------------------------------------------------------------------------------
// Plots and publishing.

struct Plot {
  std::string file;  // relative to the page set's directory, e.g. "plots/overlay-x.svg"; empty when there is no plot
  std::string error; // why the plot is missing
};

// Runs `function(staging / file)`; a failure becomes the plot's error instead of ending the pages.
template <typename Draw>
Plot draw(const std::filesystem::path& staging, const std::string& file, Draw&& function) {
  Plot plot;
  try {
    function(staging / file);
    plot.file = file;
  } catch (const std::exception& error) {
    plot.error = error.what();
  }
  return plot;
}

// A plot whose SVG a gnuplot batch (reports/gnuplot_plot.hpp) could not draw takes its error
// instead of its file; `failures` maps absolute SVG paths to messages.
void take_failure(Plot& plot, const std::filesystem::path& staging, const std::map<std::filesystem::path, std::string>& failures);

// The files a manifest lists (publish), relative to its directory; none when it is missing.
std::vector<std::string> read_manifest(const std::filesystem::path& file);

// Renames each of `files` (paths relative to both directories) from `staging` into `directory`, in
// the given order, creating their parent directories; then writes the manifest
// directory/manifest_name atomically (`comment`, a "# ..." line, then the files, one a line); then
// removes the regular files (not links) the previous manifest listed that `files` does not hold and
// that `removable` accepts. Throws std::filesystem::filesystem_error when a rename fails.
void publish(const std::filesystem::path& staging, const std::filesystem::path& directory,
             const std::vector<std::string>& files, const std::string& manifest_name, const std::string& comment,
             bool (*removable)(const std::string& entry));

} // namespace cvs::html_page
