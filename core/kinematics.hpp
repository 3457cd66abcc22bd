// Position and velocity kinematics of the segment tree: joint transforms, motion subspaces,
// segment attitudes, positions and spatial velocities, from the generalized coordinates.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace cvs {

void compute_kinematics(const Model& model, State& state);

// The largest departure from unit length of the ball and free joints' quaternions in q (0 without
// them). The joints hold exactly (reduced coordinates), and the kinematics normalise each
// quaternion before use, so this is the one constraint the integration can drift from.
double quaternion_norm_drift(const Model& model, const State& state);

// Rotation of the child joint frame against the parent's for an Euler joint's angles:
// passive_z(spin) * passive_x(nutation) * passive_z(precession) (ATB EULRAD: z-x-z).
Mat3 euler_joint_rotation(const Vec3& precession_nutation_spin);

} // namespace cvs
