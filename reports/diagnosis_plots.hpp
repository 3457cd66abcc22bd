// The gnuplot SVGs of one diagnosed channel on the diagnosis page (reports/gnuplot_plot.hpp draws
// them), time in ms, curves decimated to at most 2000 points: the overlay of measured, baseline
// and best candidate; the residual with the inner corridor and the windows outside it; the
// residual's amplitude spectrum with its peaks. Each throws std::invalid_argument when it has
// nothing to plot, and as gnuplot::render_svg.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"

#include <filesystem>
#include <string>

namespace cvs::diagnosis_report {

// The best candidate's curve of one channel, with the legend text; null when there is none.
struct CandidateCurve {
  const Signal* curve = nullptr;
  std::string label;
};

// Measured with its inner corridor, the baseline simulation and the best candidate's curve
// (rated `candidate_rating`), 900 x 520.
void plot_overlay(const ChannelDiagnosis& channel, const CandidateCurve& candidate, double candidate_rating,
                  const std::filesystem::path& svg_file);

// The residual simulated − measured of the baseline and of the candidate (null: none) with the
// inner corridor band and the windows outside it, 900 x 420.
void plot_residual(const ChannelDiagnosis& channel, const Residual* candidate, const std::string& candidate_label,
                   const std::filesystem::path& svg_file);

// The amplitude spectrum of the baseline's residual and of the candidate's, up to where the
// residual's power is (1.5 times the frequency below which 99.5 % of it lies, and every peak; at
// least 50 Hz, at most Nyquist), with the peaks marked, 900 x 420.
void plot_spectrum(const ChannelDiagnosis& channel, const Residual* candidate, const std::string& candidate_label,
                   const std::filesystem::path& svg_file);

} // namespace cvs::diagnosis_report
