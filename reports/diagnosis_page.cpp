#include "reports/diagnosis_page.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/gnuplot_plot.hpp"
#include "reports/html_page.hpp"
#include "reports/text_escape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace cvs {

namespace fs = std::filesystem;

namespace {

using gnuplot::append_block;
using gnuplot::decimated;
using gnuplot::finite_points;
using gnuplot::Point; // x (ms or Hz), value
using gnuplot::string_literal;
using namespace html_page; // what the validation report and the diagnosis pages share

constexpr const char* manifest_name = ".cvs-diagnosis-manifest";
constexpr double inner_fraction = 0.05;  // ISO/TS 18571 inner corridor: ±5 % of max|measured|
constexpr std::size_t max_window_rectangles = 30;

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
)";

// ---------------------------------------------------------------------------------------------
// Formatting. Every function returns plain text; html_escape is applied where it is emitted.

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

std::string page_start(const std::string& title) { return html_page::page_start(title, style_sheet); }

// ---------------------------------------------------------------------------------------------
// Curves.

// simulated − measured at the measured times: sample by sample when both share their times (as a
// diagnosis's curves do), else with the simulated curve linearly interpolated inside its range.
Signal residual_of(const Signal& measured, const Signal& simulated) {
  Signal residual;
  const std::size_t n = std::min(measured.time.size(), measured.values.size());
  const std::size_t m = std::min(simulated.time.size(), simulated.values.size());
  if (n == 0 || m == 0) return residual;
  if (n == m) {
    bool same = true;
    for (std::size_t k = 0; k < n && same; ++k)
      same = std::abs(measured.time[k] - simulated.time[k]) <= 1e-9 * std::max(1.0, std::abs(measured.time[k]));
    if (same) {
      residual.time.assign(measured.time.begin(), measured.time.begin() + static_cast<std::ptrdiff_t>(n));
      for (std::size_t k = 0; k < n; ++k) residual.values.push_back(simulated.values[k] - measured.values[k]);
      return residual;
    }
  }
  std::size_t j = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = measured.time[k];
    if (!(t >= simulated.time.front() && t <= simulated.time[m - 1])) continue;
    while (j + 1 < m && simulated.time[j + 1] < t) ++j;
    double s = simulated.values[j];
    if (j + 1 < m && simulated.time[j] < t) {
      const double t0 = simulated.time[j], t1 = simulated.time[j + 1];
      s = t1 > t0 ? simulated.values[j] + (simulated.values[j + 1] - simulated.values[j]) * (t - t0) / (t1 - t0)
                  : simulated.values[j + 1];
    }
    residual.time.push_back(t);
    residual.values.push_back(s - measured.values[k]);
  }
  return residual;
}

double peak_magnitude(const Signal& signal) {
  double peak = 0.0;
  for (const double value : signal.values)
    if (std::isfinite(value)) peak = std::max(peak, std::abs(value));
  return peak;
}

bool has_samples(const Signal& signal) { return !finite_points(signal, 1.0).empty(); }

// ---------------------------------------------------------------------------------------------
// gnuplot (reports/gnuplot_plot.hpp).

// Draws the script body over `data` into svg_file, 900 x height pixels.
void render(const fs::path& svg_file, const std::string& data, const std::string& script_body, int height) {
  gnuplot::render_svg(svg_file, data, script_body, {height, "cvs-diagnosis-plot-", "diagnosis plot"});
}

std::string plot_command(const std::vector<std::string>& clauses) {
  std::string command = "plot ";
  for (std::size_t k = 0; k < clauses.size(); ++k) command += (k ? ", \\\n     " : "") + clauses[k];
  return command + "\n";
}

std::string heading_of(const ChannelDiagnosis& channel) {
  std::string heading = channel.name.empty() ? "(unnamed channel)" : channel.name;
  if (!channel.unit.empty()) heading += " [" + channel.unit + "]";
  if (channel.cfc > 0) heading += ", CFC " + gnuplot::number(channel.cfc);
  return heading;
}

std::string fixed3(double value) { return std::isfinite(value) ? format("%.3f", value) : "n/a"; }

