// pipeline/effect_fit: the residuals a diagnosis minimises, the independent samples they hold,
// and the bounded fit of an effect's parameters with its standard errors, on the compound
// pendulum (a pin to the reference) with a known pivot friction hidden in synthetic data.
#include "pipeline/diagnosis/effect_fit.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/diagnosis/lab_sensor_model.hpp"
#include "pipeline/diagnosis/synthesize.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/launched_pendulum.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double in_lb = inch_in_meters * pound_in_newtons; // N-m

// A uniform signal of n samples from 0 at `interval`.
Signal uniform_signal(std::size_t n, double interval, double (*value)(double)) {
  Signal signal;
  for (std::size_t k = 0; k < n; ++k) {
    signal.time.push_back(static_cast<double>(k) * interval);
    signal.values.push_back(value(signal.time.back()));
  }
  return signal;
}

DiagnosisChannel channel_of(const std::string& name, const Signal& measured, double cfc = 0.0, double scale = 1.0,
                            double weight = 1.0) {
  DiagnosisChannel channel;
  channel.name = name;
  channel.unit = "1";
  channel.measured = measured;
  channel.cfc = cfc;
  channel.scale = scale;
  channel.weight = weight;
  return channel;
}

Results results_with(const Signal& curve, const std::string& name) {
  Results results;
  results.time = curve.time;
  Channel channel;
  channel.name = name;
  channel.unit = "1";
  channel.values = curve.values;
  results.channels.push_back(channel);
  return results;
}

double ramp(double t) { return 3.0 + 10.0 * t; }
double wave(double t) { return std::sin(40.0 * t); }

// A short copy of the compound pendulum (no comparisons) in a temporary folder, synthetic
// measurements of its pitch with a hidden pivot friction, and the diagnosis channels.
// (The fixture is named as the suite; the fit's result is spelled cvs::EffectFit below.)
class EffectFit : public test::ScratchDirectoryTest {
 public:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    case_file_ = write_json("pendulum.json", test::short_compound_pendulum());
    loaded_ = load_case(case_file_);
  }

  // Measured pitch with pivot friction (coulomb in-lb, viscous in-lb-s/deg) and a lab's noise.
  std::vector<DiagnosisChannel> measure(double coulomb, double viscous, double noise, double cfc, int seed = 3) {
    json sensor = {{"noise", noise}};
    if (cfc > 0.0) sensor["cfc"] = cfc;
    const json truth = {{"effects", json::array({{{"type", "pivot_friction"}, {"on", "PT"}, {"coulomb", coulomb}, {"viscous", viscous}}})},
                        {"sensor", {{"sampling_rate_hz", 1000}, {"seed", seed}, {"channels", {{"pendulum.pitch", sensor}}}}}};
    synthesize(case_file_, write_json("truth.json", truth), directory_ / "measured");
    const Results baseline = simulate(loaded_.model);
    return diagnosis_channels(loaded_, baseline, directory_ / "measured");
  }

  EnabledEffect friction(double coulomb_si, double viscous_si) const {
    const EffectDescriptor* descriptor = find_effect("pivot_friction");
    EnabledEffect effect{"pivot_friction", "PT", test::default_parameters(*descriptor)};
    effect.parameters[0] = coulomb_si;
    effect.parameters[1] = viscous_si;
    return effect;
  }
  EnabledEffect default_friction() const {
    const EffectDescriptor* descriptor = find_effect("pivot_friction");
    return friction(descriptor->parameters[0].default_value, descriptor->parameters[1].default_value);
  }

  double objective(const std::vector<DiagnosisChannel>& channels, const std::vector<EnabledEffect>& effects) const {
    return sum_of_squares(channel_residuals(channels, run_with_effects(loaded_.model, effects)));
  }

  // Unnormalised Jacobian columns d(pitch samples)/d(coulomb, viscous) (deg per SI unit) at
  // `effect`: central in coulomb, forward in viscous (its lower bound is 0).
  std::vector<std::vector<double>> jacobian(const std::vector<DiagnosisChannel>& channels, const EnabledEffect& effect) const {
    const DiagnosisChannel& channel = channels.front();
    const double root_n = std::sqrt(static_cast<double>(channel.measured.values.size()));
    auto samples = [&](const EnabledEffect& at) {
      std::vector<double> r = channel_residuals(channels, run_with_effects(loaded_.model, {at}));
      for (double& value : r) value *= channel.scale * root_n / channel.weight;
      return r;
    };
    std::vector<std::vector<double>> columns;
    const double hc = 0.5 * in_lb, hv = 0.002 * in_lb / degree;
    EnabledEffect up = effect, down = effect;
    up.parameters[0] += hc;
    down.parameters[0] -= hc;
    std::vector<double> a = samples(up), b = samples(down), column(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) column[k] = (a[k] - b[k]) / (2.0 * hc);
    columns.push_back(column);
    up = effect;
    up.parameters[1] += hv;
    a = samples(up);
    b = samples(effect);
    for (std::size_t k = 0; k < a.size(); ++k) column[k] = (a[k] - b[k]) / hv;
    columns.push_back(column);
    return columns;
  }

  const Model& model() const { return loaded_.model; }

 protected:
  fs::path case_file_;
  LoadedCase loaded_;
};

