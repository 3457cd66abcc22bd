// structural_mode: every accelerometer on the segment reads a + u'', with the base-excited modal
// coordinate u'' + 2 zeta w u' + w^2 u = -P a(t), started at its static deflection.
//
// For a step Da at t = 0 from rest (a = 0 before), u'' = -P Da g(t) with
//   g(t) = exp(-zeta w t) (cos wd t - zeta / sqrt(1 - zeta^2) sin wd t),  wd = w sqrt(1 - zeta^2),
// (the second derivative of the step response 1 - exp(-zeta w t)(cos wd t + zeta/sqrt(1-zeta^2) sin wd t),
// divided by w^2), so the sensor reads Da (1 - P g(t)): (1 - P) Da just after the step, then a ring
// about Da at wd. g = exp(-zeta w t) cos(wd t + phi) / cos phi with sin phi = zeta, so its extremes
// are at wd t = n pi - 2 phi with values (-1)^n exp(-zeta w t_n): the first overshoot is
// P Da exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2)) and successive extremes shrink by
// exp(-zeta pi / sqrt(1 - zeta^2)) (half the logarithmic decrement).
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace cvs {
namespace {

using std::numbers::pi;

// A pin pendulum with accelerometers: "sensor" and "second" on it (the mode's segment).
Model pendulum_with_accelerometers() {
  Model model = test::pin_pendulum(3.0, 0.2, 0.4, 0.5, 0.0);
  using Kind = OutputRequest::Kind;
  OutputRequest sensor = test::output_request("sensor", Kind::accelerometer, 0, {"x", "y", "z", "r"});
  sensor.point = Vec3(0.05, 0.0, 0.1);
  OutputRequest second = test::output_request("second", Kind::accelerometer, 0, {"x"});
  second.point = Vec3(0.0, 0.0, -0.1);
  model.outputs = {sensor, test::output_request("pitch", Kind::segment_orientation, 0, {"pitch"}), second};
  model.solver.method = IntegrationMethod::adams;
  model.solver.end_time = 0.2;
  model.solver.output_interval = 1e-4;
  return model;
}

EffectParameters mode(double frequency, double damping_ratio, double participation) {
  return test::effect_parameters({frequency, damping_ratio, participation});
}

// The structural mode's sensor term, applied to `record` at `time`.
void apply_mode(const EffectParameters& parameters, const std::vector<double>& time, std::vector<Vec3>& record) {
  Model model = pendulum_with_accelerometers();
  enable_effect(model, {"structural_mode", "body", parameters});
  ASSERT_EQ(model.outputs[0].sensor_terms.size(), 1u);
  const SensorTerm& term = model.outputs[0].sensor_terms[0];
  term.apply(term.parameters, time, record);
}

std::vector<double> uniform_time(double step, int count) {
  std::vector<double> time(count);
  for (int k = 0; k < count; ++k) time[k] = k * step;
  return time;
}

TEST(StructuralMode, SteadyAccelerationReadsUnchanged) {
  // Started at the static deflection u = -P a / w^2, a constant a rings not at all: the sensor reads a.
  const std::vector<double> time = uniform_time(1e-4, 1000);
  const Vec3 steady(3.0, -2.0, 9.80665);
  std::vector<Vec3> record(time.size(), steady);
  apply_mode(mode(100.0, 0.05, 0.5), time, record);
  for (std::size_t k = 0; k < record.size(); ++k) ASSERT_LT((record[k] - steady).norm(), 1e-9 * steady.norm()) << k;
}

TEST(StructuralMode, StepRingsAtTheDampedFrequencyAndDecaysByTheLogDecrement) {
  const double frequency = 100.0, zeta = 0.05, participation = 0.5, step = 20.0;
  const double dt = 1e-5;
  const int count = 10000, step_index = 100; // a 0.1 s record, the step from sample 100 to 101
  const std::vector<double> time = uniform_time(dt, count);
  std::vector<Vec3> record(count, Vec3::Zero());
  for (int k = step_index + 1; k < count; ++k) record[k] = Vec3(step, 0.0, 0.0);
  apply_mode(mode(frequency, zeta, participation), time, record);

  // Nothing before the step; other axes untouched.
  for (int k = 0; k <= step_index; ++k) ASSERT_EQ(record[k].x(), 0.0);
  for (const Vec3& sample : record) ASSERT_EQ(sample.y(), 0.0);

  // Just after the step the mode has not moved: (1 - P) Da (the ramp over one sample shifts it
  // by about P Da w dt / 2 = 0.3 % of Da).
  EXPECT_NEAR(record[step_index + 1].x(), (1.0 - participation) * step, 1e-2 * step);

  // Ring about Da: zero crossings of x - Da and its extremes.
  const double t0 = time[step_index] + 0.5 * dt; // the ramp's middle
  std::vector<double> crossings, extremes, extreme_times;
  for (int k = step_index + 2; k + 1 < count; ++k) {
    const double previous = record[k - 1].x() - step, here = record[k].x() - step, next = record[k + 1].x() - step;
    if ((here < 0.0) != (next < 0.0)) crossings.push_back(time[k] + dt * here / (here - next));
    if ((here - previous) * (next - here) < 0.0) {
      extremes.push_back(here);
      extreme_times.push_back(time[k]);
    }
  }
  ASSERT_GE(crossings.size(), 20u);
  ASSERT_GE(extremes.size(), 10u);
  const double damped = frequency * std::sqrt(1.0 - zeta * zeta);
  // Frequency: 18 half periods between the first and the 19th crossing.
  const double measured_frequency = 18.0 / (2.0 * (crossings[18] - crossings[0]));
  EXPECT_NEAR(measured_frequency, damped, 1e-2 * damped);
  RecordProperty("frequency_relative_error", ::testing::PrintToString(measured_frequency / damped - 1.0));

  // The first extreme is the overshoot, P Da exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2)), at
  // wd t = pi - 2 asin zeta.
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double overshoot = participation * step * std::exp(-zeta * (pi - 2.0 * std::asin(zeta)) / root);
  EXPECT_GT(extremes[0], 0.0);
  EXPECT_NEAR(extremes[0], overshoot, 1e-3 * overshoot);
  RecordProperty("overshoot_relative_error", ::testing::PrintToString(extremes[0] / overshoot - 1.0));
  EXPECT_NEAR(extreme_times[0] - t0, (pi - 2.0 * std::asin(zeta)) / (2.0 * pi * damped), 2.0 * dt);

  // Decay: successive extremes alternate in sign and shrink by exp(-zeta pi / sqrt(1 - zeta^2)).
  const double half_decrement = zeta * pi / root;
  for (std::size_t n = 0; n + 1 < 10; ++n) EXPECT_LT(extremes[n] * extremes[n + 1], 0.0) << n;
  const double measured_decrement = std::log(std::abs(extremes[0] / extremes[9])) / 9.0;
  EXPECT_NEAR(measured_decrement, half_decrement, 5e-2 * half_decrement);
  const double measured_zeta = measured_decrement / std::sqrt(pi * pi + measured_decrement * measured_decrement);
  EXPECT_NEAR(measured_zeta, zeta, 5e-2 * zeta);
  RecordProperty("decrement_relative_error", ::testing::PrintToString(measured_decrement / half_decrement - 1.0));
}

TEST(StructuralMode, ZeroParticipationReadsTheRigidAcceleration) {
  const std::vector<double> time = uniform_time(1e-4, 500);
  std::vector<Vec3> record(time.size());
  for (std::size_t k = 0; k < time.size(); ++k) record[k] = Vec3(std::sin(300 * time[k]), k > 250 ? 5.0 : 0.0, 1.0);
  const std::vector<Vec3> rigid = record;
  apply_mode(mode(100.0, 0.05, 0.0), time, record);
  for (std::size_t k = 0; k < record.size(); ++k) ASSERT_LT((record[k] - rigid[k]).norm(), 1e-12) << k;
}

TEST(StructuralMode, AttachesToEveryAccelerometerOfTheSegmentAndRewritesTheirChannels) {
  // Through a run: the channels of the mode's accelerometers are the rigid ones with the sensor
  // term applied (the r component recomputed from x, y, z); other outputs are unchanged.
  Model rigid_model = pendulum_with_accelerometers();
  finalize_model(rigid_model);
  Model ringing = rigid_model;
  enable_effect(ringing, {"structural_mode", "body", mode(200.0, 0.02, 1.0)});
  EXPECT_EQ(ringing.outputs[0].sensor_terms.size(), 1u);
  EXPECT_EQ(ringing.outputs[2].sensor_terms.size(), 1u);
  EXPECT_TRUE(ringing.outputs[1].sensor_terms.empty());

  const Results rigid = simulate(rigid_model);
  const Results rung = simulate(ringing);
  ASSERT_EQ(rigid.time, rung.time);
  const auto& x = rigid.find_channel("sensor.x")->values;
  const auto& y = rigid.find_channel("sensor.y")->values;
  const auto& z = rigid.find_channel("sensor.z")->values;
  std::vector<Vec3> record(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) record[k] = Vec3(x[k], y[k], z[k]);
  const SensorTerm& term = ringing.outputs[0].sensor_terms[0];
  term.apply(term.parameters, rigid.time, record);
  double largest_change = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    ASSERT_NEAR(rung.find_channel("sensor.x")->values[k], record[k].x(), 1e-9 * (1 + record[k].norm())) << k;
    ASSERT_NEAR(rung.find_channel("sensor.z")->values[k], record[k].z(), 1e-9 * (1 + record[k].norm())) << k;
    ASSERT_NEAR(rung.find_channel("sensor.r")->values[k], record[k].norm(), 1e-9 * (1 + record[k].norm())) << k;
    ASSERT_EQ(rung.find_channel("pitch.pitch")->values[k], rigid.find_channel("pitch.pitch")->values[k]);
    largest_change = std::max(largest_change, std::abs(record[k].x() - x[k]));
  }
  // The swing's own acceleration changes slowly (about 5 rad/s against 1257): the mode barely rings.
  double largest = 0.0;
  for (double value : x) largest = std::max(largest, std::abs(value));
  EXPECT_GT(largest_change, 0.0);
  EXPECT_LT(largest_change, 0.05 * largest);
  EXPECT_NE(rung.find_channel("second.x")->values, rigid.find_channel("second.x")->values);
}

} // namespace
} // namespace cvs
