// The page of a parameter study (`cvs sweep`, pipeline/study): what was varied and collected, the
// Sobol indices of each output (a Saltelli design) with their bootstrap intervals, and each output
// against each input as a scatter plot drawn with gnuplot. Formats what the study computed.
#pragma once

#include "pipeline/study/sweep.hpp"

#include <filesystem>

namespace cvs {

// Writes `directory`/index.html and its plots (plots/scatter-<output>-<input>.svg), replacing an
// earlier page there in one step each (a plot gnuplot cannot draw is named on the page instead).
void write_study_page(const Study& study, const StudyResults& results, const std::filesystem::path& directory);

} // namespace cvs
