// "Which effect is missing" on the diagnosis page: per search (depth) the effects already enabled,
// its verdict, and every candidate ranked best first (those that could not be fitted last,
// greyed, with their error), each with its fitted parameters (± uncertainty, fixed, at bound), its
// rating before → after overall and per channel, F statistic, claim and evidence.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"

#include <string>

namespace cvs::diagnosis_report {

std::string search_sections(const Diagnosis& diagnosis);

} // namespace cvs::diagnosis_report
