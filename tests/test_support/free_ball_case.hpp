// The studies' analytic test case: a free 10 lb ball, at rest at the origin unless a study moves
// it, under gravity `gravity_z` (in/s^2, Z down) or none, run to `end_time`; its scalar z_end is
// z(T) = z0 + v0 T + g T^2 / 2. A study that sets the weight to zero or below makes it fail.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace cvs::test {

inline nlohmann::json free_ball_case(const std::string& name, double gravity_z, double end_time) {
  nlohmann::json ball = nlohmann::json::parse(R"({
    "description": "A free ball moving along z: z(T) = z0 + v0 T + g T^2 / 2; its weight must be positive.",
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "BALL", "weight": 10.0, "inertia": [0.1, 0.1, 0.1]}],
    "initial_state": {"segments": {"BALL": {"position": [0, 0, 0], "velocity": [0, 0, 0]}}},
    "solver": {"method": "adams", "relative_tolerance": 1e-10, "absolute_tolerance": 1e-12, "output_interval": 0.01},
    "outputs": [{"name": "ball", "kind": "segment_position", "segment": "BALL", "components": ["z"], "unit": "in"}],
    "scalars": [{"name": "z_end", "channel": "ball.z", "statistic": "value_at"}]
  })");
  ball["name"] = name;
  if (gravity_z != 0.0) ball["gravity"] = {0.0, 0.0, gravity_z};
  ball["solver"]["end_time"] = end_time;
  ball["scalars"][0]["at"] = end_time;
  return ball;
}

} // namespace cvs::test
