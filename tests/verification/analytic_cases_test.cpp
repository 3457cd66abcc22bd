// Verification cases with exact answers: the compound pendulum's elliptic-integral quarter
// period, energy conservation of a tumbling chain, and the report's linearised two-dof neck
// models of Sections 3.3 and 3.5 (their exact eigenvalues, computed in the tests' comments).
#include "tests/verification/verification_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace cvs {
namespace {

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean.
double elliptic_k(double modulus) {
  double a = 1.0, b = std::sqrt(1.0 - modulus * modulus);
  for (int i = 0; i < 40; ++i) {
    const double mean = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = mean;
  }
  return std::numbers::pi / (2.0 * a);
}

TEST(AnalyticVerification, CompoundPendulumReachesVerticalAtTheEllipticQuarterPeriod) {
  // W = 180.37 lb, I = 389.55 lb-in-s^2, r = 62.60 in, released at 54 deg:
  // T = K(sin 27 deg) / Omega, Omega^2 = m r g / (I + m r^2) (report Section 4.2.2).
  const double g = 386.088, mass = 180.37 / g, inertia = 389.55, arm = 62.60;
  const double omega = std::sqrt(mass * arm * g / (inertia + mass * arm * arm));
  const double exact = elliptic_k(std::sin(27.0 * std::numbers::pi / 180.0)) / omega;
  EXPECT_NEAR(exact, 0.7373, 5e-5);
  const Results results = test::run_verification_case("compound_pendulum");
  const auto crossings = test::upward_crossings(results.time, test::channel_values(results, "pendulum.pitch"), 0.0);
  ASSERT_FALSE(crossings.empty());
  EXPECT_NEAR(crossings.front(), exact, 0.001 * exact);
  std::printf("compound pendulum: vertical at %.6f s, exact %.6f s\n", crossings.front(), exact);
}

TEST(AnalyticVerification, FreeChainConservesEnergyToOnePartInAMillion) {
  const Results results = test::run_verification_case("free_chain_energy");
  const auto& total = test::channel_values(results, "energy.total");
  const auto& kinetic = test::channel_values(results, "energy.kinetic");
  const double scale = *std::max_element(kinetic.begin(), kinetic.end());
  double drift = 0.0;
  for (double value : total) drift = std::max(drift, std::abs(value - total.front()));
  std::printf("free chain: energy drift %.3g J of a kinetic energy up to %.4g J (%.3g)\n", drift, scale, drift / scale);
  EXPECT_LT(drift / scale, 1e-6);
  // Nothing dissipates in this chain.
  const auto& dissipated = test::channel_values(results, "energy.dissipated");
  EXPECT_LT(std::abs(dissipated.back()), 1e-9 * scale);
}

// Mean frequency from upward zero crossings after `settle` seconds.
double crossing_frequency(const Results& results, const std::string& channel, double settle) {
  const auto crossings = test::upward_crossings(results.time, test::channel_values(results, channel), 0.0);
  std::vector<double> late;
  std::copy_if(crossings.begin(), crossings.end(), std::back_inserter(late), [&](double t) { return t > settle; });
  if (late.size() < 3) throw std::runtime_error("too few oscillations in " + channel);
  return (late.size() - 1) / (late.back() - late.front());
}

TEST(AnalyticVerification, TwoJointNeckOscillatesAtReportSection33FrequencyAndDecay) {
  // Linearised two-dof system of eq. (3.1): modes 5.6566 Hz (successive peak ratio 1.3800)
  // and 19.417 Hz (ratio 3.58, decays within 0.1 s); the report measured 5.656 Hz and 1.380.
  const Results results = test::run_verification_case("neck_two_joint_oscillation");
  const double frequency = crossing_frequency(results, "head.pitch", 0.1);
  EXPECT_NEAR(frequency, 5.6566, 0.01 * 5.6566);
  const auto extremes = test::local_extremes(results.time, test::channel_values(results, "head.pitch"));
  std::vector<double> ratios;
  for (std::size_t i = 1; i < extremes.size(); ++i)
    if (extremes[i - 1].time > 0.1 && std::abs(extremes[i].value) > 1e-3)
      ratios.push_back(std::abs(extremes[i - 1].value / extremes[i].value));
  ASSERT_GE(ratios.size(), 4u);
  const double ratio = std::accumulate(ratios.begin(), ratios.end(), 0.0) / ratios.size();
  EXPECT_NEAR(ratio, 1.3800, 0.03 * 1.3800);
  std::printf("two-joint neck: %.4f Hz (exact 5.6566, measured 5.656), peak ratio %.4f (exact 1.3800, measured 1.380)\n",
              frequency, ratio);
}

struct TorsionFixture {
  const char* name;
  double damped_frequency; // Hz, exact linear two-dof value
  double measured;         // Hz, Table 2-3
};

TEST(AnalyticVerification, NeckTorsionFixturesOscillateAtTheExactTwoJointFrequencies) {
  // Section 3.5's model with k = 1593 lb-in/rad and v = 5.5 lb-in-s/rad at each joint, neck
  // torsional inertia 0.005: damped 10.396, 4.980, 3.742 Hz for fixtures 0.183, 0.810, 1.437
  // lb-in-s^2. Table 2-3 measured 10.5, 4.7, 3.2 Hz: the neck is not rigid and linear.
  const TorsionFixture fixtures[] = {{"neck_torsion_fixture_1", 10.396, 10.5},
                                     {"neck_torsion_fixture_2", 4.980, 4.7},
                                     {"neck_torsion_fixture_3", 3.742, 3.2}};
  for (const auto& fixture : fixtures) {
    const Results results = test::run_verification_case(fixture.name);
    const double frequency = crossing_frequency(results, "fixture.yaw", 0.05);
    EXPECT_NEAR(frequency, fixture.damped_frequency, 0.01 * fixture.damped_frequency) << fixture.name;
    std::printf("%s: %.3f Hz (exact %.3f, measured %.1f)\n", fixture.name, frequency, fixture.damped_frequency, fixture.measured);
  }
}

} // namespace
} // namespace cvs
