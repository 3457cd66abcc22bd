#include "reports/diagnosis_plots.hpp"

#include "reports/gnuplot_plot.hpp"
#include "reports/html_page.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvs::diagnosis_report {

namespace fs = std::filesystem;

using gnuplot::append_block;
using gnuplot::decimated;
using gnuplot::finite_points;
using gnuplot::plot_command;
using gnuplot::Point; // x (ms or Hz), value
using gnuplot::string_literal;
using html_page::format;
using html_page::or_dash;

namespace {

constexpr std::size_t max_window_rectangles = 30;

// Draws the script body over `data` into svg_file, 900 x height pixels.
void render(const fs::path& svg_file, const std::string& data, const std::string& script_body, int height) {
  gnuplot::render_svg(svg_file, data, script_body, {height, "cvs-diagnosis-plot-", "diagnosis plot"});
}

std::string heading_of(const ChannelDiagnosis& channel) {
  std::string heading = channel.name.empty() ? "(unnamed channel)" : channel.name;
  if (!channel.unit.empty()) heading += " [" + channel.unit + "]";
  if (channel.cfc > 0) heading += ", CFC " + gnuplot::number(channel.cfc);
  return heading;
}

std::string fixed3(double value) { return std::isfinite(value) ? format("%.3f", value) : "n/a"; }

} // namespace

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
    << "inner = " << gnuplot::number(channel.inner_corridor) << "\n";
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

void plot_residual(const ChannelDiagnosis& channel, const Residual* candidate, const std::string& candidate_label,
                   const fs::path& svg_file) {
  const std::vector<Point> points = finite_points(channel.residual.curve, 1e3);
  const std::vector<Point> fitted = candidate ? finite_points(candidate->curve, 1e3) : std::vector<Point>{};
  if (points.empty() && fitted.empty()) throw std::invalid_argument("no residual to plot");
  std::string data;
  append_block(data, decimated(points));
  append_block(data, decimated(fitted));
  const double inner = channel.inner_corridor;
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

void plot_spectrum(const ChannelDiagnosis& channel, const Residual* candidate, const std::string& candidate_label,
                   const fs::path& svg_file) {
  if (!channel.residual.spectrum_error.empty()) throw std::invalid_argument(channel.residual.spectrum_error);
  const Spectrum& spectrum = channel.residual.spectrum;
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
  // A candidate residual without a spectrum leaves the baseline's on its own.
  const std::vector<Point> fitted = candidate ? in_range(candidate->spectrum) : std::vector<Point>{};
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

} // namespace cvs::diagnosis_report