TEST_F(EffectFit, ChannelResidualsAreZeroForIdenticalCurvesAndScaleByWeightOverScaleOverRootN) {
  const Signal a = uniform_signal(400, 1e-3, ramp);
  const Signal b = uniform_signal(900, 1e-3, wave);
  Results results = results_with(uniform_signal(1000, 1e-3, ramp), "a");
  results.channels.push_back({"b", "1", "", "", uniform_signal(1000, 1e-3, wave).values});
  const std::vector<DiagnosisChannel> channels{channel_of("a", a, 0.0, 4.0, 2.0), channel_of("b", b, 0.0, 0.5, 1.0)};

  std::vector<Signal> curves;
  const std::vector<double> zero = channel_residuals(channels, results, &curves);
  ASSERT_EQ(zero.size(), 400u + 900u);
  for (double r : zero) EXPECT_NEAR(r, 0.0, 1e-12);
  EXPECT_NEAR(sum_of_squares(zero), 0.0, 1e-20);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].values.size(), 400u);
  EXPECT_EQ(curves[1].values.size(), 900u);

  // The simulated curves 0.3 above the measured ones: r = w * 0.3 / scale / sqrt(n), a's first.
  for (auto& channel : results.channels)
    for (double& value : channel.values) value += 0.3;
  const std::vector<double> shifted = channel_residuals(channels, results);
  ASSERT_EQ(shifted.size(), 1300u);
  for (std::size_t k = 0; k < 400; ++k) EXPECT_NEAR(shifted[k], 2.0 * 0.3 / 4.0 / std::sqrt(400.0), 1e-12) << k;
  for (std::size_t k = 400; k < 1300; ++k) EXPECT_NEAR(shifted[k], 1.0 * 0.3 / 0.5 / std::sqrt(900.0), 1e-12) << k;
  // Each channel contributes (w * offset / scale)^2 whatever its length.
  EXPECT_NEAR(sum_of_squares(shifted), std::pow(2.0 * 0.3 / 4.0, 2) + std::pow(0.3 / 0.5, 2), 1e-12);
  // A channel the results lack is an error.
  EXPECT_THROW(channel_residuals({channel_of("c", a)}, results), std::runtime_error);
}

