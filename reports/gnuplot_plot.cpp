#include "reports/gnuplot_plot.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "reports/replicate_overlay.hpp"
#include "reports/text_escape.hpp"
#include "reports/text_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace cvs {

namespace fs = std::filesystem;

namespace gnuplot {

std::string number(double value) {
  if (!std::isfinite(value)) return "NaN";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string string_literal(std::string_view text) {
  std::string out = "'";
  for (const char c : sanitize_utf8(text)) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r' || c == '\t') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::vector<Point> finite_points(const Signal& signal, double x_scale) {
  std::vector<Point> points;
  const std::size_t count = std::min(signal.time.size(), signal.values.size());
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    if (std::isfinite(signal.time[k]) && std::isfinite(signal.values[k]))
      points.emplace_back(signal.time[k] * x_scale, signal.values[k]);
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.first < b.first; });
  return points;
}

std::vector<Point> paired_points(const Signal& abscissa, const Signal& values) {
  std::vector<Point> points;
  const std::size_t count = std::min(abscissa.values.size(), values.values.size());
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    if (std::isfinite(abscissa.values[k]) && std::isfinite(values.values[k]))
      points.emplace_back(abscissa.values[k], values.values[k]);
  return points;
}

std::vector<Point> decimated(const std::vector<Point>& points, std::size_t limit) {
  if (points.size() <= limit) return points;
  const std::size_t runs = limit / 2;
  const auto by_value = [](const Point& a, const Point& b) { return a.second < b.second; };
  std::vector<Point> out;
  out.reserve(limit);
  for (std::size_t run = 0; run < runs; ++run) {
    const auto begin = points.begin() + static_cast<std::ptrdiff_t>(points.size() * run / runs);
    const auto end = points.begin() + static_cast<std::ptrdiff_t>(points.size() * (run + 1) / runs);
    if (begin == end) continue;
    const auto [low, high] = std::minmax_element(begin, end, by_value);
    const auto first = std::min(low, high), second = std::max(low, high);
    out.push_back(*first);
    if (second != first) out.push_back(*second);
  }
  return out;
}

void append_block(std::string& data, const std::vector<Point>& points) {
  for (const auto& [x, v] : points) data += number(x) + " " + number(v) + "\n";
  data += "\n\n"; // two blank lines end a data set (gnuplot `index`)
}

std::string plot_command(const std::vector<std::string>& clauses) {
  std::string command = "plot ";
  for (std::size_t k = 0; k < clauses.size(); ++k) command += (k ? ", \\\n     " : "") + clauses[k];
  return command + "\n";
}

} // namespace gnuplot

