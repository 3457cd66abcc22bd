#include "pipeline/measured/reference_solutions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

TEST(JacobiSn, LimitsAreSineAndHyperbolicTangent) {
  for (double u : {0.1, 0.7, 1.3, 2.5}) {
    EXPECT_NEAR(jacobi_sn(u, 0.0), std::sin(u), 1e-14);
    EXPECT_NEAR(jacobi_sn(u, 1.0 - 1e-12), std::tanh(u), 1e-5);
  }
  // sn(K(k), k) = 1; K(sin 27 deg) = 1.6627159584913698 (AGM).
  EXPECT_NEAR(jacobi_sn(1.6627159584913698, std::sin(27.0 * std::numbers::pi / 180.0)), 1.0, 1e-13);
}

TEST(CompoundPendulumSwing, StartsAtTheReleaseAndCrossesZeroAtTheQuarterPeriod) {
  const double omega = 2.2550930618084735, release = -54.0 * std::numbers::pi / 180.0;
  const Signal swing = compound_pendulum_swing(release, omega, 1.6, 1e-4);
  EXPECT_NEAR(swing.values.front(), release, 1e-12);
  const double quarter = 1.6627159584913698 / omega;
  const std::size_t k = static_cast<std::size_t>(std::round(quarter / 1e-4));
  EXPECT_NEAR(swing.values[k], 0.0, omega * 1e-4);
  // Energy: (d theta/dt)^2 = 2 Omega^2 (cos theta - cos theta0), by central differences.
  for (std::size_t i = 1000; i + 1 < swing.values.size(); i += 1000) {
    const double rate = (swing.values[i + 1] - swing.values[i - 1]) / 2e-4;
    EXPECT_NEAR(rate * rate, 2 * omega * omega * (std::cos(swing.values[i]) - std::cos(release)), 1e-5);
  }
}

TEST(LinearFreeResponse, SingleDampedOscillatorMatchesItsClosedForm) {
  // m x'' + c x' + k x = 0, x(0) = 1: x = e^{-a t}(cos b t + a/b sin b t).
  Eigen::MatrixXd m(1, 1), c(1, 1), k(1, 1);
  m << 2.0;
  c << 0.8;
  k << 50.0;
  const auto response = linear_free_response(m, c, k, Eigen::VectorXd::Ones(1), 1.0, 1e-3);
  const double a = 0.8 / (2 * 2.0), b = std::sqrt(50.0 / 2.0 - a * a);
  for (std::size_t i = 0; i < response.size(); i += 50) {
    const double t = i * 1e-3;
    EXPECT_NEAR(response[i][0], std::exp(-a * t) * (std::cos(b * t) + a / b * std::sin(b * t)), 1e-10);
  }
}

} // namespace
} // namespace cvs
