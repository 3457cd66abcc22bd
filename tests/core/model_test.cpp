// The joint model's own facts: which axes of each joint type carry a spring.
#include "core/model.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace {

TEST(SpringAxisCount, PinHasItsFlexureBallFlexureAndTorsionEulerThreeAxesFreeNone) {
  EXPECT_EQ(spring_axis_count(JointType::pin), 1);
  EXPECT_EQ(spring_axis_count(JointType::ball), 2);
  EXPECT_EQ(spring_axis_count(JointType::euler), 3);
  EXPECT_EQ(spring_axis_count(JointType::free), 0);
}

} // namespace
} // namespace cvs
