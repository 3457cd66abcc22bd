// SVG plots for the validation report, drawn by gnuplot (run as an external program, no shell):
// the overlay of a measured and a simulated curve with the ISO/TS 18571 corridors and the
// residual (or against another channel, such as a stroke), a simulated curve that has no
// measurements, and the trend of a channel's rating over code versions.
//
// Each call writes its data file and script into a fresh temporary directory, runs
// `gnuplot <script>` (found on PATH) with stdin from /dev/null and its output captured, and has
// gnuplot write a hidden temporary sibling of the SVG that is renamed over `svg_file` once gnuplot
// succeeded, so the SVG appears whole or not at all. The SVG is self-contained (terminal svg
// enhanced standalone, 900x600 or, for an overlay against another channel, 900x800, font
// "sans,11"): no script, no external reference. Every text taken from the data (channel, unit,
// error, versions) is sanitised to UTF-8 without control characters and set noenhanced, so
// gnuplot prints it literally and escapes it for XML.
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "pipeline/validation/history_point.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cvs {

// Top panel: the measured curve with its ISO/TS 18571 corridors as filled bands (inner
// ±0.05·max|measured|, outer ±0.5·max|measured|: comparison.inner_corridor and .outer_corridor)
// and the simulated curve; bottom panel: comparison.residual, simulated − measured
// (pipeline/comparison/curve_residual.hpp). Time in ms. Title: channel, unit, CFC, and the overall
// rating with its grade and components (or "not rated" and the comparison's error). Samples that
// are not finite are left out; a panel without data is left out.
// Throws std::invalid_argument when neither curve has a finite sample or a path holds a control
// character, std::runtime_error when gnuplot cannot be started or fails: the message gives its
// exit status, the script path and the tail of its output, and the script and data are kept.
// The parent directory of `svg_file` must exist.
//
// A comparison plotted against another channel (CurveComparison::against not empty) is drawn in
// three panels instead, 900x800: on top measured and simulated against their abscissas (x label
// "<against> (<against unit>)"), sample by sample in time order so that a loading and unloading
// loop stays a loop, without corridors since they are defined over time (the caption says so, and
// the measured curve's key says when its abscissa is the simulated one); in the middle both curves
// against time in ms, as they are rated; at the bottom the residual against time as above.
void plot_overlay_svg(const CurveComparison& comparison, const std::filesystem::path& svg_file);

// The height in pixels of plot_overlay_svg's SVG of `comparison` (the width is always 900): 600, or
// 800 for a comparison plotted against another channel.
int overlay_svg_height(const CurveComparison& comparison);

// A simulated curve without measurements (CurvePlot, a case's "plots"), 900x600: one line, the
// curve against its abscissa channel sample by sample in time order (a loading and unloading loop
// stays a loop), or against time in ms when `against` is empty. Title "<channel> (<unit>) against
// <against> (<against unit>), simulated (no measured curve)" (curve_plot_title). Samples that are
// not finite are left out. Throws as plot_overlay_svg; std::invalid_argument when no sample is
// finite (as for a plot whose error is set, which has none).
void plot_curve_svg(const CurvePlot& plot, const std::filesystem::path& svg_file);

// plot_curve_svg's title of `plot`; "time (ms)" stands for the abscissa against time.
std::string curve_plot_title(const CurvePlot& plot);

// The overall rating of each point in the given order (one x position per point, labelled with its
// code version and creation date) over the grade bands excellent (> 0.94), good (> 0.80), fair
// (> 0.58) and poor. `title` names the curve, e.g. "case/channel". Points whose rating is not
// finite are left out. Throws as plot_overlay_svg, and std::invalid_argument when no point has a
// finite rating.
void plot_trend_svg(const std::vector<HistoryPoint>& history, const std::string& title,
                    const std::filesystem::path& svg_file);

// The building blocks of the two plots above, for the other plots of the reports (the diagnosis
// page's): the same conventions, the same runner.
namespace gnuplot {

using Point = std::pair<double, double>; // x (e.g. time in ms), value

// The shortest round-trip text of `value`, independent of the locale; "NaN" (the data files'
// missing value) when it is not finite.
std::string number(double value);

// `text` sanitised (sanitize_utf8) as a gnuplot single-quoted string, in which nothing is escaped
// but '' for a quote; line breaks and tabs become spaces.
std::string string_literal(std::string_view text);

// The samples of `signal` with a finite time and value, as (time·x_scale, value), ordered by x.
std::vector<Point> finite_points(const Signal& signal, double x_scale);

// The samples of `values` against `abscissa` (sampled at the same times, paired sample by sample)
// where both are finite, as (abscissa, value) in time order: not sorted, so that a curve that goes
// out and back along its abscissa (loading, then unloading) stays a loop.
std::vector<Point> paired_points(const Signal& abscissa, const Signal& values);

// At most about `limit` points: beyond it, the minimum and the maximum of each of limit/2 runs of
// consecutive points, in order, so that every peak survives (900 pixels need no more).
std::vector<Point> decimated(const std::vector<Point>& points, std::size_t limit = 2000);

// Appends `points` to `data` as one data set ("x value" lines ended by two blank lines), so that
// the n-th block appended is `data index n` in a script.
void append_block(std::string& data, const std::vector<Point>& points);

// The plot command of the given clauses, each on its own line (continued with a backslash).
std::string plot_command(const std::vector<std::string>& clauses);

struct SvgOptions {
  int height = 600;                     // pixels; the width is always 900
  std::string work_prefix = "cvs-plot-"; // name prefix of the temporary directory of data and script
  std::string context = "gnuplot plot"; // names the caller at the start of error messages
};

// Draws `script_body` into `svg_file` as the file comment above describes: writes `data` and the
// script (terminal svg 900 x options.height, the output set to a hidden temporary sibling of
// svg_file, then `data = '<the data file>'`, the body and `unset output`) into a fresh temporary
// directory, runs gnuplot and renames the SVG over svg_file once gnuplot succeeded. The body
// refers to the data file as `data`. Throws std::invalid_argument when a path holds a control
// character, std::runtime_error when gnuplot cannot be started, fails or writes no SVG (the
// message gives the exit status, the script path and the tail of gnuplot's output; the script and
// data are kept) or the SVG cannot be renamed.
void render_svg(const std::filesystem::path& svg_file, const std::string& data, const std::string& script_body,
                const SvgOptions& options = {});

// Plots drawn by one gnuplot process (a page's dozen plots pay its start-up once). While a batch
// is open on a thread, render_svg there checks the paths and queues the plot instead of drawing
// it; finish() writes every data file and one script (each plot's section starts with `reset session`),
// runs gnuplot once and renames each SVG into place. When that run fails, each plot is drawn alone
// as render_svg draws it, so that a failure names its own script; the plots that still fail are
// returned, absolute SVG path to message. Batches do not nest.
class SvgBatch {
public:
  SvgBatch();
  ~SvgBatch(); // finishes when finish() was not called (failures are then dropped)
  SvgBatch(const SvgBatch&) = delete;
  SvgBatch& operator=(const SvgBatch&) = delete;

  std::map<std::filesystem::path, std::string> finish();

  struct Job {
    std::filesystem::path svg_file; // absolute
    std::string data, script_body;
    SvgOptions options;
  };
  void queue(Job job);

private:
  std::vector<Job> jobs_;
  bool finished_ = false;
};

} // namespace gnuplot

} // namespace cvs
