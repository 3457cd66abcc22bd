// pipeline/sensitivity_jacobian: the residuals' Jacobian from CVODES's forward sensitivities
// against central differences of whole runs, on the compound pendulum (a pin to the reference,
// report-style precise Adams runs) with a pivot's viscous friction, a weight correction and a
// record offset, all three kinds of coordinate a fit meets.
#include "pipeline/diagnosis/sensitivity_jacobian.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/diagnosis/synthesize.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/launched_pendulum.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cvs {
namespace {

using json = nlohmann::json;

constexpr double inch_pound = inch_in_meters * pound_in_newtons; // N-m

class SensitivityJacobian : public test::ScratchDirectoryTest {
 public:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    case_file_ = write_json("pendulum.json", test::short_compound_pendulum());
    loaded_ = load_case(case_file_);
    // Measurements with a viscous pivot, so that the residuals are not zero at the point.
    const json truth = {{"effects", json::array({{{"type", "pivot_friction"}, {"on", "PT"}, {"coulomb", 0.0}, {"viscous", 0.3}}})},
                        {"sensor", {{"sampling_rate_hz", 1000}, {"seed", 5}, {"channels", {{"pendulum.pitch", {{"noise", 0.05}}}}}}}};
    synthesize(case_file_, write_json("truth.json", truth), directory_ / "measured");
    channels_ = diagnosis_channels(loaded_, simulate(loaded_.model), directory_ / "measured");
  }

  // z = (viscous friction in [0, 5] in-lb-s/deg, weight factor in [0.5, 1.5], record offset in
  // [-5, 5] ms), each clamped to [0, 1] as a fit's coordinates are (so that a step out of the
  // bounds would change nothing).
  static std::vector<EnabledEffect> adjustments_at(const std::vector<double>& unclamped) {
    std::vector<double> z = unclamped;
    for (double& coordinate : z) coordinate = std::clamp(coordinate, 0.0, 1.0);
    const EffectDescriptor* friction = find_effect("pivot_friction");
    EnabledEffect pivot{"pivot_friction", "PT", test::default_parameters(*friction)};
    pivot.parameters[0] = 0.0;
    pivot.parameters[1] = 5.0 * z[0] * inch_pound / degree;
    return {pivot, {"segment_weight_scale", "PEND", test::effect_parameters({0.5 + z[1]})},
            {"record_time_offset", "record", test::effect_parameters({-5e-3 + 1e-2 * z[2]})}};
  }

 protected:
  std::filesystem::path case_file_;
  LoadedCase loaded_;
  std::vector<DiagnosisChannel> channels_;
};

TEST_F(SensitivityJacobian, AgreesWithCentralDifferencesOfWholeRuns) {
  const std::vector<double> point = {0.4, 0.7, 0.55};
  for (int threads : {1, 2}) {
    const ResidualJacobian found = sensitivity_jacobian(loaded_.model, channels_, adjustments_at, point, threads);
    const std::vector<double> residuals = channel_residuals(channels_, run_with_effects(loaded_.model, adjustments_at(point)));
    ASSERT_EQ(found.residuals.size(), residuals.size());
    for (std::size_t k = 0; k < residuals.size(); ++k) EXPECT_NEAR(found.residuals[k], residuals[k], 1e-7) << k;
    ASSERT_EQ(found.jacobian.cols(), 3);
    for (Eigen::Index i = 0; i < 3; ++i) {
      const double h = 1e-3;
      std::vector<double> up = point, down = point;
      up[static_cast<std::size_t>(i)] += h;
      down[static_cast<std::size_t>(i)] -= h;
      const std::vector<double> a = channel_residuals(channels_, run_with_effects(loaded_.model, adjustments_at(up)));
      const std::vector<double> b = channel_residuals(channels_, run_with_effects(loaded_.model, adjustments_at(down)));
      Eigen::VectorXd reference(static_cast<Eigen::Index>(a.size()));
      for (std::size_t k = 0; k < a.size(); ++k) reference[static_cast<Eigen::Index>(k)] = (a[k] - b[k]) / (2.0 * h);
      const double difference = (found.jacobian.col(i) - reference).norm();
      EXPECT_GT(reference.norm(), 1e-3) << "coordinate " << i << " moves the residuals";
      EXPECT_LT(difference, 1e-3 * reference.norm()) << "coordinate " << i << ", threads " << threads;
      RecordProperty("relative_difference_" + std::to_string(i), ::testing::PrintToString(difference / reference.norm()));
    }
  }
}

TEST_F(SensitivityJacobian, FitsFromTheSensitivitiesFindWhatFitsFromDifferencesFind) {
  // A launch 10 % faster than the model's, seen through a noisy pitch, fitted both ways: the same
  // factor and standard error, alike in runs.
  const test::LaunchedPendulum pendulum = test::launched_pendulum(directory_, 0.05);
  const LoadedCase& loaded = pendulum.loaded;
  const Results& baseline = pendulum.baseline;
  const std::vector<DiagnosisChannel>& channels = pendulum.channels;
  const EnabledEffect start{"initial_velocity_scale", "PT", test::effect_parameters({1.0})};
  const cvs::EffectFit differenced = fit_effects(loaded.model, channels, {start}, {}, {.base_run = &baseline});
  const cvs::EffectFit integrated =
      fit_effects(loaded.model, channels, {start}, {}, {.base_run = &baseline, .jacobian = JacobianSource::integrator_sensitivities});
  ASSERT_TRUE(integrated.error.empty()) << integrated.error;
  EXPECT_EQ(integrated.method, "levenberg_marquardt");
  const double sigma = differenced.parameters[0][0].uncertainty;
  EXPECT_GT(sigma, 0.0);
  EXPECT_NEAR(integrated.effects[0].parameters[0], 1.1, 4.0 * sigma);
  EXPECT_NEAR(integrated.effects[0].parameters[0], differenced.effects[0].parameters[0], 0.1 * sigma);
  EXPECT_NEAR(integrated.parameters[0][0].uncertainty, sigma, 0.02 * sigma);
  RecordProperty("factor", ::testing::PrintToString(integrated.effects[0].parameters[0]));
  RecordProperty("standard_error", ::testing::PrintToString(sigma));
  EXPECT_LE(integrated.evaluations, 15);
}

TEST_F(SensitivityJacobian, UpperBoundIsDifferencedBackwards) {
  // At z = 1 the moved model must stay within the bounds: the step is taken downwards.
  const ResidualJacobian at_bound = sensitivity_jacobian(loaded_.model, channels_, adjustments_at, {1.0, 0.7, 0.55}, 1);
  const ResidualJacobian inside = sensitivity_jacobian(loaded_.model, channels_, adjustments_at, {1.0 - 1e-6, 0.7, 0.55}, 1);
  EXPECT_LT((at_bound.jacobian.col(0) - inside.jacobian.col(0)).norm(), 1e-3 * inside.jacobian.col(0).norm());
}

TEST_F(SensitivityJacobian, QuasiStaticAnalysesAreRefused) {
  Model model = loaded_.model;
  model.solver.analysis = Analysis::quasi_static;
  EXPECT_THROW(sensitivity_jacobian(model, channels_, adjustments_at, {0.4, 0.7, 0.55}, 1), std::exception);
}

} // namespace
} // namespace cvs