// The best candidate's curve of one channel, with the legend text; null when there is none.
struct CandidateCurve {
  const Signal* curve = nullptr;
  std::string label;
};

// Measured with its inner corridor, the baseline simulation and the best candidate's curve.
void plot_overlay(const ChannelDiagnosis& channel, const CandidateCurve& candidate, double candidate_rating,
                  const fs::path& svg_file) {
  const std::vector<Point> measured = finite_points(channel.measured, 1e3);
  const std::vector<Point> simulated = finite_points(channel.simulated, 1e3);
  const std::vector<Point> fitted = candidate.curve ? finite_points(*candidate.curve, 1e3) : std::vector<Point>{};
  if (measured.empty() && simulated.empty() && fitted.empty())
    throw std::invalid_argument("no finite sample to plot");
  std::string data;
  append_block(data, decimated(measured));
  append_block(data, decimated(simulated));
  append_block(data, decimated(fitted));

  std::string subtitle = "ISO/TS 18571 R = " + fixed3(channel.rating.overall) + " (" + or_dash(channel.rating.grade) + ")";
  if (candidate.curve) subtitle += "; with the best candidate " + fixed3(candidate_rating);
  subtitle += "; noise floor " + fixed3(channel.noise_floor.rating);
  std::ostringstream s;
  s << "set title " << string_literal(heading_of(channel)) << ".\"\\n\"." << string_literal(subtitle) << " noenhanced\n"
    << "set lmargin at screen 0.11\nset rmargin at screen 0.97\n"
    << "set grid lc rgb '#d0d0d0'\nset format y '%g'\nset format x '%g'\n"
    << "set xlabel 'time (ms)'\nset autoscale xfix\n"
    << "set ylabel " << string_literal(channel.unit.empty() ? channel.name : channel.name + " (" + channel.unit + ")")
    << " noenhanced\n"
    << "set key outside bottom center horizontal maxcols 2 noenhanced samplen 3\n"
    << "inner = " << gnuplot::number(inner_fraction * peak_magnitude(channel.measured)) << "\n";
  std::vector<std::string> clauses;
  if (!measured.empty()) {
    clauses.push_back("data index 0 using 1:($2-inner):($2+inner) with filledcurves fc rgb '#c6d8ef' fs solid 1.0 "
                      "noborder title 'inner corridor \u00b15 % of max|measured|'");
    clauses.push_back("data index 0 using 1:2 with lines lw 2 lc rgb '#000000' title 'measured'");
  }
  if (!simulated.empty())
    clauses.push_back("data index 1 using 1:2 with lines lw 2 lc rgb '#d62728' title 'simulated (baseline)'");
  if (!fitted.empty())
    clauses.push_back("data index 2 using 1:2 with lines lw 2 dt 2 lc rgb '#1f5fa8' title " +
                      string_literal(candidate.label));
  s << plot_command(clauses);
  render(svg_file, data, s.str(), 520);
}