namespace {

using gnuplot::append_block;
using gnuplot::decimated;
using gnuplot::plot_command;
using gnuplot::Point;
using gnuplot::string_literal;

// Two lines as a gnuplot string expression: 'first'."\n".'second'.
std::string gnuplot_lines(std::string_view first, std::string_view second) {
  return string_literal(first) + ".\"\\n\"." + string_literal(second);
}

// A path for a gnuplot string: absolute, and without control characters (which gnuplot could not
// take in a string and which would have to be mangled).
std::string gnuplot_path(const fs::path& path, const std::string& context) {
  const std::string text = fs::absolute(path).string();
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
      throw std::invalid_argument(context + ": the path " + sanitize_utf8(text) + " holds a control character");
  return string_literal(text);
}

// A comparison's curves against time in ms: measured and simulated (their finite samples) and the
// residual (every sample as the pipeline computed it).
struct CurvesInTime {
  std::vector<Point> measured, simulated, residual;
};

// Throws std::invalid_argument when neither curve has a finite sample.
CurvesInTime curves_in_time(const CurveComparison& comparison) {
  CurvesInTime curves{gnuplot::finite_points(comparison.measured, 1e3), gnuplot::finite_points(comparison.simulated, 1e3), {}};
  if (curves.measured.empty() && curves.simulated.empty())
    throw std::invalid_argument("plot_overlay_svg: " + sanitize_utf8(comparison.channel) +
                                ": neither curve has a finite sample");
  const Signal& residual = comparison.residual;
  for (std::size_t k = 0; k < std::min(residual.time.size(), residual.values.size()); ++k)
    curves.residual.emplace_back(residual.time[k] * 1e3, residual.values[k]);
  return curves;
}

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string tail_of(const fs::path& log, std::size_t limit = 600) {
  std::ifstream in(log, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.size() > limit) text = "..." + text.substr(text.size() - limit);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return sanitize_utf8(text);
}

// Runs `gnuplot <script>` without a shell; returns the wait status.
int run_gnuplot(const fs::path& script, const fs::path& log, const std::string& context) {
  posix_spawn_file_actions_t actions;
  if (int rc = posix_spawn_file_actions_init(&actions); rc != 0)
    throw std::runtime_error(context + ": posix_spawn_file_actions_init: " + std::strerror(rc));
  const std::string log_text = log.string();
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_text.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string program = "gnuplot";
  std::string script_text = script.string();
  char* argv[] = {program.data(), script_text.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error(context + ": cannot run gnuplot (" + std::string(std::strerror(rc)) + "); script " +
                             script.string());
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw std::runtime_error(context + ": waitpid: " + std::strerror(errno) + "; script " +
                               script.string());
  }
  return status;
}

// The overlay's first title line: channel, unit and CFC class.
std::string overlay_heading(const CurveComparison& comparison) {
  std::string heading = comparison.channel.empty() ? "(unnamed channel)" : comparison.channel;
  if (!comparison.unit.empty()) heading += " [" + comparison.unit + "]";
  if (comparison.cfc > 0) heading += ", CFC " + gnuplot::number(comparison.cfc);
  return heading;
}

// The overlay's second title line: the ISO/TS 18571 rating and its components, or why there is none.
std::string overlay_rating(const CurveComparison& comparison) {
  if (comparison.error.empty()) {
    const Iso18571Rating& r = comparison.score.iso18571;
    return "ISO/TS 18571 R = " + fixed(r.overall, 3) + " (" + r.grade + "): corridor " + fixed(r.corridor, 3) +
           ", phase " + fixed(r.phase, 3) + ", magnitude " + fixed(r.magnitude, 3) + ", slope " + fixed(r.slope, 3);
  }
  std::string error = comparison.error;
  if (error.size() > 140) error = error.substr(0, 140) + "...";
  return "not rated: " + error;
}

// " (unit)", or nothing without a unit.
std::string in_parentheses(const std::string& unit) { return unit.empty() ? std::string() : " (" + unit + ")"; }

// The x label of a simulated curve's plot: its abscissa channel and unit, or time in ms.
std::string abscissa_label_of(const CurvePlot& plot) {
  return plot.against.empty() ? std::string("time (ms)") : plot.against + in_parentheses(plot.against_unit);
}

// The smallest and largest x of the point sets, widened to a unit range when they coincide.
std::pair<double, double> x_range_of(std::initializer_list<const std::vector<Point>*> sets) {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const auto* points : sets)
    for (const auto& point : *points) {
      x_min = std::min(x_min, point.first);
      x_max = std::max(x_max, point.first);
    }
  if (!(x_max > x_min)) {
    if (!std::isfinite(x_min)) x_min = x_max = 0.0;
    x_min -= 0.5, x_max += 0.5;
  }
  return {x_min, x_max};
}

// An overlay's bottom panel between the screen heights `top` and `bottom`: the residual (data set
// `index`) against time in ms, with its zero line.
std::string residual_panel(int index, const char* top, const char* bottom, const std::string& unit) {
  return std::string("set tmargin at screen ") + top + "\nset bmargin at screen " + bottom + "\n" +
         "set format x '%g'\nset xlabel 'time (ms)'\n" + "set ylabel " +
         string_literal("simulated \u2212 measured" + unit) + " noenhanced\n" + "plot data index " +
         std::to_string(index) + " using 1:2 with lines lw 1.5 lc rgb '#d62728' title 'residual', \\\n" +
         "     0 with lines dt 2 lc rgb '#000000' notitle\n";
}

