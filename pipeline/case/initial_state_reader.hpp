// The case's "initial_state": each joint's coordinates and rates, given either as the joint's own
// coordinates or as the absolute attitude and angular velocity of its child segment (a free
// joint's segment also by position and velocity), resolved in tree order into model.initial_state.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/joint_reader.hpp"
#include "pipeline/json/json_reader.hpp"

#include <optional>
#include <vector>

namespace cvs {

// `sources` are connect_joints' (one per model joint); absent values are zero (Euler: the centre).
void read_initial_state(const std::optional<JsonValue>& value, Model& model, const std::vector<JointSource>& sources);

} // namespace cvs
