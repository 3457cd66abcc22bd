#include "reports/diagnosis_search_section.hpp"

#include "reports/diagnosis_page_format.hpp"
#include "reports/html_page.hpp"
#include "reports/text_escape.hpp"

#include <algorithm>
#include <cmath>

namespace cvs::diagnosis_report {

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

std::string parameters_html(const CandidateDiagnosis& candidate) {
  if (candidate.parameters.empty()) return dash;
  std::string html = "<ul class=\"compact\">";
  for (const ParameterEstimate& p : candidate.parameters) {
    std::string text = or_dash(p.name) + " = " + number(p.value);
    if (p.fitted && std::isfinite(p.uncertainty)) text += " \u00b1 " + number(p.uncertainty);
    if (!p.unit.empty()) text += " " + p.unit;
    html += "<li>" + html_escape(text);
    if (!p.fitted) html += " <span class=\"notice\">(fixed)</span>";
    if (p.at_bound) html += " <span class=\"at-bound\">(at bound)</span>";
    html += "</li>";
  }
  return html + "</ul>";
}

std::string rating_html(const CandidateDiagnosis& candidate) {
  std::string html = html_escape(rating_change(candidate.rating_before, candidate.rating_after));
  if (!candidate.channels.empty()) {
    html += "<ul class=\"plain\">";
    for (const ChannelChange& change : candidate.channels)
      html += "<li>" + html_escape(or_dash(change.channel) + ": " + rating_change(change.rating_before, change.rating_after)) +
              "</li>";
    html += "</ul>";
  }
  return html;
}

std::string search_section(const DiagnosisSearch& search) {
  std::string html = "<h3>Depth " + std::to_string(search.depth) + "</h3>\n";
  std::string before;
  for (const std::string& effect : search.enabled_before) before += (before.empty() ? "" : ", ") + effect;
  html += "<p>Effects already enabled: " + html_escape(before.empty() ? "none (the baseline model)" : before) +
          "; rating before this search " + html_escape(rating(search.rating_before)) + ".</p>\n";
  html += verdict_box(search.verdict, search.reason);
  if (search.candidates.empty()) {
    html += "<p>No candidate effect applies to the compared channels.</p>\n";
    return html;
  }
  // Best first as the diagnosis ranked them; the candidates that could not be fitted at the end.
  std::vector<const CandidateDiagnosis*> order;
  for (const CandidateDiagnosis& candidate : search.candidates) order.push_back(&candidate);
  std::stable_partition(order.begin(), order.end(), [](const CandidateDiagnosis* c) { return c->error.empty(); });

  html += "<p>Ranked by Schwarz's information criterion (BIC: the residual's fit, less a charge per fitted parameter); "
          "an effect adds a mechanism, a parameter corrects a model value. Only the leading candidates are rated with "
          "ISO/TS 18571. A <em>screened</em> candidate was stopped after one Levenberg\u2013Marquardt iteration, as even twice "
          "its first gain would leave it far behind the best: its BIC is an upper bound of what a full fit would reach.</p>\n";
  html += "<table>\n" + header_row({"Rank", "Effect or correction", "Kind", "On", "Parameters (\u00b1 uncertainty)",
                                    "Rating before \u2192 after", "BIC", "F statistic", "Claimed", "Evidence"});
  for (std::size_t k = 0; k < order.size(); ++k) {
    const CandidateDiagnosis& c = *order[k];
    const bool failed = !c.error.empty();
    html += std::string(failed ? "<tr class=\"greyed\">" : c.claimed ? "<tr class=\"claimed\">" : "<tr>") +
            td_num(std::to_string(k + 1)) + td(or_dash(c.effect)) + td(c.correction ? "parameter" : "effect") + td(or_dash(c.on));
    if (failed) {
      html += "<td colspan=\"6\">not fitted: " + html_escape(c.error) + "</td>";
    } else {
      html += "<td class=\"parameters\">" + parameters_html(c) + "</td><td class=\"rating\">" +
              (std::isfinite(c.rating_after) ? rating_html(c) : std::string("not rated")) + "</td>" +
              td_num(format("%.1f", c.information_criterion) + (c.screened ? " (screened)" : "")) + td_num(f_statistic(c.f_statistic)) +
              (c.claimed ? std::string("<td class=\"yes\">yes</td>") : std::string("<td>no</td>"));
      if (c.evidence.empty()) {
        html += td(dash);
      } else {
        // The first lines in view, the rest folded (a plain <details>, no script).
        constexpr std::size_t shown = 3;
        const auto list = [&](std::size_t from, std::size_t to) {
          std::string items = "<ul class=\"compact\">";
          for (std::size_t k = from; k < to; ++k) items += "<li>" + html_escape(c.evidence[k]) + "</li>";
          return items + "</ul>";
        };
        const std::size_t count = c.evidence.size();
        const std::size_t first = count <= shown + 1 ? count : shown;
        html += "<td class=\"evidence\">" + list(0, first);
        if (first < count)
          html += "<details><summary>" + std::to_string(count - first) + " more</summary>" + list(first, count) +
                  "</details>";
        html += "</td>";
      }
    }
    html += "</tr>\n";
  }
  html += "</table>\n";
  return html;
}

} // namespace

std::string search_sections(const Diagnosis& d) {
  std::string html = "<h2>Which effect is missing</h2>\n";
  html += "<p>Every candidate (an effect of the library on an element it can attach to) was fitted to the measured "
          "curves; a candidate is claimed only when it brings the rating to the noise floor with a significant fall "
          "of the residual (F test). Candidates that could not be fitted or do not touch the compared channels are "
          "greyed.</p>\n";
  if (d.searches.empty()) html += "<p>No search was made.</p>\n";
  for (const DiagnosisSearch& search : d.searches) html += search_section(search);
  return html;
}

} // namespace cvs::diagnosis_report