// The residual simulated − measured with the inner corridor band and the windows outside it.
void plot_residual(const ChannelDiagnosis& channel, const Signal& residual, const Signal* candidate_residual,
                   const std::string& candidate_label, const fs::path& svg_file) {
  const std::vector<Point> points = finite_points(residual, 1e3);
  const std::vector<Point> fitted = candidate_residual ? finite_points(*candidate_residual, 1e3) : std::vector<Point>{};
  if (points.empty() && fitted.empty()) throw std::invalid_argument("no residual to plot");
  std::string data;
  append_block(data, decimated(points));
  append_block(data, decimated(fitted));
  const double inner = inner_fraction * peak_magnitude(channel.measured);
  const std::string unit = channel.unit.empty() ? std::string() : " (" + channel.unit + ")";

  std::ostringstream s;
  s << "set title " << string_literal("residual simulated \u2212 measured: " + heading_of(channel)) << " noenhanced\n"
    << "set lmargin at screen 0.11\nset rmargin at screen 0.97\n"
    << "set grid lc rgb '#d0d0d0'\nset format y '%g'\nset format x '%g'\n"
    << "set xlabel 'time (ms)'\nset autoscale xfix\n"
    << "set ylabel " << string_literal("simulated \u2212 measured" + unit) << " noenhanced\n"
    << "set key outside bottom center horizontal maxcols 2 noenhanced samplen 3\n"
    << "inner = " << gnuplot::number(inner) << "\n";
  int object = 1;
  for (std::size_t w = 0; w < std::min(channel.windows.size(), max_window_rectangles); ++w) {
    const ErrorWindow& window = channel.windows[w];
    if (!std::isfinite(window.start) || !std::isfinite(window.end)) continue;
    double start = 1e3 * window.start, end = 1e3 * window.end;
    if (!(end > start)) start -= 0.05, end += 0.05; // a one-sample window stays visible
    s << "set object " << object++ << " rect from first " << gnuplot::number(start) << ", graph 0 to first "
      << gnuplot::number(end) << ", graph 1 fc rgb '#f9d9d4' fs solid 1.0 noborder behind\n";
  }
  if (inner > 0.0)
    s << "set object " << object++
      << " rect from graph 0, first -inner to graph 1, first inner fc rgb '#c6d8ef' fs solid 1.0 noborder behind\n";
  std::vector<std::string> clauses;
  if (!points.empty())
    clauses.push_back("data index 0 using 1:2 with lines lw 1.5 lc rgb '#d62728' title 'residual (baseline)'");
  if (!fitted.empty())
    clauses.push_back("data index 1 using 1:2 with lines lw 1.5 dt 2 lc rgb '#1f5fa8' title " +
                      string_literal("residual (" + candidate_label + ")"));
  clauses.push_back("inner with lines dt 3 lc rgb '#1f5fa8' title 'inner corridor \u00b15 % of max|measured| "
                    "(shaded; windows outside it in red)'");
  clauses.push_back("-inner with lines dt 3 lc rgb '#1f5fa8' notitle");
  clauses.push_back("0 with lines dt 2 lc rgb '#000000' notitle");
  s << plot_command(clauses);
  render(svg_file, data, s.str(), 420);
}