constexpr int time_overlay_height = 600;
constexpr int abscissa_overlay_height = 800;
constexpr int curve_plot_height = 600;

// The overlay of a comparison plotted against another channel (CurveComparison::against). Top
// panel: measured and simulated against their abscissas, in time order (a loading and unloading
// loop stays a loop), without corridors (they are defined over time); middle panel: both curves
// against time, as they are rated; bottom panel: the residual against time.
void plot_overlay_against_svg(const CurveComparison& comparison, const fs::path& svg_file) {
  const std::vector<Point> measured = gnuplot::paired_points(comparison.measured_against, comparison.measured);
  const std::vector<Point> simulated = gnuplot::paired_points(comparison.simulated_against, comparison.simulated);
  const auto [measured_in_time, simulated_in_time, residual] = curves_in_time(comparison);

  std::string data;
  append_block(data, decimated(measured));          // index 0
  append_block(data, decimated(simulated));         // index 1
  append_block(data, decimated(measured_in_time));  // index 2
  append_block(data, decimated(simulated_in_time)); // index 3
  append_block(data, decimated(residual));          // index 4

  const std::string unit = in_parentheses(comparison.unit);
  const std::string value_label = (comparison.channel.empty() ? std::string("value") : comparison.channel) + unit;
  const std::string abscissa_label = comparison.against + in_parentheses(comparison.against_unit);
  const std::string caption = "plotted against " + comparison.against +
                              "; rated over time (lower panels), so no ISO corridors (they are defined over time)";
  const std::string measured_title =
      comparison.measured_against_simulated ? "measured, against the simulated " + comparison.against : "measured";
  const auto [abscissa_min, abscissa_max] = x_range_of({&measured, &simulated});
  const auto [time_min, time_max] = x_range_of({&measured_in_time, &simulated_in_time});
  const bool with_residual = !residual.empty();

  std::ostringstream s;
  s << "set multiplot\n"
    << "set lmargin at screen 0.11\nset rmargin at screen 0.97\n"
    << "set grid lc rgb '#d0d0d0'\n"
    << "set format y '%g'\n"
    << "set label 1 " << string_literal(overlay_heading(comparison)) << " at screen 0.5, screen 0.975 center noenhanced\n"
    << "set label 2 " << string_literal(overlay_rating(comparison)) << " at screen 0.5, screen 0.951 center noenhanced\n"
    << "set label 3 " << string_literal(caption) << " at screen 0.5, screen 0.927 center noenhanced\n"
    << "set key at screen 0.54, screen 0.912 center top horizontal maxcols 2 noenhanced samplen 3\n"
    << "set ylabel " << string_literal(value_label) << " noenhanced\n";
  // Top: against the abscissa.
  s << "set tmargin at screen 0.86\nset bmargin at screen 0.53\n"
    << "set xrange [" << gnuplot::number(abscissa_min) << ":" << gnuplot::number(abscissa_max) << "]\n"
    << "set format x '%g'\nset xlabel " << string_literal(abscissa_label) << " noenhanced\n";
  std::vector<std::string> clauses;
  if (!measured.empty())
    clauses.push_back("data index 0 using 1:2 with lines lw 2 lc rgb '#000000' title " + string_literal(measured_title));
  if (!simulated.empty())
    clauses.push_back("data index 1 using 1:2 with lines lw 2 lc rgb '#d62728' title 'simulated'");
  if (clauses.empty()) {
    // No abscissa sample: the panel stays, empty and saying so (a fixed range, nothing to scale to).
    s << "set yrange [-1:1]\nset label 5 'no abscissa sample to plot' at graph 0.5, graph 0.5 center front\n"
      << "plot NaN notitle\nunset label 5\nset autoscale y\n";
  } else {
    s << plot_command(clauses);
  }
  // Middle: both curves against time, as rated.
  s << "unset label 1\nunset label 2\nunset label 3\nunset key\n"
    << "set xrange [" << gnuplot::number(time_min) << ":" << gnuplot::number(time_max) << "]\n"
    << "set tmargin at screen 0.45\nset bmargin at screen " << (with_residual ? "0.28" : "0.08") << "\n";
  if (with_residual) s << "set format x ''\nunset xlabel\n";
  else s << "set format x '%g'\nset xlabel 'time (ms)'\n";
  s << "set label 4 'over time' at graph 0.01, graph 0.88 left front\n";
  clauses.clear();
  if (!measured_in_time.empty()) clauses.push_back("data index 2 using 1:2 with lines lw 1.5 lc rgb '#000000' notitle");
  if (!simulated_in_time.empty()) clauses.push_back("data index 3 using 1:2 with lines lw 1.5 lc rgb '#d62728' notitle");
  s << plot_command(clauses);
  // Bottom: the residual against time.
  if (with_residual) s << "unset label 4\n" << residual_panel(4, "0.26", "0.07", unit);
  s << "unset multiplot\n";
  gnuplot::render_svg(svg_file, data, s.str(), {abscissa_overlay_height, "cvs-overlay-", "gnuplot plot"});
}

} // namespace

