#include "core/joint_characteristics.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {
// Full-Coulomb speed used when a case gives zero: the ramp becomes a step (rad/s).
constexpr double smallest_full_coulomb_speed = 1e-6;
// Rebound speed over which a stop's torque falls from its loading value to its unloading share
// (rad/s, 1 deg/s). CVS switches at once when the rate turns; a joint held in its stop by a steady
// load then chatters between the two branches and an implicit integrator cannot step past it.
constexpr double stop_unloading_speed = 0.017453292519943295;

double stop_torque_magnitude(const JointSpring& spring, double excess) {
  return excess * excess * (spring.quadratic + spring.cubic * excess);
}
} // namespace

double spring_loading_torque(const JointSpring& spring, double angle) {
  double torque = spring.linear * angle;
  const double excess = std::abs(angle) - spring.stop;
  if (excess > 0.0) torque += std::copysign(stop_torque_magnitude(spring, excess), angle);
  return torque;
}

double spring_torque(const JointSpring& spring, double angle, double rate) {
  double torque = spring.linear * angle;
  const double excess = std::abs(angle) - spring.stop;
  if (excess > 0.0) {
    double stop_part = stop_torque_magnitude(spring, excess);
    if (angle * rate < 0.0) {
      const double x = std::min(1.0, std::abs(rate) / stop_unloading_speed);
      stop_part *= 1.0 - (1.0 - spring.energy_dissipation) * x * (2.0 - x);
    }
    torque += std::copysign(stop_part, angle);
  }
  return torque;
}

double spring_potential(const JointSpring& spring, double angle) {
  double energy = 0.5 * spring.linear * angle * angle;
  const double excess = std::abs(angle) - spring.stop;
  if (excess > 0.0)
    energy += excess * excess * excess * (spring.quadratic / 3.0 + spring.cubic * excess / 4.0);
  return energy;
}

double coulomb_torque(const JointDamping& damping, double speed) {
  const double full = std::max(damping.full_coulomb_speed, smallest_full_coulomb_speed);
  const double x = std::min(1.0, std::abs(speed) / full);
  return damping.coulomb * x * (2.0 - x);
}

double damping_coefficient(const JointDamping& damping, double speed) {
  const double full = std::max(damping.full_coulomb_speed, smallest_full_coulomb_speed);
  speed = std::abs(speed);
  // F_c x (2 - x) / speed with x = speed / full: F_c (2 - speed/full) / full below full speed.
  const double coulomb_per_speed =
      speed < full ? damping.coulomb * (2.0 - speed / full) / full : damping.coulomb / speed;
  return damping.viscous + coulomb_per_speed;
}

} // namespace cvs
