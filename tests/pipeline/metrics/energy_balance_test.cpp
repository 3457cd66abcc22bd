#include "pipeline/metrics/energy_balance.hpp"

#include "tests/pipeline/signal_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

using namespace signal_test;

// A load–unload cycle: d = d_max·sin(πt/T) over [0, T], T = 40 ms, d_max = 0.05 m; maximum at T/2.
constexpr double cycle = 0.04, d_max = 0.05, contact_stiffness = 2.0e4; // N/m
double deflection_at(double t) { return d_max * std::sin(std::numbers::pi * t / cycle); }

// F = k·d both ways: ∫ F dd = k·d_max²/2 = 25 J in, and the same out.
TEST(EnergyBalance, LinearSpringReturnsWhatItAbsorbs) {
  const Signal deflection = sampled(cycle, deflection_at);
  const Signal force = sampled(cycle, [](double t) { return contact_stiffness * deflection_at(t); });
  const ImpactEnergy energy = impact_energy(force, deflection);
  const double expected = contact_stiffness * d_max * d_max / 2.0;
  EXPECT_NEAR(energy.absorbed, expected, 1e-3 * expected);
  EXPECT_NEAR(energy.returned, expected, 1e-3 * expected);
  EXPECT_NEAR(energy.maximum_deflection, d_max, 1e-9);
  EXPECT_NEAR(energy.time_of_maximum_deflection, cycle / 2.0, interval);
}

// Loading along F = k·d, unloading along F = k·d/2: half the energy comes back.
TEST(EnergyBalance, UnloadingAtHalfTheForceReturnsHalf) {
  const Signal deflection = sampled(cycle, deflection_at);
  const Signal force = sampled(cycle, [](double t) { return contact_stiffness * deflection_at(t) * (t <= cycle / 2.0 ? 1.0 : 0.5); });
  const ImpactEnergy energy = impact_energy(force, deflection);
  const double expected = contact_stiffness * d_max * d_max / 2.0;
  EXPECT_NEAR(energy.absorbed, expected, 1e-3 * expected);
  EXPECT_NEAR(energy.returned, expected / 2.0, 1e-3 * expected);
}

// A constant force F over a deflection that rises to d_max and stays: F·d_max in, nothing back.
TEST(EnergyBalance, APlasticCrushReturnsNothing) {
  const Signal deflection = sampled(cycle, [](double t) { return t < cycle / 2.0 ? deflection_at(t) : d_max; });
  const Signal force = sampled(cycle, [](double) { return 1000.0; });
  const ImpactEnergy energy = impact_energy(force, deflection);
  EXPECT_NEAR(energy.absorbed, 1000.0 * d_max, 1e-9);
  EXPECT_NEAR(energy.returned, 0.0, 1e-9);
}

TEST(EnergyBalance, RejectsCurvesNotOnTheSameSamples) {
  const Signal deflection = sampled(cycle, deflection_at);
  EXPECT_THROW(impact_energy(without_last_sample(deflection), deflection), std::invalid_argument);
  EXPECT_THROW(impact_energy(Signal{}, Signal{}), std::invalid_argument);
  EXPECT_THROW(impact_energy(with_time_offset(deflection, 0.5 * interval), deflection), std::invalid_argument);
  Signal malformed = deflection;
  malformed.values.pop_back();
  EXPECT_THROW(impact_energy(malformed, deflection), std::invalid_argument);
}

} // namespace
} // namespace cvs