TEST_F(EffectFit, EffectiveSampleCountIsTheChannelsBandwidthShareOfNyquist) {
  const Signal measured = uniform_signal(1001, 1e-4, ramp); // Nyquist 5 kHz
  const double n = 1001.0;
  EXPECT_NEAR(effective_sample_count({channel_of("a", measured)}), n, 1e-9);
  EXPECT_NEAR(effective_sample_count({channel_of("a", measured, 180.0)}), n * 2.0775 * 180.0 / 5000.0, 1e-9);
  EXPECT_NEAR(effective_sample_count({channel_of("a", measured, 60.0)}), n * 2.0775 * 60.0 / 5000.0, 1e-9);
  // A class whose corner passes Nyquist leaves every sample independent.
  EXPECT_NEAR(effective_sample_count({channel_of("a", measured, 3000.0)}), n, 1e-9);
  // Channels add up, each at its own rate.
  const Signal slower = uniform_signal(301, 1e-3, ramp); // Nyquist 500 Hz
  EXPECT_NEAR(effective_sample_count({channel_of("a", measured, 180.0), channel_of("b", slower, 60.0)}),
              n * 2.0775 * 180.0 / 5000.0 + 301.0 * 2.0775 * 60.0 / 500.0, 1e-9);
}

TEST_F(EffectFit, RunWithNoEffectsIsTheModelsSimulation) {
  const Results plain = simulate(loaded_.model);
  const Results none = run_with_effects(loaded_.model, {});
  ASSERT_EQ(none.time, plain.time);
  ASSERT_EQ(none.channels.size(), plain.channels.size());
  for (std::size_t c = 0; c < plain.channels.size(); ++c) {
    EXPECT_EQ(none.channels[c].name, plain.channels[c].name);
    EXPECT_EQ(none.channels[c].values, plain.channels[c].values) << plain.channels[c].name;
  }
  // An effect does change it (the comparison above can tell).
  const Results with = run_with_effects(loaded_.model, {friction(20.0 * in_lb, 0.0)});
  const std::vector<double>& pitch = with.find_channel("pendulum.pitch")->values;
  const std::vector<double>& plain_pitch = plain.find_channel("pendulum.pitch")->values;
  EXPECT_GT(std::abs(pitch.back() - plain_pitch.back()), 0.01);
  // The base model is not modified.
  EXPECT_EQ(simulate(loaded_.model).find_channel("pendulum.pitch")->values, plain_pitch);
}

TEST_F(EffectFit, NoiseFreeCoulombFrictionIsRecoveredWithinOnePercent) {
  const std::vector<DiagnosisChannel> channels = measure(20.0, 0.0, 0.0, 0.0);
  ASSERT_EQ(channels.size(), 1u);
  EXPECT_EQ(channels[0].name, "pendulum.pitch");
  const EnabledEffect start = default_friction();
  const double before = objective(channels, {start});
  const cvs::EffectFit fit = fit_effects(loaded_.model, channels, {start}, {}, {.max_evaluations = 90});
  ASSERT_TRUE(fit.error.empty()) << fit.error;
  ASSERT_EQ(fit.effects.size(), 1u);
  ASSERT_EQ(fit.parameters.size(), 1u);
  ASSERT_EQ(fit.parameters[0].size(), 3u);
  const double coulomb = fit.effects[0].parameters[0] / in_lb;
  const double viscous = fit.effects[0].parameters[1] / (in_lb / degree);
  std::printf("noise-free: coulomb %.5f in-lb, viscous %.3g in-lb-s/deg, objective %.3g -> %.3g, %d evaluations\n", coulomb,
              viscous, before, fit.objective, fit.evaluations);
  EXPECT_NEAR(coulomb, 20.0, 0.2);
  EXPECT_NEAR(viscous, 0.0, 0.002);
  EXPECT_LT(fit.objective, 1e-4 * before);
  EXPECT_LE(fit.evaluations, 90 + 4);
  // Reported values are the fitted effect's; full_rate is not fitted and keeps its default.
  EXPECT_TRUE(fit.parameters[0][0].fitted);
  EXPECT_TRUE(fit.parameters[0][1].fitted);
  EXPECT_FALSE(fit.parameters[0][2].fitted);
  EXPECT_EQ(fit.parameters[0][0].value, fit.effects[0].parameters[0]);
  EXPECT_EQ(fit.effects[0].parameters[2], start.parameters[2]);
  EXPECT_FALSE(fit.parameters[0][0].at_bound);
  // The objective reported is the objective of the fitted effects.
  EXPECT_NEAR(objective(channels, fit.effects), fit.objective, 1e-12 + 1e-9 * fit.objective);
}

