// What a diagnosis derives from a channel's measured and simulated curves, and the energy balance.
#include "pipeline/diagnosis/failure_evidence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

// `amplitude`·sin(2π·frequency·t) plus `offset`, at 10 kHz over 0..0.1 s.
Signal sine(double amplitude, double frequency, double offset = 0.0) {
  Signal signal;
  for (int k = 0; k <= 1000; ++k) {
    signal.time.push_back(k * 1e-4);
    signal.values.push_back(offset + amplitude * std::sin(2.0 * std::numbers::pi * frequency * k * 1e-4));
  }
  return signal;
}

TEST(FailureEvidence, ResidualIsSimulatedMinusMeasuredWithItsSpectrum) {
  const Signal measured = sine(2.0, 10.0), simulated = sine(2.0, 10.0, 0.5);
  const Residual residual = residual_of(measured, simulated);
  ASSERT_EQ(residual.curve.values.size(), measured.values.size());
  for (std::size_t k = 0; k < measured.values.size(); ++k)
    EXPECT_EQ(residual.curve.values[k], simulated.values[k] - measured.values[k]);
  EXPECT_FALSE(residual.spectrum.frequency.empty());
  EXPECT_TRUE(residual.spectrum_error.empty());

  const Residual short_one = residual_of({{0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}}, {{0.0, 1.0, 2.0}, {1.0, 1.0, 1.0}});
  EXPECT_TRUE(short_one.spectrum.frequency.empty());
  EXPECT_NE(short_one.spectrum_error.find("amplitude_spectrum"), std::string::npos) << short_one.spectrum_error;
  EXPECT_THROW(residual_of(measured, Signal{{0.0}, {1.0}}), std::invalid_argument);
}

TEST(FailureEvidence, ChannelEvidenceHoldsCorridorPhaseShiftAndPeaks) {
  const Signal measured = sine(4.0, 10.0);
  Signal simulated = sine(4.0, 10.0);
  const Signal ringing = sine(0.4, 200.0);
  for (std::size_t k = 0; k < simulated.values.size(); ++k) simulated.values[k] += ringing.values[k];
  const ChannelDiagnosis evidence = channel_evidence(measured, simulated);
  EXPECT_EQ(evidence.measured.values, measured.values);
  EXPECT_EQ(evidence.simulated.values, simulated.values);
  EXPECT_NEAR(evidence.inner_corridor, 0.05 * 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(evidence.phase_shift, evidence.rating.phase_shift_samples * 1e-4);
  ASSERT_FALSE(evidence.spectrum_peaks.empty());
  EXPECT_NEAR(evidence.spectrum_peaks.front().frequency, 200.0, 5.0);
  EXPECT_EQ(evidence.residual.curve.values.size(), measured.values.size());
  EXPECT_DOUBLE_EQ(mean_interval(measured), 1e-4);
  EXPECT_EQ(mean_interval(Signal{{1.0}, {2.0}}), 0.0);
}

TEST(FailureEvidence, EnergyBalanceTabulatesBothSidesAndTheirDifference) {
  const EnergyBalance balance = energy_balance("chest.force / chest_crush.deflection", ImpactEnergy{120.0, 40.0, 0.05, 0.02},
                                               ImpactEnergy{130.0, 70.0, 0.045, 0.019});
  EXPECT_EQ(balance.channels, "chest.force / chest_crush.deflection");
  EXPECT_DOUBLE_EQ(balance.absorbed.difference, 10.0);
  EXPECT_DOUBLE_EQ(balance.returned.simulated, 70.0);
  EXPECT_DOUBLE_EQ(balance.dissipated.measured, 80.0);
  EXPECT_DOUBLE_EQ(balance.dissipated.simulated, 60.0);
  EXPECT_DOUBLE_EQ(balance.dissipated.difference, -20.0);
  EXPECT_DOUBLE_EQ(balance.maximum_deflection.difference, 0.045 - 0.05);
  EXPECT_DOUBLE_EQ(balance.time_of_maximum_deflection.measured, 0.02);
}

TEST(FailureEvidence, ImpactEnergyNeedsAForceAndItsCrushDeflection) {
  ChannelDiagnosis force, deflection;
  force.name = "chest.force";
  force.measured = force.simulated = {{0.0, 1.0, 2.0}, {0.0, 10.0, 0.0}};
  deflection.name = "chest_crush.deflection";
  deflection.measured = deflection.simulated = {{0.0, 1.0, 2.0}, {0.0, 1.0, 0.5}};
  const auto balance = impact_energy_balance({force, deflection});
  ASSERT_TRUE(balance.has_value());
  EXPECT_EQ(balance->channels, "chest.force / chest_crush.deflection");
  EXPECT_DOUBLE_EQ(balance->absorbed.measured, 5.0) << "trapezoid of 0..10 N over 0..1 m";
  EXPECT_DOUBLE_EQ(balance->absorbed.difference, 0.0);
  deflection.name = "chest.deflection";
  EXPECT_FALSE(impact_energy_balance({force, deflection}).has_value());
}

} // namespace
} // namespace cvs
