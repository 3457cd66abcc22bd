// A ball dropped 0.1 m onto a stiff floor: with steps free to grow over its smooth free fall, one
// step jumps the whole contact and the ball falls through; the run says so, naming the contact,
// the plane and the step. With a step limit it bounces and nothing is said.
#include "core/contact_pass_through.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace cvs {
namespace {

Results dropped_ball(double max_step) {
  const double radius = 0.05, drop = 0.1;
  Model model = test::sphere_over_floor("ball_drop", 1.0, radius, Vec3(0.0, 0.0, -(drop + radius)), Vec3::Zero(),
                                        test::linear_force_deflection(1.0e5));
  model.solver.end_time = 0.3;
  model.solver.output_interval = 1e-3;
  model.solver.max_step = max_step;
  model.outputs.push_back(test::output_request("ball.position", OutputRequest::Kind::segment_position, 0, {"z"}));
  finalize_model(model);
  return simulate(model);
}

std::string pass_through_message(const Results& results) {
  const auto found = std::find_if(results.messages.begin(), results.messages.end(),
                                  [](const std::string& message) { return message.find("went through plane") != std::string::npos; });
  return found == results.messages.end() ? std::string() : *found;
}

TEST(ContactPassThrough, ABallThatFallsThroughTheFloorInOneStepIsReported) {
  const Results results = dropped_ball(0.0);
  ASSERT_GT(results.find_channel("ball.position.z")->values.back(), 0.0) << "the ball should have gone through";
  const std::string message = pass_through_message(results);
  EXPECT_NE(message.find("contact floor: the ellipsoid of ball went through plane floor between t = "), std::string::npos)
      << message;
  EXPECT_NE(message.find("set a smaller max_step"), std::string::npos);
}

TEST(ContactPassThrough, ABallThatBouncesIsNotReported) {
  const Results results = dropped_ball(1e-3);
  EXPECT_LT(results.find_channel("ball.position.z")->values.back(), 0.0) << "the ball should bounce";
  EXPECT_EQ(pass_through_message(results), "");
}

} // namespace
} // namespace cvs
