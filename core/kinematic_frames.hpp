// Snapshots of the model for side views and animations (Results::kinematics): the static parts
// (segment names, ellipsoids, planes, belt names) and one frame of positions, attitudes and belt
// vertices at a time.
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"
#include "core/state.hpp"

namespace cvs {

// The smallest 1, 2 or 5 x 10^n at or above `value` (> 0).
double round_up_to_1_2_5(double value);

// The frames' spacing for a run: a round 1, 2 or 5 x 10^n s giving about 100 frames over the run
// and a whole number of output intervals (0.14 s at 0.1 ms: 2 ms, so every 20 ms is a frame).
double kinematic_frame_interval(double end_time, double output_interval);

// The parts of the drawing that do not move.
Kinematics describe_kinematics(const Model& model);

// Appends the frame of `state` (kinematics done; belts as last balanced) at `time`.
void record_kinematic_frame(const Model& model, const State& state, double time, Kinematics& kinematics);

} // namespace cvs