// A smooth problem: the pendulum launched at 60 deg/s, its measured pitch made with the launch
// 10 % faster (a parameter correction, no noise). Levenberg-Marquardt on the whole-run forward
// differences recovers the factor in a handful of runs, and the Jacobian it leaves at the
// optimum is the one central differences give.
TEST_F(EffectFit, LevenbergMarquardtRecoversASmoothParameterInFewRuns) {
  const test::LaunchedPendulum pendulum = test::launched_pendulum(directory_, 0.0);
  const LoadedCase& loaded = pendulum.loaded;
  const Results& baseline = pendulum.baseline;
  const std::vector<DiagnosisChannel>& channels = pendulum.channels;
  EnabledEffect start{"initial_velocity_scale", "PT", {}};
  start.parameters[0] = 1.0;
  const cvs::EffectFit fit = fit_effects(loaded.model, channels, {start}, {}, {.max_evaluations = 90, .base_run = &baseline});
  ASSERT_TRUE(fit.error.empty()) << fit.error;
  std::printf("initial velocity factor %.7f in %d runs (%s)\n", fit.effects[0].parameters[0], fit.evaluations, fit.method.c_str());
  EXPECT_EQ(fit.method, "levenberg_marquardt");
  EXPECT_NEAR(fit.effects[0].parameters[0], 1.1, 1e-4);
  EXPECT_LE(fit.evaluations, 15) << "BOBYQA from a coarse sampling took 20 to 30";
  // The standard error, from the forward-difference Jacobian at the optimum, against the
  // linearised one from central differences: sigma^2 / (J^T J) with the fit's own residual.
  auto pitch = [&](double factor) {
    EnabledEffect at = start;
    at.parameters[0] = factor;
    return channel_residuals(channels, run_with_effects(loaded.model, {at}));
  };
  const double h = 1e-4, optimum = fit.effects[0].parameters[0];
  const std::vector<double> up = pitch(optimum + h), down = pitch(optimum - h);
  double information = 0.0;
  for (std::size_t k = 0; k < up.size(); ++k) information += std::pow((up[k] - down[k]) / (2.0 * h), 2);
  const double variance = fit.objective / std::max(1.0, effective_sample_count(channels) - 1.0);
  EXPECT_NEAR(fit.parameters[0][0].uncertainty, std::sqrt(variance / information), 0.02 * std::sqrt(variance / information));
}

// An iteration limit (the diagnosis's screening) stops Levenberg-Marquardt after its first
// iteration: fewer runs, an objective no better than the converged one, and an optimistic
// objective that the converged fit does not beat on this launch-speed fit.
TEST_F(EffectFit, AnIterationLimitStopsTheFitWithAnOptimisticObjective) {
  const test::LaunchedPendulum pendulum = test::launched_pendulum(directory_, 0.05);
  const LoadedCase& loaded = pendulum.loaded;
  const Results& baseline = pendulum.baseline;
  const std::vector<DiagnosisChannel>& channels = pendulum.channels;
  const EnabledEffect start{"initial_velocity_scale", "PT", test::effect_parameters({0.85})};
  const cvs::EffectFit full = fit_effects(loaded.model, channels, {start}, {}, {.base_run = &baseline});
  const cvs::EffectFit first = fit_effects(loaded.model, channels, {start}, {}, {.base_run = &baseline, .max_iterations = 1});
  ASSERT_TRUE(first.error.empty()) << first.error;
  EXPECT_FALSE(full.truncated);
  EXPECT_TRUE(first.truncated);
  EXPECT_LT(first.evaluations, full.evaluations);
  EXPECT_GE(first.objective, full.objective);
  EXPECT_LE(first.optimistic_objective, full.objective);
  EXPECT_GE(first.optimistic_objective, 0.0);
}