namespace gnuplot {

namespace {

// The batch open on this thread, if any.
thread_local SvgBatch* open_batch = nullptr;

// The lines that start each plot's script: terminal, encoding, missing values, output, data.
std::string script_head(const fs::path& output, const fs::path& data_file, const SvgOptions& options) {
  return "set terminal svg enhanced standalone size 900," + std::to_string(options.height) +
         " font 'sans,11' background '#ffffff'\n"
         "set encoding utf8\n"
         "set datafile missing 'NaN'\n"
         "set output " + gnuplot_path(output, options.context) + "\n" +
         "data = " + gnuplot_path(data_file, options.context) + "\n";
}

void render_one(const fs::path& destination, const std::string& data, const std::string& script_body, const SvgOptions& options);

} // namespace

SvgBatch::SvgBatch() {
  if (open_batch) throw std::logic_error("gnuplot::SvgBatch: a batch is already open on this thread");
  open_batch = this;
}

SvgBatch::~SvgBatch() {
  try {
    if (!finished_) finish();
  } catch (...) {
  }
  if (open_batch == this) open_batch = nullptr;
}

void SvgBatch::queue(Job job) { jobs_.push_back(std::move(job)); }

std::map<fs::path, std::string> SvgBatch::finish() {
  finished_ = true;
  if (open_batch == this) open_batch = nullptr;
  std::map<fs::path, std::string> failures;
  if (jobs_.empty()) return failures;
  bool drawn = false;
  std::vector<fs::path> temporaries;
  try {
    TemporaryDirectory work(fs::temp_directory_path(), "cvs-plots-");
    std::string script;
    for (std::size_t i = 0; i < jobs_.size(); ++i) {
      const Job& job = jobs_[i];
      const fs::path data_file = fs::absolute(work.path() / ("data-" + std::to_string(i) + ".dat"));
      write_text_file(data_file, job.data, job.options.context);
      temporaries.push_back(temporary_sibling(job.svg_file));
      script += "reset session\n" + script_head(temporaries.back(), data_file, job.options) + job.script_body + "unset output\n";
    }
    const fs::path script_file = fs::absolute(work.path() / "plots.gp");
    write_text_file(script_file, script, "gnuplot plots");
    const int status = run_gnuplot(script_file, work.path() / "gnuplot.log", "gnuplot plots");
    std::error_code ec;
    drawn = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    for (const fs::path& temporary : temporaries) drawn = drawn && fs::exists(temporary, ec) && fs::file_size(temporary, ec) > 0;
    if (drawn)
      for (std::size_t i = 0; i < jobs_.size(); ++i) fs::rename(temporaries[i], jobs_[i].svg_file);
  } catch (const std::exception&) {
    drawn = false;
  }
  std::error_code ignored;
  for (const fs::path& temporary : temporaries) fs::remove(temporary, ignored);
  // Alone, each as render_svg draws it, when the batch did not draw them all.
  if (!drawn)
    for (const Job& job : jobs_) {
      try {
        render_one(job.svg_file, job.data, job.script_body, job.options);
      } catch (const std::exception& error) {
        failures[job.svg_file] = error.what();
      }
    }
  jobs_.clear();
  return failures;
}

void render_svg(const fs::path& svg_file, const std::string& data, const std::string& script_body,
                const SvgOptions& options) {
  const fs::path destination = fs::absolute(svg_file);
  (void)gnuplot_path(destination, options.context); // rejects control characters before anything is written
  if (open_batch) {
    open_batch->queue({destination, data, script_body, options});
    return;
  }
  render_one(destination, data, script_body, options);
}

namespace {

void render_one(const fs::path& destination, const std::string& data, const std::string& script_body, const SvgOptions& options) {
  const std::string& context = options.context;
  TemporaryDirectory work(fs::temp_directory_path(), options.work_prefix);
  const fs::path data_file = fs::absolute(work.path() / "data.dat");
  const fs::path script_file = fs::absolute(work.path() / "plot.gp");
  const fs::path log_file = work.path() / "gnuplot.log";
  write_text_file(data_file, data, context);
  try {
    replace_file_atomically(destination, [&](const fs::path& temporary_svg) {
      std::string script = script_head(temporary_svg, data_file, options);
      script += script_body;
      script += "unset output\n";
      write_text_file(script_file, script, context);

      const int status = run_gnuplot(script_file, log_file, context);
      std::error_code ec;
      const bool exited_cleanly = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!exited_cleanly || !fs::exists(temporary_svg, ec) || fs::file_size(temporary_svg, ec) == 0) {
        work.keep();
        std::string how;
        if (WIFEXITED(status)) how = "exit status " + std::to_string(WEXITSTATUS(status));
        else if (WIFSIGNALED(status)) how = "signal " + std::to_string(WTERMSIG(status));
        else how = "wait status " + std::to_string(status);
        if (exited_cleanly) how += " but wrote no SVG";
        const std::string output = tail_of(log_file);
        throw std::runtime_error("gnuplot failed (" + how + "); script " + script_file.string() +
                                 (output.empty() ? std::string() : ": " + output));
      }
    });
  } catch (const fs::filesystem_error& error) {
    throw std::runtime_error(context + ": cannot rename the SVG to " + destination.string() + ": " + error.code().message());
  }
}

} // namespace

} // namespace gnuplot

