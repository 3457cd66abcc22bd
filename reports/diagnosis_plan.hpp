// What the diagnosis page shows of each channel and where each of its plots goes (paths relative
// to the page's directory): the plots are drawn into the staging directory here, before any
// section is written.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "reports/html_page.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace cvs::diagnosis_report {

struct ChannelPlan {
  const ChannelDiagnosis* channel = nullptr;
  const Signal* candidate = nullptr;            // the best candidate's curve of the first search
  const Residual* candidate_residual = nullptr; // that curve's residual
  double candidate_rating = NAN;                // that candidate's rating of this channel
  html_page::Plot overlay, residual, spectrum;
};

// The first search's best candidate when it could be fitted, else null.
const CandidateDiagnosis* best_candidate(const Diagnosis& diagnosis);

// "effect on element".
std::string candidate_name(const CandidateDiagnosis& candidate);

// The plan of every channel, its plots drawn under staging/plots/ (overlay-, residual- and
// spectrum-<channel>.svg); a plot that cannot be drawn holds the error instead.
std::vector<ChannelPlan> plan_and_plot(const Diagnosis& diagnosis, const std::filesystem::path& staging);

} // namespace cvs::diagnosis_report
