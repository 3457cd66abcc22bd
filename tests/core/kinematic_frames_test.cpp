#include "core/kinematic_frames.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace {

TEST(KinematicFrames, IntervalIsRoundAboutAHundredthOfTheRunAndAWholeNumberOfOutputs) {
  EXPECT_NEAR(kinematic_frame_interval(0.14, 1e-4), 0.002, 1e-15) << "the sled: every 20 ms a frame";
  EXPECT_NEAR(kinematic_frame_interval(0.3, 1e-4), 0.005, 1e-15);
  EXPECT_NEAR(kinematic_frame_interval(1.0, 1e-3), 0.01, 1e-15);
  EXPECT_NEAR(kinematic_frame_interval(0.01, 1e-3), 0.001, 1e-15) << "never finer than the outputs";
  EXPECT_NEAR(kinematic_frame_interval(1.0, 0.003), 0.009, 1e-15) << "a whole number of outputs";
}

TEST(KinematicFrames, ARunKeepsItsFramesWithTheSegmentsWhereTheyAre) {
  // A pin pendulum with a sphere at its CG, 0.2 s at 1 ms: frames every 2 ms.
  Model model = test::pin_pendulum(2.0, 0.05, 0.3, 0.4, 0.0);
  model.segments[0].ellipsoids.push_back({"ball", Vec3::Constant(0.05), Vec3::Zero(), Mat3::Identity()});
  model.solver.end_time = 0.2;
  model.solver.output_interval = 1e-3;
  const Results results = simulate(model);
  const Kinematics& kinematics = results.kinematics;
  ASSERT_EQ(kinematics.segments.size(), 1u);
  ASSERT_EQ(kinematics.ellipsoids.size(), 1u);
  ASSERT_EQ(kinematics.frames.size(), 101u);
  for (const KinematicFrame& frame : kinematics.frames) {
    // The CG stays on its 0.3 m circle about the pivot.
    const auto& p = frame.positions[0];
    EXPECT_NEAR(std::hypot(p[0], p[2]), 0.3, 1e-6);
  }
  EXPECT_NEAR(kinematics.frames[50].time, 0.1, 1e-12);
}

} // namespace
} // namespace cvs
