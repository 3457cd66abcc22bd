// CVS joint characteristics of one axis (report Tables 3-6 and 3-7; ATB EFUNCT and VISCOS).
#pragma once

#include "core/model.hpp"

namespace cvs {

// Spring torque (ATB EFUNCT): linear from zero, plus quadratic and cubic terms on (|angle| - stop)
// beyond the stop, with the sign of the angle. While the joint unloads in the stop
// (angle * rate < 0) the stop part is scaled by the energy dissipation coefficient.
// The report fixes the "beyond the stop" reading: Appendix C's pin spine, 8.25 in-lb/deg linear,
// 1.25 in-lb/deg^2 beyond 40 deg, gives 8.25*60 + 1.25*20^2 = 995 in-lb at 60 deg, "1000 in.-lb."
double spring_torque(const JointSpring& spring, double angle, double rate);

// Torque of the loading curve alone (no dissipation scaling): d(spring_potential)/d(angle).
double spring_loading_torque(const JointSpring& spring, double angle);

// Energy stored along the loading curve from zero to `angle`, J.
double spring_potential(const JointSpring& spring, double angle);

// Coulomb torque magnitude at a relative speed: it ramps parabolically, F_c * x * (2 - x) with
// x = min(1, speed / full_speed), reaching F_c with zero slope (settled by the report's
// Appendix B time-zero torques; a linear ramp misses them by 1.7 %).
double coulomb_torque(const JointDamping& damping, double speed);

// Torque per unit relative angular speed (ATB VISCOS): viscous + coulomb_torque(speed) / speed,
// finite at zero speed (2 F_c / full_speed).
double damping_coefficient(const JointDamping& damping, double speed);

} // namespace cvs
