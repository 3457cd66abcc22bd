// A run's first sample in the layout of CVS-IV's time-zero printout (MAIN3D, as the report's
// Appendix B prints it): per segment its attitude, angular velocity and acceleration, then its
// position, velocity and acceleration, then per joint its force and torque, from the channels an
// imported deck's case requests (<segment>.orientation, .angular_velocity, .angular_accel,
// .position, .velocity, .accel; joint.<name>.force, .torque). What a results file lacks shows
// as "-".
#pragma once

#include "core/results.hpp"

#include <string>

namespace cvs {

std::string time_zero_printout(const Results& results);

} // namespace cvs
