#include "core/forward_sensitivities.hpp"

#include "core/effects/effect.hpp"
#include "core/simulate.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace cvs {
namespace {

using Kind = OutputRequest::Kind;

// The sensitivity of channel `name`: (perturbed - nominal) / step.
std::vector<double> sensitivity_of(const SensitivityRun& run, std::size_t parameter, const std::string& name, double step) {
  const auto& nominal = run.nominal.find_channel(name)->values;
  const auto& perturbed = run.perturbed[parameter].find_channel(name)->values;
  std::vector<double> derivative(nominal.size());
  for (std::size_t k = 0; k < nominal.size(); ++k) derivative[k] = (perturbed[k] - nominal[k]) / step;
  return derivative;
}

double largest_magnitude(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, std::abs(v));
  return largest;
}

// A rotor of inertia I on a linear spring k (no stop within reach): theta = theta0 cos(w t),
// w = sqrt(k / I), so its rate is -theta0 w sin(w t).
Model linear_rotor(double inertia, IntegrationMethod method) {
  Model model = test::pin_rotor(inertia, 0.1, 0.0);
  model.joints[0].axes[0].spring = {.linear = 100.0, .stop = 10.0};
  model.outputs.push_back(test::output_request("body.angular_velocity", Kind::segment_angular_velocity, 0, {"y"}));
  test::use_precise_adams(model.solver);
  model.solver.method = method;
  model.solver.end_time = 1.0;
  model.solver.output_interval = 1e-3;
  finalize_model(model);
  return model;
}

TEST(ForwardSensitivities, RotorRateSensitivityToItsInertiaMatchesTheAnalyticDerivative) {
  // d/dI [-theta0 w sin(w t)] with dw/dI = -w / (2 I): theta0 w / (2 I) (sin w t + w t cos w t).
  const double inertia = 1.0, theta0 = 0.1, w = 10.0, step = 1e-6;
  for (IntegrationMethod method : {IntegrationMethod::adams, IntegrationMethod::bdf}) {
    const SensitivityRun run =
        simulate_with_sensitivities(linear_rotor(inertia, method), {linear_rotor(inertia + step, method)}, {step});
    const std::vector<double> derivative = sensitivity_of(run, 0, "body.angular_velocity.y", step);
    const auto& rate = run.nominal.find_channel("body.angular_velocity.y")->values;
    // The rate's sign convention about y (rate = sign (-theta0 w sin w t)): from a quarter period.
    const std::size_t quarter = static_cast<std::size_t>(std::lround(0.25 * 2.0 * M_PI / w / 1e-3));
    const double sign = rate[quarter] < 0.0 ? 1.0 : -1.0;
    double worst = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < derivative.size(); ++k) {
      const double t = run.nominal.time[k];
      const double expected = sign * theta0 * w / (2.0 * inertia) * (std::sin(w * t) + w * t * std::cos(w * t));
      worst = std::max(worst, std::abs(derivative[k] - expected));
      peak = std::max(peak, std::abs(expected));
    }
    EXPECT_LT(worst, 1e-5 * peak) << (method == IntegrationMethod::adams ? "adams" : "bdf");
    RecordProperty(method == IntegrationMethod::adams ? "adams_relative_error" : "bdf_relative_error",
                   ::testing::PrintToString(worst / peak));
  }
}

// A ball dropped onto a floor of stiffness k at a horizontal speed: a contact onset, a rebound.
Model dropped_ball(double stiffness, double horizontal_speed) {
  Model model = test::sphere_over_floor("ball_drop", 2.0, 0.1, Vec3(0, 0, -0.15), Vec3(horizontal_speed, 0, 1.0),
                                        test::linear_force_deflection(stiffness));
  model.outputs = {test::output_request("ball.position", Kind::segment_position, 0, {"x", "z"}),
                   test::output_request("floor", Kind::contact, 0, {"force"})};
  test::use_precise_adams(model.solver);
  model.solver.end_time = 0.12;
  model.solver.output_interval = 1e-4;
  finalize_model(model);
  return model;
}

