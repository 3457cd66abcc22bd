// The "Diagnoses" section of the validation report's index.html: per diagnosis page of `cvs
// diagnose` its case, verdict, rating before → after, noise floor, the effects of its fix and its
// reason (or why its diagnosis.json could not be read), by case name, linked by a path relative to
// the report directory (std::filesystem::relative, percent-encoded). Nothing without pages.
#pragma once

#include "pipeline/diagnosis/diagnosis_summary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cvs::validation_report {

std::string diagnoses_section(const std::vector<DiagnosisSummary>& summaries,
                              const std::filesystem::path& report_directory);

} // namespace cvs::validation_report
