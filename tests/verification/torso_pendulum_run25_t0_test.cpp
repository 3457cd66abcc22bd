// Code-to-code check of the whole dynamics against CVS-IV's own time-zero output for torso
// pendulum run 25 (the report's Appendix B): joint forces and torques, segment linear and
// angular accelerations, printed here as a table beside the report's values.
#include "tests/verification/verification_case.hpp"

#include <cmath>
#include <cstdio>

namespace cvs {
namespace {

struct Printed {
  const char* channel;
  double value;
  double absolute_tolerance; // used only where the printed value is a small difference of large terms
};

// Appendix B, "MAIN3D FUNCTIONS FOR TIME = 0.0 SEC." (joint forces lb, torques in-lb,
// angular accelerations rad/s^2 in segment axes, linear accelerations g in inertial axes).
const Printed appendix_b[] = {
    {"joint.PP.force.x", 7.0091, 0}, {"joint.PP.force.z", -193.7481, 0},
    {"joint.P.force.x", 6.0887, 0}, {"joint.P.force.z", -77.8282, 0},
    {"joint.W.force.x", 6.1748, 0}, {"joint.W.force.z", -75.2710, 0},
    {"joint.PT.force.x", -8.4198, 0}, {"joint.PT.force.z", 292.9859, 0},
    {"joint.PP.torque.y", -423.33888, 0}, {"joint.P.torque.y", -88.26310, 0},
    {"joint.W.torque.y", -94.48549, 0},
    {"PEND.angular_accel.y", 3.64890e-2, 0.001}, {"LT.angular_accel.y", -3.64890e-2, 0.001},
    {"CT.angular_accel.y", 19.1665, 0}, {"UT.angular_accel.y", -20.3723, 0},
    {"PEND.accel.x", 0.019498, 0}, {"PEND.accel.z", -0.371635, 0},
    {"LT.accel.x", 0.013989, 0}, {"LT.accel.z", -0.761701, 0},
    {"CT.accel.x", -0.062406, 0}, {"CT.accel.z", -0.853006, 0},
    {"UT.accel.x", 0.163181, 0}, {"UT.accel.z", -0.989193, 0},
};

TEST(ReportAppendixB, TorsoPendulumRun25TimeZeroAgreesWithCvsIvOutputWithinHalfAPercent) {
  const Results results = test::run_verification_case("torso_pendulum_run25_t0");
  std::printf("%-22s %14s %14s %9s\n", "channel", "CVS-IV (1977)", "cvs-validate", "error %");
  for (const Printed& printed : appendix_b) {
    const double simulated = test::channel_values(results, printed.channel).front();
    const double error = simulated - printed.value;
    std::printf("%-22s %14.6g %14.6g %9.3f\n", printed.channel, printed.value, simulated, 100.0 * error / std::abs(printed.value));
    if (printed.absolute_tolerance > 0.0)
      EXPECT_NEAR(simulated, printed.value, printed.absolute_tolerance) << printed.channel;
    else
      EXPECT_NEAR(simulated, printed.value, 0.005 * std::abs(printed.value)) << printed.channel;
  }
  // The pivot is frictionless and the motion planar: no torque at PT, nothing out of plane.
  EXPECT_NEAR(test::channel_values(results, "joint.PT.torque.y").front(), 0.0, 1e-9);
  EXPECT_NEAR(test::channel_values(results, "joint.P.force.y").front(), 0.0, 1e-9);
}

} // namespace
} // namespace cvs
