#include "reports/html_page.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/text_escape.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <system_error>

namespace cvs::html_page {

namespace fs = std::filesystem;

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string rating(double value) { return std::isfinite(value) ? format("%.3f", value) : dash; }

std::string unsigned_percent(double fraction) {
  return std::isfinite(fraction) ? format("%.1f %%", 100.0 * fraction) : dash;
}

std::string or_dash(const std::string& text) { return text.empty() ? dash : text; }

void take_failure(Plot& plot, const std::filesystem::path& staging, const std::map<std::filesystem::path, std::string>& failures) {
  if (plot.file.empty()) return;
  const auto found = failures.find(std::filesystem::absolute(staging / plot.file));
  if (found == failures.end()) return;
  plot.error = found->second;
  plot.file.clear();
}

std::string grade_class(const std::string& grade) {
  if (grade == "excellent" || grade == "good" || grade == "fair" || grade == "poor") return "grade grade-" + grade;
  return "grade";
}

std::string td(const std::string& text) { return "<td>" + html_escape(text) + "</td>"; }
std::string td_num(const std::string& text) { return "<td class=\"num\">" + html_escape(text) + "</td>"; }
std::string td_grade(const std::string& grade) {
  return "<td class=\"" + grade_class(grade) + "\">" + html_escape(or_dash(grade)) + "</td>";
}
std::string mono(const std::string& text) { return "<span class=\"mono\">" + html_escape(or_dash(text)) + "</span>"; }
std::string header_row(std::initializer_list<const char*> names) {
  std::string row = "<tr>";
  for (const char* name : names) row += std::string("<th>") + name + "</th>";
  return row + "</tr>\n";
}
std::string key_row(const std::string& key, const std::string& value_html) {
  return "<tr><th>" + html_escape(key) + "</th><td>" + value_html + "</td></tr>\n";
}

const char* const table_style = R"(table { border-collapse: collapse; margin: 0.5em 0 1em 0; }
th, td { border: 1px solid #c8c8c8; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.keys th { text-align: left; font-weight: normal; background: #f7f7f7; }
code, .mono { font-family: monospace; word-break: break-all; }
.grade { font-weight: bold; }
.grade-excellent { background: #c9ebc4; color: #14521a; }
.grade-good { background: #e0f1c0; color: #3b5a0a; }
.grade-fair { background: #fbe6b0; color: #7a4d00; }
.grade-poor { background: #f6c3bd; color: #8a1408; }
)";

std::string page_start(const std::string& title, const std::string& style_sheet) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title) +
         "</title>\n<style>" + style_sheet + "</style>\n</head>\n<body>\n";
}

const char* page_end() { return "</body>\n</html>\n"; }

std::string slug_of(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '_' || c == '.';
    out += plain ? c : '_';
  }
  if (out.size() > 80) out.resize(80);
  if (out.empty()) out = "unnamed";
  if (out.front() == '.') out.front() = '_'; // neither hidden nor "." or ".."
  return out;
}

std::string UniqueNames::take(std::string_view text) {
  const auto lower = [](std::string name) {
    for (char& c : name)
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return name;
  };
  const std::string base = slug_of(text);
  std::string name = base;
  for (int k = 2; !used_.insert(lower(name)).second; ++k) name = base + "-" + std::to_string(k);
  return name;
}

std::vector<std::string> read_manifest(const fs::path& file) {
  std::vector<std::string> entries;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() != '#') entries.push_back(line);
  return entries;
}

void publish(const fs::path& staging, const fs::path& directory, const std::vector<std::string>& files,
             const std::string& manifest_name, const std::string& comment,
             bool (*removable)(const std::string& entry)) {
  const std::vector<std::string> previous = read_manifest(directory / manifest_name);
  for (const std::string& file : files) {
    const fs::path destination = directory / file;
    fs::create_directories(destination.parent_path());
    fs::rename(staging / file, destination);
  }
  std::string manifest = comment + "\n";
  for (const std::string& file : files) manifest += file + "\n";
  write_file_atomically(directory / manifest_name, manifest);

  const std::set<std::string> current(files.begin(), files.end());
  for (const std::string& entry : previous) {
    if (current.count(entry) || !removable(entry)) continue;
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(directory / entry, ec))) fs::remove(directory / entry, ec);
  }
}

} // namespace cvs::html_page