// A compound pendulum without friction swings the same whatever its mass, when its inertia scales
// with it: the correction has no sensitivity, and the fit says so by falling back to the
// derivative-free search, which finds nothing to gain against the lab's noise.
TEST_F(EffectFit, WithoutSensitivityTheFitFallsBackToBobyqa) {
  const std::vector<DiagnosisChannel> channels = measure(0.0, 0.0, 0.02, 0.0);
  const Results baseline = simulate(loaded_.model);
  EnabledEffect start{"segment_weight_scale", "PEND", {}};
  start.parameters[0] = 1.0;
  const double before = sum_of_squares(channel_residuals(channels, baseline));
  const cvs::EffectFit fit = fit_effects(loaded_.model, channels, {start}, {}, {.max_evaluations = 40, .base_run = &baseline});
  ASSERT_TRUE(fit.error.empty()) << fit.error;
  EXPECT_EQ(fit.method, "bobyqa");
  EXPECT_NEAR(fit.objective, before, 1e-3 * before);
}

// Standard errors from the fit against the linearised least-squares ones: for white noise
// sigma^2 (J^T J)^-1, for filtered noise the spread of (J^T J)^-1 J^T e over realisations of the
// lab's filtered noise e.
struct Spread {
  double coulomb = 0.0; // standard deviation of the coulomb estimate, SI
};

Spread linear_spread(const std::vector<std::vector<double>>& j, double noise, double cfc, double interval, int realisations) {
  const std::size_t m = j[0].size();
  double a = 0, b = 0, c = 0; // J^T J = [[a, b], [b, c]]
  for (std::size_t k = 0; k < m; ++k) {
    a += j[0][k] * j[0][k];
    b += j[0][k] * j[1][k];
    c += j[1][k] * j[1][k];
  }
  const double det = a * c - b * b;
  Spread spread;
  if (cfc <= 0.0) {
    spread.coulomb = noise * std::sqrt(c / det);
    return spread;
  }
  double sum = 0.0, sum2 = 0.0;
  for (int s = 0; s < realisations; ++s) {
    const std::vector<double> e = cfc_filter(gaussian_white_noise(m, noise, 1000 + s), interval, cfc);
    double g0 = 0, g1 = 0;
    for (std::size_t k = 0; k < m; ++k) {
      g0 += j[0][k] * e[k];
      g1 += j[1][k] * e[k];
    }
    const double estimate = (c * g0 - b * g1) / det;
    sum += estimate;
    sum2 += estimate * estimate;
  }
  const double mean = sum / realisations;
  spread.coulomb = std::sqrt(std::max(0.0, sum2 / realisations - mean * mean));
  return spread;
}

