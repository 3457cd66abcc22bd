#include "reports/diagnosis_failure_section.hpp"

#include "reports/diagnosis_page_format.hpp"
#include "reports/html_page.hpp"
#include "reports/text_escape.hpp"

#include <cmath>

namespace cvs::diagnosis_report {

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

std::string channel_section(const ChannelPlan& plan) {
  const ChannelDiagnosis& channel = *plan.channel;
  const Iso18571Rating& r = channel.rating;
  std::string html = "<h3>" + html_escape(or_dash(channel.name)) + "</h3>\n";
  html += "<p>Measured: " + mono(channel.measured_source) + "; unit " + html_escape(or_dash(channel.unit)) + "; " +
          (channel.cfc > 0 ? "CFC " + html_escape(number(channel.cfc)) : std::string("unfiltered")) + ".</p>\n";
  html += "<table class=\"keys\">\n";
  html += key_row("ISO/TS 18571 overall R", html_escape(rating(r.overall)) + " <span class=\"" + grade_class(r.grade) +
                                                "\">" + html_escape(or_dash(r.grade)) + "</span>");
  html += key_row("Corridor Z / phase EP / magnitude EM / slope ES",
                  html_escape(rating(r.corridor) + " / " + rating(r.phase) + " / " + rating(r.magnitude) + " / " +
                              rating(r.slope)));
  html += key_row("Phase shift (simulated lags when positive)",
                  html_escape(std::to_string(r.phase_shift_samples) + " samples" +
                              (std::isfinite(channel.phase_shift) ? " (" + signed_ms(channel.phase_shift) + " ms)" : "")));
  html += key_row("Noise floor (rating of a perfect model)",
                  html_escape(rating(channel.noise_floor.rating) + " \u00b1 " + rating(channel.noise_floor.spread) + " (" +
                              std::to_string(channel.noise_floor.realizations) + " noise realizations, \u03c3 " +
                              with_unit(number(channel.noise_floor.sigma), channel.unit) + ")"));
  if (plan.candidate)
    html += key_row("With the best candidate", html_escape(rating(plan.candidate_rating)));
  html += "</table>\n";

  html += plot_html(plan.overlay,
                    (plan.candidate ? "measured, baseline simulated and best candidate " : "measured and baseline simulated ") +
                        channel.name,
                    520);
  html += plot_html(plan.residual, "residual of " + channel.name + " with the inner corridor", 420);

  html += "<h4>Windows outside the inner corridor (\u00b15 % of max|measured|), largest share of error first</h4>\n";
  if (channel.windows.empty()) {
    html += "<p>The residual stays inside the inner corridor everywhere.</p>\n";
  } else {
    html += "<table>\n" + header_row({"#", "Start (ms)", "End (ms)", "Share of error", "Peak residual", "Mean residual"});
    for (std::size_t w = 0; w < channel.windows.size(); ++w) {
      const ErrorWindow& window = channel.windows[w];
      html += "<tr>" + td_num(std::to_string(w + 1)) + td_num(ms(window.start)) + td_num(ms(window.end)) +
              td_num(unsigned_percent(window.share_of_error)) +
              td_num(with_unit(number(window.peak_residual), channel.unit)) +
              td_num(with_unit(number(window.mean_residual), channel.unit)) + "</tr>\n";
    }
    html += "</table>\n";
  }

  html += "<h4>Event timing</h4>\n";
  if (channel.events.empty()) {
    html += "<p>No event was found in both curves.</p>\n";
  } else {
    html += "<table>\n" + header_row({"Event", "Measured time (ms)", "Simulated time (ms)", "Error (ms)",
                                      "Measured value", "Simulated value"});
    for (const EventTiming& event : channel.events)
      html += "<tr>" + td(or_dash(event.kind)) + td_num(ms(event.measured_time)) + td_num(ms(event.simulated_time)) +
              td_num(signed_ms(event.time_error)) + td_num(with_unit(number(event.measured_value), channel.unit)) +
              td_num(with_unit(number(event.simulated_value), channel.unit)) + "</tr>\n";
    html += "</table>\n";
  }

  html += "<h4>Residual spectrum</h4>\n";
  html += plot_html(plan.spectrum, "amplitude spectrum of the residual of " + channel.name, 420);
  if (channel.spectrum_peaks.empty()) {
    html += "<p>No spectral peak stands out of the residual.</p>\n";
  } else {
    html += "<table>\n" + header_row({"Frequency (Hz)", "Amplitude", "Share of the band's power"});
    for (const SpectrumPeak& peak : channel.spectrum_peaks)
      html += "<tr>" + td_num(format("%.1f", peak.frequency)) + td_num(with_unit(number(peak.amplitude), channel.unit)) +
              td_num(unsigned_percent(peak.share)) + "</tr>\n";
    html += "</table>\n";
  }
  return html;
}

std::string energy_section(const Diagnosis& d) {
  if (!d.energy) return {};
  const EnergyBalance& e = *d.energy;
  std::string html = "<h3>Impact energy balance</h3>\n";
  html += "<p>From the force\u2013deflection loop of " + html_escape(or_dash(e.channels)) +
          " (work of the force, in the channels' force \u00d7 deflection unit: J for N and m).</p>\n";
  html += "<table>\n" + header_row({"", "Measured", "Simulated", "Simulated \u2212 measured"});
  const auto row = [](const char* name, const EnergyQuantity& quantity, auto text) {
    return "<tr><th>" + std::string(name) + "</th>" + td_num(text(quantity.measured)) + td_num(text(quantity.simulated)) +
           td_num(text(quantity.difference)) + "</tr>\n";
  };
  html += row("Absorbed (loading)", e.absorbed, number);
  html += row("Returned (rebound)", e.returned, number);
  html += row("Dissipated (absorbed \u2212 returned)", e.dissipated, number);
  html += row("Maximum deflection", e.maximum_deflection, number);
  html += row("Time of maximum deflection (ms)", e.time_of_maximum_deflection, ms);
  html += "</table>\n";
  return html;
}

} // namespace

std::string failure_section(const Diagnosis& d, const std::vector<ChannelPlan>& plans) {
  std::string html = "<h2>Where it fails</h2>\n";
  if (d.channels.empty()) {
    html += "<p>No channel was compared.</p>\n";
  } else {
    html += "<table>\n" + header_row({"Channel", "Unit", "ISO 18571 overall", "Grade", "Corridor", "Phase", "Magnitude",
                                      "Slope", "Noise floor", "Windows outside the corridor"});
    for (const ChannelDiagnosis& c : d.channels)
      html += "<tr>" + td(or_dash(c.name)) + td(or_dash(c.unit)) + td_num(rating(c.rating.overall)) +
              td_grade(c.rating.grade) + td_num(rating(c.rating.corridor)) + td_num(rating(c.rating.phase)) +
              td_num(rating(c.rating.magnitude)) + td_num(rating(c.rating.slope)) +
              td_num(rating(c.noise_floor.rating) + " \u00b1 " + rating(c.noise_floor.spread)) +
              td_num(std::to_string(c.windows.size())) + "</tr>\n";
    html += "</table>\n";
    if (const CandidateDiagnosis* best = best_candidate(d))
      html += "<p>The plots show the measured curve (black) with its inner corridor, the baseline simulation (red) "
              "and the best candidate of the first search, " +
              html_escape(candidate_name(*best)) + " (blue, dashed).</p>\n";
    for (const ChannelPlan& plan : plans) html += channel_section(plan);
  }
  html += energy_section(d);
  return html;
}

} // namespace cvs::diagnosis_report