int overlay_svg_height(const CurveComparison& comparison) {
  return comparison.against.empty() ? time_overlay_height : abscissa_overlay_height;
}

void plot_overlay_svg(const CurveComparison& comparison, const fs::path& svg_file) {
  if (!comparison.against.empty()) return plot_overlay_against_svg(comparison, svg_file);
  const auto [measured, simulated, residual] = curves_in_time(comparison);

  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const auto* points : {&measured, &simulated}) {
    if (points->empty()) continue;
    x_min = std::min(x_min, points->front().first);
    x_max = std::max(x_max, points->back().first);
  }
  if (!(x_max > x_min)) x_min -= 0.5, x_max += 0.5;

  std::string data;
  append_block(data, decimated(measured));  // index 0
  append_block(data, decimated(simulated)); // index 1
  append_block(data, decimated(residual));  // index 2

  const std::string heading = overlay_heading(comparison);
  const std::string rating = overlay_rating(comparison);
  const std::string unit = in_parentheses(comparison.unit);
  const std::string value_label = (comparison.channel.empty() ? std::string("value") : comparison.channel) + unit;

  std::ostringstream s;
  s << "set multiplot\n"
    << "set lmargin at screen 0.11\nset rmargin at screen 0.97\n"
    << "set xrange [" << gnuplot::number(x_min) << ":" << gnuplot::number(x_max) << "]\n"
    << "set grid lc rgb '#d0d0d0'\n"
    << "set format y '%g'\n"
    << "set label 1 " << string_literal(heading) << " at screen 0.5, screen 0.965 center noenhanced\n"
    << "set label 2 " << string_literal(rating) << " at screen 0.5, screen 0.932 center noenhanced\n"
    << time_overlay_key(comparison)
    << "set ylabel " << string_literal(value_label) << " noenhanced\n"
    << "inner = " << gnuplot::number(comparison.inner_corridor) << "\nouter = " << gnuplot::number(comparison.outer_corridor) << "\n";
  const bool with_residual = !residual.empty();
  if (with_residual) {
    s << "set tmargin at screen 0.82\nset bmargin at screen 0.40\n"
      << "set format x ''\nunset xlabel\n";
  } else {
    s << "set tmargin at screen 0.82\nset bmargin at screen 0.10\n"
      << "set format x '%g'\nset xlabel 'time (ms)'\n";
  }
  std::vector<std::string> clauses;
  if (!measured.empty()) {
    clauses.push_back("data index 0 using 1:($2-outer):($2+outer) with filledcurves fc rgb '#e4ecf7' "
                      "fs solid 1.0 noborder title 'outer corridor \u00b10.5\u00b7max|test|'");
    clauses.push_back("data index 0 using 1:($2-inner):($2+inner) with filledcurves fc rgb '#a9c4e6' "
                      "fs solid 1.0 noborder title 'inner corridor \u00b10.05\u00b7max|test|'");
    append_replicate_layers(comparison, 3, data, clauses); // indices 3 on
    clauses.push_back(std::string("data index 0 using 1:2 with lines lw 2 lc rgb '#000000' title ") + measured_title(comparison));
  }
  if (!simulated.empty()) clauses.push_back("data index 1 using 1:2 with lines lw 2 lc rgb '#d62728' title 'simulated'");
  s << plot_command(clauses);
  if (with_residual) s << "unset label 1\nunset label 2\nunset label 3\nunset key\n" << residual_panel(2, "0.35", "0.09", unit);
  s << "unset multiplot\n";
  gnuplot::render_svg(svg_file, data, s.str(), {time_overlay_height, "cvs-overlay-", "gnuplot plot"});
}

