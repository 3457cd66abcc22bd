#include "core/vehicle_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cvs {

namespace {
double table_deceleration(const VehicleMotion& vehicle, double time) {
  const auto& t = vehicle.table_time;
  const auto& a = vehicle.table_deceleration;
  if (t.empty()) return 0.0;
  if (time <= t.front()) return a.front();
  if (time >= t.back()) return a.back();
  const auto upper = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = static_cast<std::size_t>(upper - t.begin());
  const double fraction = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return a[i - 1] + fraction * (a[i] - a[i - 1]);
}
} // namespace

Vec3 vehicle_acceleration(const VehicleMotion& vehicle, double time) {
  switch (vehicle.kind) {
    case VehicleMotion::Kind::none: return Vec3::Zero();
    case VehicleMotion::Kind::half_sine: {
      if (time < 0.0 || time > vehicle.duration || vehicle.duration <= 0.0) return Vec3::Zero();
      const double amplitude = std::numbers::pi * vehicle.initial_speed / (2.0 * vehicle.duration);
      return -amplitude * std::sin(std::numbers::pi * time / vehicle.duration) * vehicle.direction;
    }
    case VehicleMotion::Kind::table: return -table_deceleration(vehicle, time) * vehicle.direction;
  }
  return Vec3::Zero();
}

Vec3 vehicle_velocity_change(const VehicleMotion& vehicle, double time) {
  switch (vehicle.kind) {
    case VehicleMotion::Kind::none: return Vec3::Zero();
    case VehicleMotion::Kind::half_sine: {
      if (vehicle.duration <= 0.0 || time <= 0.0) return Vec3::Zero();
      const double clipped = std::min(time, vehicle.duration);
      const double fraction = 0.5 * (1.0 - std::cos(std::numbers::pi * clipped / vehicle.duration));
      return -vehicle.initial_speed * fraction * vehicle.direction;
    }
    case VehicleMotion::Kind::table: {
      // Trapezoidal integral of the piecewise-linear table.
      const auto& t = vehicle.table_time;
      const auto& a = vehicle.table_deceleration;
      double change = 0.0;
      double previous_time = 0.0, previous_value = table_deceleration(vehicle, 0.0);
      for (std::size_t i = 0; i < t.size() && t[i] < time; ++i) {
        if (t[i] <= 0.0) continue;
        change += 0.5 * (previous_value + a[i]) * (t[i] - previous_time);
        previous_time = t[i];
        previous_value = a[i];
      }
      const double last = table_deceleration(vehicle, time);
      change += 0.5 * (previous_value + last) * (time - previous_time);
      return -change * vehicle.direction;
    }
  }
  return Vec3::Zero();
}

} // namespace cvs
