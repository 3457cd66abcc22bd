// Conversions between a joint's own initial coordinates and the absolute attitudes and angular
// velocities of the two segments it connects (used to resolve a case's initial_state).
//
// With D the attitude of a segment (rows = its axes in reference axes; D = I for the reference),
// D1/D2 the joint frames in the parent/child and C = D_child * D_parent^T:
//   R_rel = D2 * C * D1^T                  (x_child_joint = R_rel * x_parent_joint)
//   w_rel = D2 * (w_child - C * w_parent)  (each w in its own segment's axes; w_rel in child joint axes)
// Pin: R_rel = passive_y(angle), rate = w_rel.y. Euler (z-x-z, ATB EULRAD): R_rel = passive_z(spin) passive_x(nutation)
// passive_z(precession) and w_rel = A * rates with columns R_rel e_z, passive_z(spin) e_x, e_z.
// Free: R_rel = D_child, angular and linear velocity in reference axes.
#pragma once

#include "core/model.hpp"

namespace cvs {

// Absolute motion of one segment: attitude and angular velocity in its own axes.
struct SegmentAttitude {
  Mat3 attitude = Mat3::Identity();
  Vec3 angular_velocity = Vec3::Zero();
};

// The matrix A mapping Euler angle rates to the relative angular velocity in child joint axes.
Mat3 euler_rate_matrix(const Vec3& precession_nutation_spin);

// Euler angles of a relative rotation, on the branch (and 2*pi turn) nearest to `center`.
Vec3 euler_angles_near(const Mat3& relative_rotation, const Vec3& center);

// Joint coordinates from absolute segment motions. Throws std::invalid_argument when they
// cannot be represented: a pin whose segments are not turned about its y axis (1e-6), or a
// relative angular velocity a pin or Euler joint cannot produce.
JointInitialState joint_state_from_segments(const Joint& joint, const SegmentAttitude& parent,
                                            const SegmentAttitude& child);

// Absolute motion of the child from the parent's and the joint's coordinates (relative_rotation
// and rates must be filled for every joint type; free joints use relative_rotation and
// angular_velocity).
SegmentAttitude child_attitude_from_joint(const Joint& joint, const JointInitialState& state,
                                          const SegmentAttitude& parent);

} // namespace cvs
