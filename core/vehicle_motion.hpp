// Prescribed translational acceleration of the reference frame (the vehicle), report cards C.
#pragma once

#include "core/model.hpp"

namespace cvs {

// Inertial acceleration of the vehicle at time t, m/s^2, reference axes.
// Half-sine: a = -A sin(pi t / T) * direction for t < T, with A = pi V0 / (2 T) so that the
// pulse removes the initial speed V0 (ATB VEHPOS, NATAB = 0). Table: deceleration interpolated
// linearly in time along -direction, the last value held (ATB NATAB > 0 uses 3-point quadratic
// interpolation; linear is the documented choice here).
Vec3 vehicle_acceleration(const VehicleMotion& vehicle, double time);

// Velocity change of the vehicle since t = 0, m/s, reference axes (integral of the above).
Vec3 vehicle_velocity_change(const VehicleMotion& vehicle, double time);

} // namespace cvs