// The residual's amplitude spectrum with its peaks marked.
void plot_spectrum(const ChannelDiagnosis& channel, const Signal& residual, const Signal* candidate_residual,
                   const std::string& candidate_label, const fs::path& svg_file) {
  const Spectrum spectrum = amplitude_spectrum(residual);
  if (spectrum.frequency.size() < 2) throw std::invalid_argument("the spectrum has too few points to plot");
  // Frequency range: where the residual's power is (1.5 times the frequency below which 99.5 % of
  // it lies), and every listed peak; at least 50 Hz, at most the Nyquist frequency.
  const double nyquist = spectrum.frequency.back();
  double total = 0.0;
  for (const double a : spectrum.amplitude)
    if (std::isfinite(a)) total += a * a;
  double top = 0.0, cumulative = 0.0;
  for (std::size_t k = 0; k < std::min(spectrum.frequency.size(), spectrum.amplitude.size()); ++k) {
    if (std::isfinite(spectrum.amplitude[k])) cumulative += spectrum.amplitude[k] * spectrum.amplitude[k];
    if (cumulative >= 0.995 * total) {
      top = 1.5 * spectrum.frequency[k];
      break;
    }
  }
  for (const SpectrumPeak& peak : channel.spectrum_peaks)
    if (std::isfinite(peak.frequency)) top = std::max(top, 1.3 * peak.frequency);
  top = std::min(std::max(top, 50.0), nyquist);
  const auto in_range = [&](const Spectrum& s) {
    std::vector<Point> points;
    for (std::size_t k = 0; k < std::min(s.frequency.size(), s.amplitude.size()); ++k)
      if (s.frequency[k] <= top && std::isfinite(s.amplitude[k])) points.emplace_back(s.frequency[k], s.amplitude[k]);
    return points;
  };
  std::vector<Point> fitted;
  if (candidate_residual) {
    try {
      fitted = in_range(amplitude_spectrum(*candidate_residual));
    } catch (const std::exception&) {
      fitted.clear(); // the baseline spectrum still stands on its own
    }
  }
  std::vector<Point> peaks;
  for (const SpectrumPeak& peak : channel.spectrum_peaks)
    if (std::isfinite(peak.frequency) && std::isfinite(peak.amplitude)) peaks.emplace_back(peak.frequency, peak.amplitude);
  std::string data;
  append_block(data, decimated(in_range(spectrum)));
  append_block(data, decimated(fitted));
  append_block(data, peaks);

  std::ostringstream s;
  s << "set title " << string_literal("amplitude spectrum of the residual: " + heading_of(channel)) << " noenhanced\n"
    << "set lmargin at screen 0.11\nset rmargin at screen 0.97\n"
    << "set grid lc rgb '#d0d0d0'\nset format y '%g'\nset format x '%g'\n"
    << "set xrange [0:" << gnuplot::number(top) << "]\nset yrange [0:*]\nset offsets 0, 0, graph 0.12, 0\n"
    << "set xlabel 'frequency (Hz)'\n"
    << "set ylabel " << string_literal(channel.unit.empty() ? "amplitude" : "amplitude (" + channel.unit + ")")
    << " noenhanced\n"
    << "set key outside bottom center horizontal maxcols 3 noenhanced samplen 3\n";
  for (std::size_t k = 0; k < peaks.size(); ++k)
    s << "set label " << k + 1 << " " << string_literal(format("%.0f Hz", peaks[k].first)) << " at first "
      << gnuplot::number(peaks[k].first) << ", first " << gnuplot::number(peaks[k].second)
      << " offset 0.6, 0.6 front noenhanced\n";
  std::vector<std::string> clauses{"data index 0 using 1:2 with lines lw 1.5 lc rgb '#d62728' title 'residual (baseline)'"};
  if (!fitted.empty())
    clauses.push_back("data index 1 using 1:2 with lines lw 1.5 dt 2 lc rgb '#1f5fa8' title " +
                      string_literal("residual (" + candidate_label + ")"));
  if (!peaks.empty())
    clauses.push_back("data index 2 using 1:2 with points pt 7 ps 1.0 lc rgb '#000000' title 'peaks'");
  s << plot_command(clauses);
  render(svg_file, data, s.str(), 420);
}

// ---------------------------------------------------------------------------------------------
// What the page shows and where each plot goes (paths relative to the page's directory).

struct ChannelPlan {
  const ChannelDiagnosis* channel = nullptr;
  const Signal* candidate = nullptr; // the best candidate's curve of the first search
  double candidate_rating = NAN;     // that candidate's rating of this channel
  Plot overlay, residual, spectrum;
};

const CandidateDiagnosis* best_candidate(const Diagnosis& diagnosis) {
  if (diagnosis.searches.empty() || diagnosis.searches.front().candidates.empty()) return nullptr;
  const CandidateDiagnosis& best = diagnosis.searches.front().candidates.front();
  return best.error.empty() ? &best : nullptr;
}

std::string candidate_name(const CandidateDiagnosis& candidate) {
  return or_dash(candidate.effect) + " on " + or_dash(candidate.on);
}

