// The validation report's index.html: when it was generated and from which code versions; the
// counts of cases, failures, grades and plots that could not be drawn; every case and compared
// channel worst first; the diagnoses (reports/report_diagnoses_section.hpp); the scalar
// comparisons worst first; every case with its counts, code version and wall time.
#pragma once

#include "pipeline/diagnosis/diagnosis_summary.hpp"
#include "reports/report_plan.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cvs::validation_report {

std::string index_page(const std::vector<CasePlan>& plans, const std::vector<DiagnosisSummary>& diagnoses,
                       const std::filesystem::path& report_directory);

} // namespace cvs::validation_report