// The reported standard error of the coulomb torque against (a) the linearised spread on one
// dataset and (b) the actual errors of fits to many noise realisations. The truth's viscous
// term is inside its bounds (0.5 in-lb-s/deg): at 0 it sits on the bound, which pins the
// correlated viscous estimate and leaves the coulomb error below the free two-parameter one.
void check_standard_error(EffectFit& test, double noise, double cfc, int realisations) {
  const double coulomb_truth = 20.0 * in_lb, viscous_truth = 0.5 * in_lb / degree;
  const std::vector<DiagnosisChannel> channels = test.measure(20.0, 0.5, noise, cfc);
  ASSERT_EQ(channels[0].cfc, cfc);
  const cvs::EffectFit fit = fit_effects(test.model(), channels, {test.default_friction()}, {}, {.max_evaluations = 90});
  ASSERT_TRUE(fit.error.empty()) << fit.error;
  const FittedParameter& coulomb = fit.parameters[0][0];
  ASSERT_TRUE(coulomb.fitted);
  ASSERT_FALSE(coulomb.at_bound);
  const double error = coulomb.value - coulomb_truth;
  const Spread expected =
      linear_spread(test.jacobian(channels, test.friction(coulomb_truth, viscous_truth)), noise, cfc, 1e-3, 400);
  double squares = 0.0, errors_sum = 0.0;
  int within = 0;
  for (int seed = 1; seed <= realisations; ++seed) {
    const cvs::EffectFit again = fit_effects(test.model(), test.measure(20.0, 0.5, noise, cfc, seed), {test.default_friction()}, {}, {.max_evaluations = 90});
    ASSERT_TRUE(again.error.empty()) << again.error;
    const double e = again.parameters[0][0].value - coulomb_truth;
    squares += e * e;
    errors_sum += again.parameters[0][0].uncertainty;
    if (std::abs(e) < 3.0 * again.parameters[0][0].uncertainty) ++within;
  }
  const double rms = std::sqrt(squares / realisations), mean_se = errors_sum / realisations;
  std::printf("CFC %g, noise %.3g deg: coulomb %.4f in-lb, standard error %.4f in-lb (linearised %.4f), error %.4f in-lb; "
              "%d fits: rms error %.4f, mean standard error %.4f in-lb, %d within 3\n",
              cfc, noise, coulomb.value / in_lb, coulomb.uncertainty / in_lb, expected.coulomb / in_lb, error / in_lb, realisations,
              rms / in_lb, mean_se / in_lb, within);
  // The truth within 3 standard errors, and the standard error a few percent of the torque.
  EXPECT_LT(std::abs(error), 3.0 * coulomb.uncertainty);
  EXPECT_LT(coulomb.uncertainty, 0.25 * coulomb_truth);
  // The standard error is the spread the noise gives the estimate, neither a fraction nor a multiple of it.
  EXPECT_GT(coulomb.uncertainty, 0.6 * expected.coulomb);
  EXPECT_LT(coulomb.uncertainty, 1.6 * expected.coulomb);
  EXPECT_GT(mean_se, 0.6 * rms);
  EXPECT_LT(mean_se, 1.6 * rms);
  EXPECT_GE(within, realisations - 1);
}

// Coulomb and viscous friction both take the swing's energy: their estimates correlate. The fit
// reports the pair with the correlation the linearised least squares give, -b / sqrt(a c) from
// J^T J = [[a, b], [b, c]] (central differences at the truth).
TEST_F(EffectFit, StronglyCorrelatedParametersAreReportedWithTheirLinearisedCorrelation) {
  const std::vector<DiagnosisChannel> channels = measure(20.0, 0.5, 0.02, 0.0);
  const cvs::EffectFit fit = fit_effects(model(), channels, {default_friction()}, {}, {.max_evaluations = 90});
  ASSERT_TRUE(fit.error.empty()) << fit.error;
  const std::vector<std::vector<double>> j = jacobian(channels, friction(20.0 * in_lb, 0.5 * in_lb / degree));
  double a = 0, b = 0, c = 0;
  for (std::size_t k = 0; k < j[0].size(); ++k) {
    a += j[0][k] * j[0][k];
    b += j[0][k] * j[1][k];
    c += j[1][k] * j[1][k];
  }
  const double expected = -b / std::sqrt(a * c);
  std::printf("coulomb-viscous correlation %.4f (linearised %.4f)\n", fit.correlated.empty() ? 0.0 : fit.correlated[0].correlation,
              expected);
  ASSERT_GT(std::abs(expected), 0.9) << "the pair this test needs";
  ASSERT_EQ(fit.correlated.size(), 1u);
  EXPECT_EQ(fit.correlated[0].parameter_a, 0u);
  EXPECT_EQ(fit.correlated[0].parameter_b, 1u);
  EXPECT_NEAR(fit.correlated[0].correlation, expected, 0.03);
}

TEST_F(EffectFit, WithWhiteNoiseTheStandardErrorIsTheActualErrorsOrder) { check_standard_error(*this, 0.02, 0.0, 40); }

// The lab filters at CFC 60 (corner 125 Hz, a quarter of Nyquist at 1 kHz): the samples are
// correlated, and the error must count the independent ones once.
TEST_F(EffectFit, WithFilteredNoiseTheStandardErrorIsTheActualErrorsOrder) { check_standard_error(*this, 0.04, 60.0, 40); }

} // namespace
} // namespace cvs
