// Side views of a run (the report's Figures 5-1 and 5-3, drawn by its VIEW program): the
// segments' ellipsoids projected on the X-Z plane (X forward to the right, Z down as in CVS), the
// planes, the belts, at a few round times, and an animation of every frame that plays in the page
// (inline SVG and a few lines of script, no network).
#pragma once

#include "core/results.hpp"

#include <string>

namespace cvs::validation_report {

// The HTML section, or "" when the run kept no frames.
std::string kinematics_section(const Kinematics& kinematics);

} // namespace cvs::validation_report