std::string curve_plot_title(const CurvePlot& plot) {
  const std::string channel = plot.channel.empty() ? std::string("(unnamed channel)") : plot.channel;
  return channel + in_parentheses(plot.unit) + " against " + abscissa_label_of(plot) + ", simulated (no measured curve)";
}

void plot_curve_svg(const CurvePlot& plot, const fs::path& svg_file) {
  // Against a channel: in time order, so that a loading and unloading loop stays a loop.
  const std::vector<Point> points = plot.against.empty() ? gnuplot::finite_points(plot.curve, 1e3)
                                                          : gnuplot::paired_points(plot.abscissa, plot.curve);
  if (points.empty())
    throw std::invalid_argument("plot_curve_svg: " + sanitize_utf8(plot.channel) + ": no finite sample" +
                                (plot.error.empty() ? std::string() : " (" + sanitize_utf8(plot.error) + ")"));
  std::string data;
  append_block(data, decimated(points)); // index 0

  const std::string value_label = (plot.channel.empty() ? std::string("value") : plot.channel) + in_parentheses(plot.unit);
  const auto [x_min, x_max] = x_range_of({&points});

  std::ostringstream s;
  s << "set lmargin at screen 0.11\nset rmargin at screen 0.97\n"
    << "set tmargin at screen 0.88\nset bmargin at screen 0.10\n"
    << "set xrange [" << gnuplot::number(x_min) << ":" << gnuplot::number(x_max) << "]\n"
    << "set grid lc rgb '#d0d0d0'\n"
    << "set format x '%g'\nset format y '%g'\n"
    << "set label 1 " << string_literal(curve_plot_title(plot)) << " at screen 0.5, screen 0.965 center noenhanced\n"
    << "set key at screen 0.54, screen 0.935 center top horizontal noenhanced samplen 3\n"
    << "set xlabel " << string_literal(abscissa_label_of(plot)) << " noenhanced\n"
    << "set ylabel " << string_literal(value_label) << " noenhanced\n"
    << plot_command({"data index 0 using 1:2 with lines lw 2 lc rgb '#d62728' title 'simulated'"});
  gnuplot::render_svg(svg_file, data, s.str(), {curve_plot_height, "cvs-curve-", "gnuplot plot"});
}