std::vector<ChannelPlan> plan_and_plot(const Diagnosis& diagnosis, const fs::path& staging) {
  std::vector<ChannelPlan> plans;
  const CandidateDiagnosis* best = best_candidate(diagnosis);
  const std::string label = best ? "best candidate: " + candidate_name(*best) : std::string();
  UniqueNames names;
  for (std::size_t c = 0; c < diagnosis.channels.size(); ++c) {
    const ChannelDiagnosis& channel = diagnosis.channels[c];
    ChannelPlan plan;
    plan.channel = &channel;
    if (best && c < best->simulated.size() && has_samples(best->simulated[c])) {
      plan.candidate = &best->simulated[c];
      for (const ChannelChange& change : best->channels)
        if (change.channel == channel.name) plan.candidate_rating = change.rating_after;
    }
    const std::string slug = names.take(channel.name);
    const Signal residual = residual_of(channel.measured, channel.simulated);
    const Signal candidate_residual = plan.candidate ? residual_of(channel.measured, *plan.candidate) : Signal{};
    const Signal* fitted = candidate_residual.time.empty() ? nullptr : &candidate_residual;

    plan.overlay = draw(staging, "plots/overlay-" + slug + ".svg", [&](const fs::path& svg) {
      plot_overlay(channel, {plan.candidate, label}, plan.candidate_rating, svg);
    });
    if (residual.time.empty()) {
      plan.residual.error = plan.spectrum.error = "the measured and simulated curves share no samples";
    } else {
      plan.residual = draw(staging, "plots/residual-" + slug + ".svg",
                           [&](const fs::path& svg) { plot_residual(channel, residual, fitted, label, svg); });
      plan.spectrum = draw(staging, "plots/spectrum-" + slug + ".svg",
                           [&](const fs::path& svg) { plot_spectrum(channel, residual, fitted, label, svg); });
    }
    plans.push_back(std::move(plan));
  }
  return plans;
}

// ---------------------------------------------------------------------------------------------
// index.html

std::string plot_html(const Plot& plot, const std::string& alt, int height) {
  if (!plot.file.empty())
    return "<p><img class=\"plot\" src=\"" + html_escape(plot.file) + "\" alt=\"" + html_escape(alt) +
           "\" width=\"900\" height=\"" + std::to_string(height) + "\"></p>\n";
  return "<p class=\"notice\">No plot: " + html_escape(or_dash(plot.error)) + "</p>\n";
}

bool explained(const std::string& verdict) { return verdict == "explained"; }

std::string verdict_box(const std::string& verdict, const std::string& reason) {
  const std::string css = explained(verdict) ? "verdict verdict-explained" : "verdict verdict-unexplained";
  return "<div class=\"" + css + "\"><span class=\"word\">" + html_escape(or_dash(verdict)) + "</span>: " +
         html_escape(or_dash(reason)) + "</div>\n";
}

