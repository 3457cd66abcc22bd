// NaN-aware equality of two value vectors: a missing sample (NaN) must stay missing, every other
// value must be equal exactly.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cvs::test {

inline void expect_same_values(const std::vector<double>& expected, const std::vector<double>& actual) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (std::isnan(expected[i])) EXPECT_TRUE(std::isnan(actual[i])) << "sample " << i;
    else EXPECT_EQ(actual[i], expected[i]) << "sample " << i;
  }
}

} // namespace cvs::test
