#include "core/force_function.hpp"

#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace cvs {
namespace {

// Trapezoid rule on a fine grid, to check the exact integrals independently.
double numeric_integral(const ForceFunction& f, double a, double b, int n = 200000) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x0 = a + (b - a) * i / n, x1 = a + (b - a) * (i + 1) / n;
    sum += 0.5 * (evaluate(f, x0) + evaluate(f, x1)) * (x1 - x0);
  }
  return sum;
}

TEST(ForceFunction, HoneycombTableInterpolatesLinearly) {
  const ForceFunction f = test::honeycomb_t8();
  EXPECT_EQ(f.start, 0.0);
  EXPECT_DOUBLE_EQ(evaluate(f, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(evaluate(f, 0.7), 1000.0);
  EXPECT_DOUBLE_EQ(evaluate(f, 1.1), 960.0);
  EXPECT_NEAR(evaluate(f, 0.15), 120.0, 1e-12);
  EXPECT_NEAR(evaluate(f, 0.95), 970.0, 1e-12);
  EXPECT_NEAR(evaluate(f, 1.05), 955.0, 1e-12);
  EXPECT_NEAR(evaluate(f, 3.0), 960.0, 1e-12);
}

TEST(ForceFunction, TableExtrapolatesTheFirstSegmentDownwardAndHoldsTheLastValue) {
  const ForceFunction f = test::honeycomb_t8();
  EXPECT_NEAR(evaluate(f, -0.1), -50.0, 1e-12); // first segment, slope 500
  EXPECT_NEAR(evaluate(f, -1.0), -500.0, 1e-12);
  EXPECT_DOUBLE_EQ(evaluate(f, 5.0), 960.0);
  EXPECT_DOUBLE_EQ(evaluate(f, 6.0), 960.0);
  EXPECT_DOUBLE_EQ(evaluate(f, 1e6), 960.0);
}

TEST(ForceFunction, TableSlopeIsTheSegmentEndingAtAPoint) {
  const ForceFunction f = test::honeycomb_t8();
  EXPECT_NEAR(slope(f, 0.15), 1400.0, 1e-9);
  EXPECT_NEAR(slope(f, 0.1), 500.0, 1e-9);  // at a point: the segment ending there
  EXPECT_NEAR(slope(f, -2.0), 500.0, 1e-9); // extrapolated first segment
  EXPECT_NEAR(slope(f, 0.95), -400.0, 1e-9);
  EXPECT_NEAR(slope(f, 3.0), 0.0, 1e-12);
  EXPECT_EQ(slope(f, 7.0), 0.0); // held
}

TEST(ForceFunction, TableIntegralIsExact) {
  const ForceFunction f = test::honeycomb_t8();
  // Trapezoids of the table: 2.5 + 12 + 26.5 + 43.5 + 64 + 84 + 96.5 + 100 + 99.5 + 97 = 625.5.
  EXPECT_NEAR(integral(f, 0.0, 1.0), 625.5, 1e-10);
  EXPECT_NEAR(integral(f, 0.0, 1.1), 721.0, 1e-10);
  EXPECT_NEAR(integral(f, 0.0, 5.0), 721.0 + 960.0 * 3.9, 1e-9);
  // Beyond the table the integral continues with the end value.
  EXPECT_NEAR(integral(f, 0.0, 6.5), 721.0 + 960.0 * 5.4, 1e-9);
  EXPECT_NEAR(integral(f, 5.5, 6.5), 960.0, 1e-10);
  // Inside segments and across points: 0.15..0.2 gives 7.75, 0.2..0.25 gives 11.375.
  EXPECT_NEAR(integral(f, 0.15, 0.25), 19.125, 1e-12);
  EXPECT_NEAR(integral(f, 0.25, 0.15), -19.125, 1e-12);
  EXPECT_NEAR(integral(f, 0.2, 0.2), 0.0, 1e-15);
  // Below the table, along the extrapolated first segment.
  EXPECT_NEAR(integral(f, -0.1, 0.0), -2.5, 1e-12);
  EXPECT_NEAR(integral(f, -0.37, 5.81), numeric_integral(f, -0.37, 5.81), 1e-6);
  EXPECT_NEAR(integral(f, 0.123, 0.987), numeric_integral(f, 0.123, 0.987), 1e-6);
}

TEST(ForceFunction, ConstantFunctionsOfAppendixB) {
  // Functions 2, 3 and 4: "FUNCTION IS CONSTANT 0.250000 / 0.010000 / 0.954000".
  for (double c : {0.25, 0.01, 0.954}) {
    const ForceFunction f = constant_function(c);
    EXPECT_EQ(f.start, 0.0);
    EXPECT_EQ(evaluate(f, -3.0), c);
    EXPECT_EQ(evaluate(f, 0.0), c);
    EXPECT_EQ(evaluate(f, 1e9), c);
    EXPECT_EQ(slope(f, 2.0), 0.0);
    EXPECT_NEAR(integral(f, -1.0, 4.0), 5.0 * c, 1e-15);
  }
}

TEST(ForceFunction, AppendixBVariableFrictionTable) {
  // Function 5: (0, 0.25) (2.9, 0.25) (3.1, 3.0), D1 = -3.1.
  const ForceFunction f = table_function({0.0, 2.9, 3.1}, {0.25, 0.25, 3.0});
  EXPECT_NEAR(evaluate(f, 1.0), 0.25, 1e-15);
  EXPECT_NEAR(evaluate(f, 3.0), 1.625, 1e-12);
  EXPECT_NEAR(evaluate(f, 4.0), 3.0, 1e-15);
  EXPECT_NEAR(evaluate(f, -1.0), 0.25, 1e-15);
  EXPECT_NEAR(integral(f, 0.0, 3.1), 0.25 * 2.9 + 0.2 * (0.25 + 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(integral(f, 0.0, 4.1), 0.25 * 2.9 + 0.2 * 1.625 + 3.0, 1e-12);
}

TEST(ForceFunction, PolynomialPartIsInTheArgumentItselfAndHoldsItsEndValue) {
  // F = 2 + 3x + 0.5x^2 - 0.1x^5 from D0 = 0.5 to D1 = 2.
  const ForceFunction f = polynomial_function({2.0, 3.0, 0.5, 0.0, 0.0, -0.1}, 0.5, 2.0);
  auto p = [](double x) { return 2.0 + 3.0 * x + 0.5 * x * x - 0.1 * x * x * x * x * x; };
  auto q = [](double x) { return 2.0 * x + 1.5 * x * x + x * x * x / 6.0 - x * x * x * x * x * x / 60.0; };
  EXPECT_EQ(f.start, 0.5);
  EXPECT_NEAR(evaluate(f, 1.3), p(1.3), 1e-12);
  EXPECT_NEAR(evaluate(f, 0.2), p(0.2), 1e-12); // below D0: the polynomial as written
  EXPECT_NEAR(slope(f, 1.3), 3.0 + 1.3 - 0.5 * 1.3 * 1.3 * 1.3 * 1.3, 1e-12);
  EXPECT_NEAR(evaluate(f, 2.0), p(2.0), 1e-12);
  EXPECT_NEAR(evaluate(f, 3.0), p(2.0), 1e-12); // held above D1
  EXPECT_EQ(slope(f, 3.0), 0.0);
  EXPECT_NEAR(integral(f, 0.5, 1.7), q(1.7) - q(0.5), 1e-12);
  EXPECT_NEAR(integral(f, 0.5, 3.0), q(2.0) - q(0.5) + p(2.0) * 1.0, 1e-12);
  EXPECT_NEAR(integral(f, 0.5, 3.0), numeric_integral(f, 0.5, 3.0), 1e-7);
}

TEST(ForceFunction, TwoPartsTableThenPolynomial) {
  // A table to 1.0 then a polynomial 100 + 50 (x - 1) ... written as 50 + 50x, to 2.0.
  ForceFunction f = table_function({0.0, 0.5, 1.0}, {0.0, 20.0, 100.0});
  f.parts.push_back(polynomial_part({50.0, 50.0}, 2.0));
  validate(f);
  EXPECT_NEAR(evaluate(f, 1.0), 100.0, 1e-12); // the boundary belongs to the first part
  EXPECT_NEAR(slope(f, 1.0), 160.0, 1e-12);
  EXPECT_NEAR(evaluate(f, 1.5), 125.0, 1e-12);
  EXPECT_NEAR(slope(f, 1.5), 50.0, 1e-12);
  EXPECT_NEAR(evaluate(f, 2.5), 150.0, 1e-12);
  EXPECT_NEAR(integral(f, 0.0, 2.5), 5.0 + 30.0 + 125.0 + 75.0, 1e-12);
  EXPECT_NEAR(integral(f, 0.75, 1.25), numeric_integral(f, 0.75, 1.25), 1e-7);
}

TEST(ForceFunction, TwoPartsTableThenTable) {
  // The second table starts above the first part's end: its first segment is extrapolated
  // down to that end, like any table.
  ForceFunction f = table_function({0.0, 1.0}, {0.0, 10.0});
  f.parts.push_back(table_part({1.5, 2.0}, {20.0, 30.0}, 2.0));
  validate(f);
  EXPECT_NEAR(evaluate(f, 1.25), 15.0, 1e-12);
  EXPECT_NEAR(evaluate(f, 9.0), 30.0, 1e-12);
  EXPECT_NEAR(integral(f, 0.0, 3.0), 5.0 + 20.0 + 30.0, 1e-12);
}

TEST(ForceFunction, RejectsBadTables) {
  EXPECT_THROW(table_function({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(table_function({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(table_function({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(table_function({1.0, 0.0}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(polynomial_function({1.0}, 1.0, 0.5), std::invalid_argument);
  ForceFunction f = table_function({0.0, 1.0}, {0.0, 1.0});
  f.parts.push_back(polynomial_part({1.0}, 0.5)); // ends before the first part
  EXPECT_THROW(validate(f), std::invalid_argument);
  EXPECT_THROW(validate(ForceFunction{}), std::invalid_argument);
}

} // namespace
} // namespace cvs
