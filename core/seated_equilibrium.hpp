// Seating an occupant at rest before t = 0 (Model::seating; CVS-IV's positioning routine, ATB
// EQUILB): KINSOL drives the accelerations of the root's x, z and pitch and of every unlocked pin
// or Euler axis to zero at zero velocity, then the locked axes get their maximum torques from
// their static torques, and the figures the report accepts a seated start by are measured.
#pragma once

#include "core/model.hpp"

#include <string>
#include <vector>

namespace cvs {

struct SeatedEquilibrium {
  int iterations = 0;           // KINSOL's nonlinear iterations
  double residual = 0.0;        // largest dof acceleration left, in g (lengths scaled by 0.1 m for angles)
  double weight = 0.0;          // N, of every segment
  double vertical_contact_force = 0.0; // N, of the vehicle's surfaces on the segments, upwards
  double largest_acceleration = 0.0;   // m/s^2, of any segment's CG at t = 0 (locks it overloads broken)
  int unlocked_at_start = 0;           // locked axes whose static torque exceeds their maximum
  std::string largest_acceleration_segment;
  Vec3 root_position = Vec3::Zero();   // m, found
  double root_pitch_change = 0.0;      // rad, from the case's orientation
  // The locked axes whose maximum torque was set: joint name (with its axis), static torque, N m.
  struct LockedTorque {
    std::string joint;
    double static_torque = 0.0;
    double max_torque = 0.0;
  };
  std::vector<LockedTorque> locked_torques;
};

// Settles `model`'s initial state as Model::seating says and sets the locked axes' maximum torques.
// Throws std::runtime_error when KINSOL finds no balance (the message names the largest residual).
SeatedEquilibrium settle_seated_occupant(Model& model);

} // namespace cvs
