#include "core/joint_coordinates.hpp"

#include "core/kinematics.hpp"
#include "core/rotation.hpp"

#include <Eigen/Dense>

#include <algorithm>

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace cvs {

namespace {

constexpr double rotation_tolerance = 1e-6;
constexpr double rate_tolerance = 1e-6;

// `angle` plus whole turns, brought within half a turn of `center`.
double nearest_turn(double angle, double center) {
  return center + std::remainder(angle - center, 2.0 * std::numbers::pi);
}

std::string degrees_text(const Vec3& angles) {
  std::ostringstream text;
  text << angles.x() / degree << ", " << angles.y() / degree << ", " << angles.z() / degree;
  return text.str();
}

} // namespace

Mat3 euler_rate_matrix(const Vec3& angles) {
  Mat3 rates;
  rates.col(0) = euler_joint_rotation(angles) * Vec3::UnitZ();
  rates.col(1) = passive_z(angles[2]) * Vec3::UnitX();
  rates.col(2) = Vec3::UnitZ();
  return rates;
}

Vec3 euler_angles_near(const Mat3& r, const Vec3& center) {
  // R = Rz(s) Rx(n) Rz(p) (ATB EULRAD): R(2,2) = cos n, R(2,0) = sin n sin p, R(2,1) = -sin n cos p,
  // R(0,2) = sin s sin n, R(1,2) = cos s sin n.
  const double nutation = std::acos(std::clamp(r(2, 2), -1.0, 1.0));
  auto wrapped = [&center](Vec3 angles) {
    for (int i = 0; i < 3; ++i) angles[i] = nearest_turn(angles[i], center[i]);
    return angles;
  };
  if (std::sin(nutation) < 1e-9) {
    // Gimbal lock: only precession + spin (or their difference) is defined; keep the centre's precession.
    Vec3 angles(center[0], nutation, 0.0);
    const Mat3 spin_only = r * (passive_x(angles[1]) * passive_z(angles[0])).transpose();
    angles[2] = std::atan2(spin_only(0, 1), spin_only(0, 0));
    return wrapped(angles);
  }
  const Vec3 first = wrapped({std::atan2(r(2, 0), -r(2, 1)), nutation, std::atan2(r(0, 2), r(1, 2))});
  const Vec3 second = wrapped({std::atan2(-r(2, 0), r(2, 1)), -nutation, std::atan2(-r(0, 2), -r(1, 2))});
  return (first - center).squaredNorm() <= (second - center).squaredNorm() ? first : second;
}

JointInitialState joint_state_from_segments(const Joint& joint, const SegmentAttitude& parent,
                                            const SegmentAttitude& child) {
  JointInitialState state;
  if (joint.type == JointType::free) {
    state.relative_rotation = child.attitude;
    state.angular_velocity = child.attitude.transpose() * child.angular_velocity;
    return state;
  }
  const Mat3 parent_to_child = child.attitude * parent.attitude.transpose();
  const Mat3 relative = joint.frame_in_child * parent_to_child * joint.frame_in_parent.transpose();
  const Vec3 relative_rate =
      joint.frame_in_child * (child.angular_velocity - parent_to_child * parent.angular_velocity);
  state.relative_rotation = relative;
  switch (joint.type) {
    case JointType::ball:
      state.rates = relative_rate;
      break;
    case JointType::pin: {
      const double angle = std::atan2(relative(2, 0), relative(0, 0));
      if ((relative - passive_y(angle)).cwiseAbs().maxCoeff() > rotation_tolerance)
        throw std::invalid_argument("the segments' attitudes are not a rotation about the pin's y axis (pin angle "
                                    "would be " + std::to_string(angle / degree) + " deg)");
      const double off_axis = std::hypot(relative_rate.x(), relative_rate.z());
      if (off_axis > rate_tolerance * (1.0 + relative_rate.norm()))
        throw std::invalid_argument("the segments' angular velocities turn the pin about an axis other than its y axis");
      state.angles[0] = angle;
      state.rates[0] = relative_rate.y();
      state.relative_rotation = passive_y(angle);
      break;
    }
    case JointType::euler: {
      state.angles = euler_angles_near(relative, joint.symmetry_center);
      if ((euler_joint_rotation(state.angles) - relative).cwiseAbs().maxCoeff() > rotation_tolerance)
        throw std::invalid_argument("no Euler angles reproduce the relative rotation (found " +
                                    degrees_text(state.angles) + " deg)");
      const Mat3 rate_matrix = euler_rate_matrix(state.angles);
      state.rates = rate_matrix.completeOrthogonalDecomposition().solve(relative_rate);
      if ((rate_matrix * state.rates - relative_rate).norm() > rate_tolerance * (1.0 + relative_rate.norm()))
        throw std::invalid_argument("the relative angular velocity cannot be produced by the Euler angle rates at "
                                    "these angles (gimbal lock at nutation " +
                                    std::to_string(state.angles[1] / degree) + " deg)");
      state.relative_rotation = euler_joint_rotation(state.angles);
      break;
    }
    case JointType::free:
      break;
  }
  return state;
}

SegmentAttitude child_attitude_from_joint(const Joint& joint, const JointInitialState& state,
                                          const SegmentAttitude& parent) {
  if (joint.type == JointType::free)
    return {state.relative_rotation, state.relative_rotation * state.angular_velocity};
  Vec3 relative_rate = Vec3::Zero();
  switch (joint.type) {
    case JointType::ball: relative_rate = state.rates; break;
    case JointType::pin: relative_rate = Vec3(0.0, state.rates[0], 0.0); break;
    case JointType::euler: relative_rate = euler_rate_matrix(state.angles) * state.rates; break;
    case JointType::free: break;
  }
  const Mat3 parent_to_child = joint.frame_in_child.transpose() * state.relative_rotation * joint.frame_in_parent;
  return {parent_to_child * parent.attitude,
          parent_to_child * parent.angular_velocity + joint.frame_in_child.transpose() * relative_rate};
}

} // namespace cvs
