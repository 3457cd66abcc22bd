#include "reports/report_diagnoses_section.hpp"

#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "reports/html_page.hpp"
#include "reports/report_format.hpp"
#include "reports/text_escape.hpp"

#include <algorithm>
#include <system_error>
#include <tuple>
#include <utility>

namespace cvs::validation_report {

namespace fs = std::filesystem;

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

// A diagnosis page as index.html links it.
struct DiagnosisLink {
  const DiagnosisSummary* summary = nullptr;
  std::string href; // relative to the report directory, percent-encoded; empty when none could be made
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

// The links to the pages, by case name, then link.
std::vector<DiagnosisLink> links_to(const std::vector<DiagnosisSummary>& summaries, const fs::path& report_directory) {
  std::vector<DiagnosisLink> links;
  for (const DiagnosisSummary& summary : summaries) {
    DiagnosisLink entry{&summary, {}};
    std::error_code ec;
    const fs::path href = fs::relative(summary.page / "index.html", report_directory, ec);
    if (!ec && !href.empty() && !href.is_absolute()) entry.href = url_path(href);
    links.push_back(std::move(entry));
  }
  std::stable_sort(links.begin(), links.end(), [](const DiagnosisLink& a, const DiagnosisLink& b) {
    return std::tie(a.summary->case_name, a.href) < std::tie(b.summary->case_name, b.href);
  });
  return links;
}

} // namespace

std::string diagnoses_section(const std::vector<DiagnosisSummary>& summaries, const fs::path& report_directory) {
  if (summaries.empty()) return {};
  const std::vector<DiagnosisLink> diagnoses = links_to(summaries, report_directory);
  std::string html = "<h2>Diagnoses</h2>\n<p>Pages of <code>cvs diagnose</code>: where a case fails against its "
                     "measured curves, which effect of the library is missing, and the fix.</p>\n<table>\n";
  html += header_row({"Case", "Verdict", "Rating before \u2192 after", "Noise floor", "Effects found", "Reason"});
  for (const DiagnosisLink& d : diagnoses) {
    const DiagnosisSummary& s = *d.summary;
    const std::string name = or_dash(s.case_name);
    html += "<tr><td>" + (d.href.empty() ? html_escape(name) : link(d.href, name)) + "</td>";
    if (!s.error.empty()) {
      html += "<td colspan=\"5\" class=\"notice\">" + html_escape(s.error) + "</td></tr>\n";
      continue;
    }
    const std::string verdict_class =
        verdict_reaches_floor(s.verdict) ? "status-passed" : s.verdict == "unexplained" ? "notice" : "";
    html += "<td><span class=\"" + verdict_class + "\">" + html_escape(or_dash(s.verdict)) + "</span></td>" +
            td_num(rating(s.rating_before) + " \u2192 " + rating(s.rating_after)) +
            td_num(rating(s.noise_floor) + " \u00b1 " + rating(s.noise_floor_tolerance)) +
            td(s.effects.empty() ? "none" : s.effects) + td(or_dash(s.reason)) + "</tr>\n";
  }
  html += "</table>\n";
  return html;
}

} // namespace cvs::validation_report