TEST(ForwardSensitivities, ContactImpactSensitivitiesAgreeWithCentralDifferencesOfWholeRuns) {
  // Two parameters: the floor's stiffness (through the right-hand side) and the ball's launch speed
  // (through the initial state). Reference: central differences of two precise runs each.
  const double k = 2e5, u = 1.5;
  struct Parameter {
    std::string name;
    double value;
    std::function<Model(double)> build;
  };
  const std::vector<Parameter> parameters = {
      {"stiffness", k, [&](double value) { return dropped_ball(value, u); }},
      {"horizontal_speed", u, [&](double value) { return dropped_ball(k, value); }}};
  std::vector<Model> perturbed;
  std::vector<double> steps;
  const double relative_step = 1e-6;
  // One step for all: the parameters are scaled to their value (p = value (1 + x), step in x).
  for (const Parameter& parameter : parameters) perturbed.push_back(parameter.build(parameter.value * (1.0 + relative_step)));
  const SensitivityRun run = simulate_with_sensitivities(dropped_ball(k, u), perturbed, {relative_step, relative_step});
  ASSERT_EQ(run.perturbed.size(), 2u);
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    const double h = 1e-4;
    const Results up = simulate(parameters[p].build(parameters[p].value * (1.0 + h)));
    const Results down = simulate(parameters[p].build(parameters[p].value * (1.0 - h)));
    for (const std::string channel : {"ball.position.x", "ball.position.z", "floor.force"}) {
      const std::vector<double> derivative = sensitivity_of(run, p, channel, relative_step);
      const auto& plus = up.find_channel(channel)->values;
      const auto& minus = down.find_channel(channel)->values;
      std::vector<double> reference(plus.size());
      for (std::size_t i = 0; i < plus.size(); ++i) reference[i] = (plus[i] - minus[i]) / (2.0 * h);
      // Where the parameter does not move the channel, both are difference noise (the contact's
      // deflection is a small difference of positions): agreement to 1e-5 of the channel's size.
      const double floor = 1e-5 * largest_magnitude(run.nominal.find_channel(channel)->values);
      double worst = 0.0;
      for (std::size_t i = 0; i < reference.size(); ++i) worst = std::max(worst, std::abs(derivative[i] - reference[i]));
      EXPECT_LT(worst, 1e-3 * largest_magnitude(reference) + floor) << parameters[p].name << " " << channel;
    }
  }
  // The stiffness moves the force; the launch speed moves x but neither z nor the force.
  EXPECT_GT(largest_magnitude(sensitivity_of(run, 0, "floor.force", relative_step)), 1.0);
  EXPECT_GT(largest_magnitude(sensitivity_of(run, 1, "ball.position.x", relative_step)), 0.1);
}

TEST(ForwardSensitivities, NominalRunIsThePlainRun) {
  const Model model = dropped_ball(2e5, 1.5);
  const Results plain = simulate(model);
  const SensitivityRun run = simulate_with_sensitivities(model, {dropped_ball(2e5 * (1 + 1e-6), 1.5)}, {1e-6});
  const auto& a = plain.find_channel("ball.position.z")->values;
  const auto& b = run.nominal.find_channel("ball.position.z")->values;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-8) << "t = " << plain.time[k];
}

TEST(ForwardSensitivities, ModelsOfAnotherStructureAreRefused) {
  Model other = dropped_ball(2e5, 1.5);
  other.contacts.clear();
  finalize_model(other);
  EXPECT_THROW(simulate_with_sensitivities(dropped_ball(2e5, 1.5), {other}, {1e-6}), std::invalid_argument);
  EXPECT_THROW(simulate_with_sensitivities(dropped_ball(2e5, 1.5), {dropped_ball(2e5, 1.5)}, {0.0}), std::invalid_argument);
}

} // namespace
} // namespace cvs
