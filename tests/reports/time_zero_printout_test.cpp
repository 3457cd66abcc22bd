// The time-zero printout's layout: segments and joints found from their channels, each value
// the channel's first sample in its column, "-" where a channel is missing.
#include "reports/time_zero_printout.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace time_zero_printout_test {

Channel channel_of(const std::string& name, double first) {
  Channel channel;
  channel.name = name;
  channel.values = {first, first + 1.0};
  return channel;
}

TEST(TimeZeroPrintout, EachSegmentAndJointRowHoldsItsFirstSamplesInTheirColumns) {
  Results results;
  results.time = {0.0, 0.001};
  for (const char* c : {"yaw", "pitch", "roll"}) results.channels.push_back(channel_of(std::string("UT.orientation.") + c, 0.0));
  results.channels.back().values.front() = 180.0;
  results.channels.push_back(channel_of("UT.angular_accel.y", -20.3723));
  results.channels.push_back(channel_of("UT.accel.z", -0.989193));
  results.channels.push_back(channel_of("joint.PP.force.x", 7.0091));
  results.channels.push_back(channel_of("joint.PP.torque.y", -423.33888));
  const std::string text = time_zero_printout(results);
  EXPECT_NE(text.find("MAIN3D FUNCTIONS FOR TIME = 0 SEC."), std::string::npos);
  // UT: yaw, pitch, roll, three missing angular velocities, x missing, then -20.3723, z missing.
  EXPECT_NE(text.find("UT                  0            0          180            -            -            -            -     -20.3723            -\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("UT                  -            -            -            -            -            -            -            -    -0.989193\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("PP             7.0091            -            -            -     -423.339            -\n"), std::string::npos) << text;
}

} // namespace time_zero_printout_test
} // namespace cvs