void plot_trend_svg(const std::vector<HistoryPoint>& history, const std::string& title, const fs::path& svg_file) {
  // A data-file string column: double quotes delimit it, so none may appear inside; empty ones
  // would be skipped.
  const auto column = [](std::string text) {
    text = sanitize_utf8(text);
    for (char& c : text)
      if (c == '"') c = '\'';
      else if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    std::string out = "\"";
    out += text.empty() ? std::string("-") : text;
    out += '"';
    return out;
  };
  const auto date_of = [](const std::string& created) {
    const std::size_t t = created.find('T');
    return t == std::string::npos ? created : created.substr(0, t);
  };

  std::string data;
  std::size_t finite = 0;
  for (std::size_t k = 0; k < history.size(); ++k) {
    const HistoryPoint& point = history[k];
    if (std::isfinite(point.overall)) ++finite;
    data += std::to_string(k) + " " + column(point.code_version) + " " + column(date_of(point.created_utc)) + " " +
            gnuplot::number(point.overall) + "\n";
  }
  if (finite == 0)
    throw std::invalid_argument("plot_trend_svg: " + sanitize_utf8(title) + ": no point has a finite rating");

  const std::size_t n = history.size();
  const std::size_t label_every = n <= 16 ? 1 : (n + 15) / 16;
  double y_min = 0.0;
  for (const auto& point : history)
    if (std::isfinite(point.overall)) y_min = std::min(y_min, point.overall - 0.05);

  std::ostringstream s;
  s << "set title " << gnuplot_lines(title, "ISO/TS 18571 overall rating by code version") << " noenhanced\n"
    << "set lmargin at screen 0.09\nset rmargin at screen 0.97\nset tmargin at screen 0.88\nset bmargin at screen 0.24\n"
    << "set xrange [-0.5:" << gnuplot::number(static_cast<double>(n) - 0.5) << "]\n"
    << "set yrange [" << gnuplot::number(y_min) << ":1.05]\n"
    << "set ylabel 'overall rating R'\n"
    << "set xlabel 'code version (date)'\n"
    << "set xtics rotate by -30 left noenhanced\n"
    << "set grid ytics lc rgb '#d0d0d0'\n"
    << "set key inside bottom left opaque box lc rgb '#a0a0a0' noenhanced\n"
    << "set object 1 rect from graph 0, first 0.94 to graph 1, first 1.05 fc rgb '#dff0d8' fs solid 1.0 noborder behind\n"
    << "set object 2 rect from graph 0, first 0.80 to graph 1, first 0.94 fc rgb '#eef6d8' fs solid 1.0 noborder behind\n"
    << "set object 3 rect from graph 0, first 0.58 to graph 1, first 0.80 fc rgb '#fcf3d7' fs solid 1.0 noborder behind\n"
    << "set object 4 rect from graph 0, graph 0 to graph 1, first 0.58 fc rgb '#f9e0de' fs solid 1.0 noborder behind\n"
    << "set label 1 'excellent' at graph 0.99, first 0.995 right front\n"
    << "set label 2 'good' at graph 0.99, first 0.87 right front\n"
    << "set label 3 'fair' at graph 0.99, first 0.69 right front\n"
    << "set label 4 'poor' at graph 0.99, first 0.53 right front\n"
    << "plot data using 1:4:xtic(int($1) % " << label_every
    << " == 0 ? stringcolumn(2).\"\\n\".stringcolumn(3) : '') with linespoints lw 2 pt 7 ps 0.8 "
       "lc rgb '#1f5fa8' title 'overall R'\n";
  gnuplot::render_svg(svg_file, data, s.str(), {600, "cvs-trend-", "gnuplot plot"});
}

} // namespace cvs
