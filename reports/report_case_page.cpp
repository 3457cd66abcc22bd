#include "reports/report_case_page.hpp"

#include "reports/kinematics_view.hpp"

#include "reports/gnuplot_plot.hpp"
#include "reports/report_format.hpp"
#include "reports/text_escape.hpp"

#include <cmath>

namespace cvs::validation_report {

using namespace html_page; // what the validation report and the diagnosis pages share

namespace {

std::string plot_html(const Plot& plot, const std::string& alt, int height = 600) {
  if (!plot.file.empty())
    return "<p><img class=\"plot\" src=\"../" + html_escape(plot.file) + "\" alt=\"" + html_escape(alt) +
           "\" width=\"900\" height=\"" + std::to_string(height) + "\"></p>\n";
  return "<p class=\"notice\">No plot: " + html_escape(plot.error) + "</p>\n";
}

// " (mean of a, b)" for a scalar compared with replicate tests' values; empty for one.
std::string replicate_values_text(const ScalarComparison& scalar) {
  if (scalar.replicate_values.empty()) return {};
  std::string text;
  for (double value : scalar.replicate_values) text += (text.empty() ? "" : ", ") + number(value);
  return " (mean of " + text + ")";
}

// The replicate tests of a comparison that names several: the corridor of their spread and each
// test's own rating beside the rating against their mean.
std::string replicate_details(const CurveComparison& curve) {
  if (curve.replicates.empty()) return {};
  std::string html = "<p>Rated against the mean of " + std::to_string(curve.replicates.size()) +
                     " replicate tests (the ratings above). ISO/TS 18571 corridor rating with the corridors widened by "
                     "the tests' standard deviation: " + html_escape(rating(curve.spread_corridor_rating)) + ".</p>\n";
  html += "<table>\n<tr><th>test</th><th>R against this test alone</th><th>grade</th><th>peak error</th></tr>\n";
  for (const ReplicateCurve& replicate : curve.replicates) {
    const Iso18571Rating& r = replicate.score.iso18571;
    html += "<tr><td class=\"mono\">" + html_escape(replicate.source) + "</td><td>" + html_escape(rating(r.overall)) +
            "</td><td class=\"" + grade_class(r.grade) + "\">" + html_escape(or_dash(r.grade)) + "</td><td>" +
            html_escape(percent(replicate.score.peak_error)) + "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string curve_details(const CurvePlan& plan) {
  const CurveComparison& curve = *plan.curve;
  const CurveScore& score = curve.score;
  const Iso18571Rating& r = score.iso18571;
  std::string html = "<h3>" + html_escape(or_dash(comparison_name(curve))) + "</h3>\n";
  html += "<p>Measured: <span class=\"mono\">" + html_escape(or_dash(curve.measured_source)) + "</span>; unit " +
          html_escape(or_dash(curve.unit)) + "; " + (curve.cfc > 0 ? "CFC " + html_escape(number(curve.cfc)) : "unfiltered") +
          "; weight " + html_escape(number(curve.weight)) + ".</p>\n";
  if (!curve.against.empty()) {
    // The abscissa of the plot, and where the measured one comes from.
    const std::string unit = curve.against_unit.empty() ? std::string() : " (" + curve.against_unit + ")";
    html += "<p>Plotted against <span class=\"mono\">" + html_escape(curve.against) + "</span>" + html_escape(unit);
    if (curve.measured_against_simulated)
      html += ", the simulated abscissa unfiltered; <span class=\"notice\">the measured data have no abscissa, so the "
              "measured curve is drawn against the simulated one</span> (<span class=\"mono\">" +
              html_escape(curve.against_source) + "</span>)";
    else if (!curve.against_source.empty())
      html += ", the simulated abscissa unfiltered; the measured abscissa from <span class=\"mono\">" +
              html_escape(curve.against_source) + "</span>";
    html += ". The ISO/TS 18571 rating and the metrics are taken over time.</p>\n";
  }
  if (!curve.error.empty())
    html += "<p class=\"notice\">Not compared: " + html_escape(curve.error) + "</p>\n";
  html += plot_html(plan.overlay, "measured and simulated " + comparison_name(curve), overlay_svg_height(curve));
  if (!curve.error.empty()) return html;

  html += "<table class=\"keys\">\n";
  html += key_row("ISO/TS 18571 overall R", html_escape(rating(r.overall)) + " <span class=\"" + grade_class(r.grade) +
                                                "\">" + html_escape(or_dash(r.grade)) + "</span>");
  html += key_row("Corridor Z", html_escape(rating(r.corridor)));
  html += key_row("Phase EP", html_escape(rating(r.phase)));
  html += key_row("Magnitude EM", html_escape(rating(r.magnitude)));
  html += key_row("Slope ES", html_escape(rating(r.slope)));
  html += key_row("Phase shift", html_escape(std::to_string(r.phase_shift_samples) + " samples (" +
                                             signed_milliseconds(score.phase_shift) + ")"));
  html += key_row("Peak error", html_escape(percent(score.peak_error)));
  html += key_row("Time-of-peak error", html_escape(signed_milliseconds(score.time_of_peak_error)));
  html += key_row("Sprague & Geers M / P / C",
                  html_escape(number(score.sprague_geers.magnitude) + " / " + number(score.sprague_geers.phase) + " / " +
                              number(score.sprague_geers.comprehensive)));
  html += key_row("Normalised RMS error", html_escape(unsigned_percent(score.normalized_rms_error)));
  html += key_row("Scored range", html_escape(milliseconds(score.start) + " to " + milliseconds(score.end) + ", " +
                                              std::to_string(score.samples) + " samples"));
  html += "</table>\n";
  return html + replicate_details(curve);
}

// The simulated curves without measurements: each one's plot, or why there is none.
std::string simulated_curves_section(const CasePlan& plan) {
  if (plan.simulated_curves.empty()) return {};
  std::string html = "<h2>Simulated curves (no measurements)</h2>\n";
  html += "<p>Drawn from the results, unfiltered; there is no measured curve to compare them with.</p>\n";
  for (const SimulatedCurvePlan& simulated : plan.simulated_curves) {
    const CurvePlot& curve = *simulated.curve;
    html += "<h3>" + html_escape(or_dash(curve_plot_name(curve))) + "</h3>\n";
    if (!curve.error.empty()) {
      html += "<p class=\"notice\">Not plotted: " + html_escape(curve.error) + "</p>\n";
      continue;
    }
    html += plot_html(simulated.plot, "simulated " + curve_plot_name(curve));
  }
  return html;
}

} // namespace

std::string case_page(const CasePlan& plan) {
  const CaseValidation& v = *plan.validation;
  std::string html = page_start(v.case_name + " \u2014 CVS validation");
  html += "<p><a href=\"../index.html\">\u2190 all cases</a></p>\n";
  html += "<h1>" + html_escape(or_dash(v.case_name)) + "</h1>\n";
  if (v.succeeded && !v.solver.stopped_early.empty())
    html += "<p>Status: " + status_html(v) + ": " + html_escape(v.solver.stopped_early) + "</p>\n";
  else if (v.succeeded)
    html += "<p>Status: " + status_html(v) + "</p>\n";
  else
    html += "<p class=\"failed\">Status: <span class=\"status-failed\">FAILED</span>: " + html_escape(or_dash(v.error)) +
            "</p>\n";

  if (v.succeeded) {
    html += "<h2>Physics gates</h2>\n";
    if (v.gates.empty()) {
      html += "<p>All passed: every channel finite, every acceleration within " + number(gate_acceleration_limit_g) +
              " g, every rated HIC36 within " + number(gate_hic_limit) + ".</p>\n";
    } else {
      html += "<p class=\"failed\">Tripped: the ratings below are shown but not trusted (<code>cvs validate --check</code> "
              "refuses this run).</p>\n<ul class=\"messages\">\n";
      for (const PhysicsGate& gate : v.gates)
        html += "<li><code>" + html_escape(gate.name) + "</code>: " + html_escape(gate.message) + "</li>\n";
      html += "</ul>\n";
    }
  }

  if (!v.warnings.empty()) {
    html += "<h2>Warnings and messages</h2>\n<ul class=\"messages\">\n";
    for (const std::string& warning : v.warnings) html += "<li>" + html_escape(warning) + "</li>\n";
    html += "</ul>\n";
  }

  if (!plan.curves.empty()) {
    const auto order = curves_worst_first(plan);
    html += "<h2>Curve comparisons, worst first</h2>\n<table>\n";
    html += header_row({"Channel", "ISO 18571 overall", "Grade", "Corridor", "Phase", "Magnitude", "Slope", "Peak error",
                        "Time-of-peak error"});
    for (const CurvePlan* curve : order)
      html += "<tr>" + td(comparison_name(*curve->curve)) + metric_cells(*curve->curve) + "</tr>\n";
    html += "</table>\n";
    for (const CurvePlan* curve : order) html += curve_details(*curve);
  }
  html += simulated_curves_section(plan);

  if (!v.scalars.empty()) {
    html += "<h2>Scalar comparisons</h2>\n<table>\n";
    html += header_row({"Scalar", "Measured source", "Measured", "Uncertainty", "Simulated", "Unit", "Relative error"});
    for (const ScalarComparison& scalar : v.scalars) {
      html += "<tr>" + td(scalar.name) + "<td class=\"mono\">" + html_escape(or_dash(scalar.measured_source)) + "</td>";
      if (!scalar.error.empty())
        html += "<td colspan=\"5\" class=\"notice\">not compared: " + html_escape(scalar.error) + "</td>";
      else
        html += td_num(number(scalar.measured) + replicate_values_text(scalar)) + td_num(uncertainty_text(scalar)) +
                td_num(number(scalar.simulated)) + td(scalar.unit) + td_num(percent(scalar.relative_error));
      html += "</tr>\n";
    }
    html += "</table>\n";
  }

  if (!v.injuries.empty()) {
    html += "<h2>Injury criteria</h2>\n<table>\n";
    html += header_row({"Channel (g)", "HIC15", "HIC15 t1", "HIC15 t2", "HIC36", "HIC36 t1", "HIC36 t2",
                        "Severity index", "3 ms clip (cumulative)", "3 ms clip (single peak)"});
    for (const InjuryEvaluation& injury : v.injuries) {
      const InjurySummary& s = injury.summary;
      html += "<tr>" + td(injury.channel) + td_num(number(s.hic15.value)) + td_num(milliseconds(s.hic15.t1)) +
              td_num(milliseconds(s.hic15.t2)) + td_num(number(s.hic36.value)) + td_num(milliseconds(s.hic36.t1)) +
              td_num(milliseconds(s.hic36.t2)) + td_num(number(s.severity_index)) +
              td_num(number(s.three_ms_clip) + " g") + td_num(number(s.three_ms_clip_single) + " g") + "</tr>\n";
    }
    html += "</table>\n";
  }

  html += kinematics_section(plan.validation->kinematics);

  if (!plan.trends.empty()) {
    html += "<h2>Rating history</h2>\n";
    for (const TrendPlan& trend : plan.trends) {
      html += "<h3>" + html_escape(or_dash(trend.channel)) + "</h3>\n";
      html += plot_html(trend.plot, "ISO/TS 18571 rating history of " + trend.channel);
      html += "<table>\n" + header_row({"Code version", "Created (UTC)", "ISO 18571 overall", "Grade"});
      for (const HistoryPoint& point : *trend.points)
        html += "<tr>" + td(or_dash(point.code_version)) + td(or_dash(point.created_utc)) +
                td_num(rating(point.overall)) +
                (std::isfinite(point.overall) ? td_grade(iso18571_grade(point.overall)) : td(dash)) + "</tr>\n";
      html += "</table>\n";
    }
  }

  const SolverStatistics& solver = v.solver;
  std::string effects;
  for (const std::string& effect : v.effects) effects += (effects.empty() ? "" : ", ") + effect;
  html += "<h2>Provenance</h2>\n<table class=\"keys\">\n";
  html += key_row("Case file", mono(v.case_file.string()));
  html += key_row("Case SHA-256", mono(v.case_sha256));
  html += key_row("Code version", mono(v.code_version));
  html += key_row("Results file", mono(v.results_file.string()));
  html += key_row("Effects", html_escape(effects.empty() ? "none" : effects));
  html += key_row("Solver method", html_escape(or_dash(solver.method)));
  html += key_row("Tolerances (relative / absolute)",
                  html_escape(number(solver.relative_tolerance) + " / " + number(solver.absolute_tolerance)));
  html += key_row("Steps", html_escape(std::to_string(solver.steps)));
  html += key_row(solver.method == "quasi_static" ? "Newton iterations (KINSOL)" : "Right-hand side evaluations",
                  html_escape(std::to_string(solver.rhs_evaluations)));
  html += key_row("Events", html_escape(std::to_string(solver.events)));
  html += key_row("Reinitialisations", html_escape(std::to_string(solver.reinitializations)));
  html += key_row("Solver wall time", html_escape(wall_time(solver.wall_seconds)));
  html += key_row("Case wall time", html_escape(wall_time(v.wall_seconds)));
  html += "</table>\n";
  html += page_end();
  return html;
}

} // namespace cvs::validation_report
