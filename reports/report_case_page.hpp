// One case's page of the validation report, cases/<case>.html: its status and error, warnings,
// curve comparisons worst first with each overlay and metrics, simulated curves without
// measurements, scalar comparisons, injury criteria, rating history and provenance.
#pragma once

#include "reports/report_plan.hpp"

#include <string>

namespace cvs::validation_report {

std::string case_page(const CasePlan& plan);

} // namespace cvs::validation_report
