#include "reports/diagnosis_page.hpp"

#include "pipeline/diagnosis/diagnose.hpp"
#include "pipeline/diagnosis/diagnosis_json.hpp"
#include "pipeline/files/atomic_file.hpp"
#include "reports/diagnosis_failure_section.hpp"
#include "reports/diagnosis_page_format.hpp"
#include "reports/diagnosis_plan.hpp"
#include "reports/diagnosis_search_section.hpp"
#include "reports/html_page.hpp"
#include "reports/text_escape.hpp"
#include "reports/text_file.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

namespace cvs {

namespace fs = std::filesystem;

namespace {

using namespace html_page;        // what the validation report and the diagnosis pages share
using namespace diagnosis_report; // the diagnosis page's sections

constexpr const char* diagnosis_manifest_name = ".cvs-diagnosis-manifest";

std::string dump_json(const nlohmann::json& json) {
  return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

// A fix exists only for an explained or parameter verdict: claims short of the floor are leads.
bool has_fix(const Diagnosis& d) {
  if (!verdict_offers_fix(d.verdict) || !d.fix.is_object()) return false;
  for (const char* key : {"effects", "parameters"})
    if (const auto entries = d.fix.find(key); entries != d.fix.end() && entries->is_array() && !entries->empty()) return true;
  return false;
}

std::string fix_section(const Diagnosis& d) {
  std::string html = "<h2>The fix</h2>\n";
  if (d.verdict == "nothing_missing") {
    html += "<p>Nothing to fix: the model's residual is already the measurement noise's, so no candidate was fitted.</p>\n";
    return html;
  }
  if (!has_fix(d)) {
    html += "<p>There is no fix to paste: nothing in the effect library, and no correction of a model value (a "
            "segment's weight, a joint's stiffness, a contact's force level, the initial velocity, the record's time "
            "origin), brings the model to the noise floor. The cause is physics outside the library, or several "
            "errors these data cannot tell apart.</p>\n";
    if (d.leads.is_array() && !d.leads.empty()) {
      html += "<p>Leads, not a fix: the claims below mend part of the residual (the rating goes " +
              html_escape(rating_change(d.rating_before, d.rating_after)) +
              ") but leave more than the noise's. Do not paste them without a reason beyond these data.</p>\n";
      html += "<pre class=\"lead\">" + html_escape(dump_json(d.leads)) + "</pre>\n";
    }
    return html;
  }
  const auto corrections = d.fix.find("parameters");
  if (corrections != d.fix.end() && corrections->is_array() && !corrections->empty())
    html += "<p>A model value is off, not a mechanism missing: each <code>\"parameters\"</code> entry gives the "
            "model values it corrects (<code>\"corrected\"</code>: what they were, what they become, in the case's "
            "units; a record time offset corrects the measured record's time origin instead). Change them in the "
            "case or its model and rerun <code>cvs validate</code>.</p>\n";
  const auto effects = d.fix.find("effects");
  if (effects != d.fix.end() && effects->is_array() && !effects->empty())
    html += "<p>Paste the <code>\"effects\"</code> entries into the case's <code>\"effects\"</code> (or add this "
            "member when the case has none) and rerun <code>cvs validate</code>. The values are in the case's units.</p>\n";
  html += "<p>With the fix the rating goes " + html_escape(rating_change(d.rating_before, d.rating_after)) + ".</p>\n";
  const auto alternatives = d.fix.find("alternatives");
  if (alternatives != d.fix.end() && alternatives->is_array() && !alternatives->empty())
    html += "<p><strong>These data cannot tell the fix from its alternatives</strong> (<code>\"alternatives\"</code>: "
            "each fits as well, information criteria within 6). Choose by another test before pasting.</p>\n";
  html += "<pre class=\"fix\">" + html_escape(dump_json(d.fix)) + "</pre>\n";
  return html;
}

std::string effect_name(const EnabledEffect& effect) { return or_dash(effect.type) + " on " + or_dash(effect.on); }

std::string index_page(const Diagnosis& d, const std::vector<ChannelPlan>& plans) {
  const std::string case_name = or_dash(d.case_name);
  std::string html = page_start(case_name + " \u2014 diagnosis: " + or_dash(d.verdict));
  html += "<h1>" + html_escape(case_name) + " \u2014 diagnosis: " + html_escape(or_dash(d.verdict)) + "</h1>\n";
  html += verdict_box(d.verdict, d.reason);

  std::string found;
  for (const EnabledEffect& effect : d.found) found += (found.empty() ? "" : ", ") + effect_name(effect);
  html += "<table class=\"keys\">\n";
  html += key_row("Rating before \u2192 after", "<strong>" + html_escape(rating_change(d.rating_before, d.rating_after)) +
                                                     "</strong> " +
                                                     html_escape(found.empty() ? "(no effect found)" : "with " + found));
  html += key_row("Noise floor \u00b1 tolerance",
                  html_escape(rating(d.noise_floor) + " \u00b1 " + rating(d.noise_floor_tolerance) +
                              " (spread of the noisy copies " + rating(d.noise_floor_spread) +
                              "): the rating a perfect model would reach on these data"));
  html += key_row("Case file", mono(d.case_file.string()));
  html += key_row("Measured data", mono(d.measured_source));
  html += key_row("Code version", mono(d.code_version));
  html += key_row("Jacobians", html_escape(d.jacobian));
  html += key_row("Numerical spread",
                  html_escape(format("%.3g of the noise's residual (the model at half its tolerances against its nominal run)",
                                     d.numerical_spread / std::max(d.noise_objective, 1e-300))) +
                      (d.numerical_caution.empty() ? std::string() : "<br><strong>Caution:</strong> " + html_escape(d.numerical_caution)));
  html += key_row("Wall time", html_escape(std::isfinite(d.wall_seconds) ? format("%.1f s", d.wall_seconds) : dash));
  html += key_row("Machine-readable", "<a href=\"diagnosis.json\">diagnosis.json</a>");
  html += "</table>\n";

  html += failure_section(d, plans);
  html += search_sections(d);
  html += fix_section(d);
  html += page_end();
  return html;
}

// ---------------------------------------------------------------------------------------------
// Publishing.

// A manifest entry this writer may remove: plots/<name> with a plain name.
bool removable_diagnosis_entry(const std::string& entry) {
  const fs::path path(entry);
  auto part = path.begin();
  if (part == path.end() || part->string() != "plots") return false;
  if (++part == path.end()) return false;
  const std::string name = part->string();
  if (name.empty() || name == "." || name == "..") return false;
  return ++part == path.end();
}

} // namespace

void write_diagnosis_page(const Diagnosis& diagnosis, const fs::path& directory) {
  fs::create_directories(directory);
  TemporaryDirectory staging(directory, ".cvs-diagnosis-staging-");
  fs::create_directories(staging.path() / "plots");

  const std::vector<ChannelPlan> plans = plan_and_plot(diagnosis, staging.path());

  // Files in publishing order: plots, then the data, then the page that shows them.
  std::vector<std::string> files;
  for (const ChannelPlan& plan : plans)
    for (const Plot* plot : {&plan.overlay, &plan.residual, &plan.spectrum})
      if (!plot->file.empty()) files.push_back(plot->file);
  write_text_file(staging.path() / "diagnosis.json", dump_json(to_json(diagnosis)) + "\n", "write_diagnosis_page");
  files.push_back("diagnosis.json");
  write_text_file(staging.path() / "index.html", index_page(diagnosis, plans), "write_diagnosis_page");
  files.push_back("index.html");

  html_page::publish(staging.path(), directory, files, diagnosis_manifest_name,
                     "# files of the last CVS diagnosis page (write_diagnosis_page); do not edit", removable_diagnosis_entry);

  // The plots directory, when the previous page had plots and this one has none.
  std::error_code ec;
  if (fs::is_directory(directory / "plots", ec) && fs::is_empty(directory / "plots", ec)) fs::remove(directory / "plots", ec);
}

} // namespace cvs