std::string effect_name(const EnabledEffect& effect) { return or_dash(effect.type) + " on " + or_dash(effect.on); }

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
  const std::size_t samples = std::min(channel.measured.time.size(), channel.measured.values.size());
  const double interval =
      samples > 1 ? (channel.measured.time[samples - 1] - channel.measured.time[0]) / static_cast<double>(samples - 1) : NAN;
  html += key_row("Phase shift (simulated lags when positive)",
                  html_escape(std::to_string(r.phase_shift_samples) + " samples" +
                              (std::isfinite(interval) ? " (" + signed_ms(r.phase_shift_samples * interval) + " ms)" : "")));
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
  if (!d.measured_energy && !d.simulated_energy) return {};
  std::string html = "<h3>Impact energy balance</h3>\n";
  html += "<p>From the force\u2013deflection loop of " + html_escape(or_dash(d.energy_channels)) +
          " (work of the force, in the channels' force \u00d7 deflection unit: J for N and m).</p>\n";
  html += "<table>\n" + header_row({"", "Measured", "Simulated", "Simulated \u2212 measured"});
  const auto row = [&](const char* name, auto value, auto text) {
    const double m = d.measured_energy ? value(*d.measured_energy) : NAN;
    const double s = d.simulated_energy ? value(*d.simulated_energy) : NAN;
    return "<tr><th>" + std::string(name) + "</th>" + td_num(text(m)) + td_num(text(s)) + td_num(text(s - m)) + "</tr>\n";
  };
  html += row("Absorbed (loading)", [](const ImpactEnergy& e) { return e.absorbed; }, number);
  html += row("Returned (rebound)", [](const ImpactEnergy& e) { return e.returned; }, number);
  html += row("Dissipated (absorbed \u2212 returned)", [](const ImpactEnergy& e) { return e.absorbed - e.returned; },
              number);
  html += row("Maximum deflection", [](const ImpactEnergy& e) { return e.maximum_deflection; }, number);
  html += row("Time of maximum deflection (ms)", [](const ImpactEnergy& e) { return e.time_of_maximum_deflection; },
              [](double seconds) { return std::isfinite(seconds) ? format("%.2f", 1e3 * seconds) : std::string(dash); });
  html += "</table>\n";
  return html;
}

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

  html += "<table>\n" + header_row({"Rank", "Effect", "On", "Parameters (\u00b1 uncertainty)", "Rating before \u2192 after",
                                    "F statistic", "Claimed", "Evidence"});
  for (std::size_t k = 0; k < order.size(); ++k) {
    const CandidateDiagnosis& c = *order[k];
    const bool failed = !c.error.empty();
    html += std::string(failed ? "<tr class=\"greyed\">" : c.claimed ? "<tr class=\"claimed\">" : "<tr>") +
            td_num(std::to_string(k + 1)) + td(or_dash(c.effect)) + td(or_dash(c.on));
    if (failed) {
      html += "<td colspan=\"5\">not fitted: " + html_escape(c.error) + "</td>";
    } else {
      html += "<td class=\"parameters\">" + parameters_html(c) + "</td><td class=\"rating\">" + rating_html(c) + "</td>" +
              td_num(f_statistic(c.f_statistic)) +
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

std::string dump_json(const nlohmann::json& json) {
  return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool has_fix(const Diagnosis& d) {
  if (!d.found.empty()) return true;
  if (!d.fix.is_object()) return false;
  const auto effects = d.fix.find("effects");
  return effects != d.fix.end() && effects->is_array() && !effects->empty();
}

std::string fix_section(const Diagnosis& d) {
  std::string html = "<h2>The fix</h2>\n";
  if (!has_fix(d)) {
    html += "<p>No effect was claimed, so there is no fix to paste: the missing physics is not among the candidates "
            "of the effect library, or these data cannot tell them apart.</p>\n";
    return html;
  }
  html += "<p>Paste these entries into the case's <code>\"effects\"</code> (or add this <code>\"effects\"</code> "
          "member when the case has none) and rerun <code>cvs validate</code>. The values are in the case's units; "
          "with them the rating goes " +
          html_escape(rating_change(d.rating_before, d.rating_after)) + ".</p>\n";
  html += "<pre class=\"fix\">" + html_escape(dump_json(d.fix)) + "</pre>\n";
  return html;
}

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
  html += key_row("Wall time", html_escape(std::isfinite(d.wall_seconds) ? format("%.1f s", d.wall_seconds) : dash));
  html += key_row("Machine-readable", "<a href=\"diagnosis.json\">diagnosis.json</a>");
  html += "</table>\n";

  html += "<h2>Where it fails</h2>\n";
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

  html += "<h2>Which effect is missing</h2>\n";
  html += "<p>Every candidate (an effect of the library on an element it can attach to) was fitted to the measured "
          "curves; a candidate is claimed only when it brings the rating to the noise floor with a significant fall "
          "of the residual (F test). Candidates that could not be fitted or do not touch the compared channels are "
          "greyed.</p>\n";
  if (d.searches.empty()) html += "<p>No search was made.</p>\n";
  for (const DiagnosisSearch& search : d.searches) html += search_section(search);

  html += fix_section(d);
  html += page_end();
  return html;
}

// ---------------------------------------------------------------------------------------------
// Publishing.

// A manifest entry this writer may remove: plots/<name> with a plain name.
bool removable(const std::string& entry) {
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
  html_page::write_text(staging.path() / "diagnosis.json", dump_json(to_json(diagnosis)) + "\n", "write_diagnosis_page");
  files.push_back("diagnosis.json");
  html_page::write_text(staging.path() / "index.html", index_page(diagnosis, plans), "write_diagnosis_page");
  files.push_back("index.html");

  html_page::publish(staging.path(), directory, files, manifest_name,
                     "# files of the last CVS diagnosis page (write_diagnosis_page); do not edit", removable);

  // The plots directory, when the previous page had plots and this one has none.
  std::error_code ec;
  if (fs::is_directory(directory / "plots", ec) && fs::is_empty(directory / "plots", ec)) fs::remove(directory / "plots", ec);
}

} // namespace cvs
