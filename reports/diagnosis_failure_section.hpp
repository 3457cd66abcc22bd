// "Where it fails" on the diagnosis page: every channel's ratings in a table, then per channel its
// rating and components, grade, phase shift, noise floor, overlay and residual plots, the windows
// outside the inner corridor, the event timing and the residual's spectrum and peaks; then the
// impact energy balance.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "reports/diagnosis_plan.hpp"

#include <string>
#include <vector>

namespace cvs::diagnosis_report {

std::string failure_section(const Diagnosis& diagnosis, const std::vector<ChannelPlan>& plans);

} // namespace cvs::diagnosis_report
