// Sobol indices (pipeline/study/sobol_indices) against the closed forms of the Ishigami function
// f = sin x1 + a sin^2 x2 + b x3^4 sin x1 on [-pi, pi]^3 (Ishigami & Homma 1990; a = 7, b = 0.1):
// V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8, V13 = b^2 pi^8 (1/18 - 1/50), V = V1 + V2 + V13, so
// S1 = 0.3139, S2 = 0.4424, S3 = 0, ST1 = 0.5576, ST2 = 0.4424, ST3 = 0.2437.
#include "pipeline/study/sobol_indices.hpp"

#include "pipeline/study/study_design.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace cvs {
namespace {

constexpr double a = 7.0, b = 0.1, pi = std::numbers::pi;

double ishigami(const std::vector<double>& x) {
  return std::sin(x[0]) + a * std::sin(x[1]) * std::sin(x[1]) + b * std::pow(x[2], 4) * std::sin(x[0]);
}

std::vector<double> ishigami_outputs(int samples, std::vector<std::vector<double>>* runs_out = nullptr,
                                     StudyDesign::Points points = StudyDesign::Points::latin_hypercube) {
  std::vector<StudyInput> inputs(3);
  for (auto& input : inputs) {
    input.low = -pi;
    input.high = pi;
  }
  StudyDesign design;
  design.kind = StudyDesign::Kind::saltelli;
  design.samples = samples;
  design.seed = 3;
  design.points = points;
  const auto runs = design_runs(inputs, design);
  std::vector<double> outputs;
  for (const auto& run : runs) outputs.push_back(ishigami(run));
  if (runs_out) *runs_out = runs;
  return outputs;
}

// The closed forms of the header.
struct IshigamiIndices {
  double variance;
  std::array<double, 3> first, total;
};
IshigamiIndices ishigami_indices() {
  const double v1 = 0.5 * std::pow(1.0 + b * std::pow(pi, 4) / 5.0, 2), v2 = a * a / 8.0;
  const double v13 = b * b * std::pow(pi, 8) * (1.0 / 18.0 - 1.0 / 50.0);
  const double v = v1 + v2 + v13;
  return {v, {v1 / v, v2 / v, 0.0}, {(v1 + v13) / v, v2 / v, v13 / v}};
}

TEST(SobolIndices, IshigamiIndicesMatchTheClosedFormsWithinTheirBootstrapIntervals) {
  const IshigamiIndices exact = ishigami_indices();
  const double v = exact.variance;
  const auto& first = exact.first;
  const auto& total = exact.total;
  ASSERT_NEAR(first[0], 0.3139, 1e-4);
  ASSERT_NEAR(total[2], 0.2437, 1e-4);
  const int samples = 20000;
  const SobolIndices indices = sobol_indices(ishigami_outputs(samples), samples, 3, 200, 5);
  EXPECT_NEAR(indices.variance, v, 0.03 * v);
  EXPECT_EQ(indices.rows_used, samples);
  for (int i = 0; i < 3; ++i) {
    const SensitivityIndex& s = indices.first_order[i];
    const SensitivityIndex& t = indices.total[i];
    // Within the interval, a narrow one (these estimators at N = 20000: about +-0.02).
    EXPECT_LE(s.low, first[i]) << "S" << i + 1 << " = " << s.value;
    EXPECT_GE(s.high, first[i]) << "S" << i + 1 << " = " << s.value;
    EXPECT_LE(t.low, total[i]) << "ST" << i + 1 << " = " << t.value;
    EXPECT_GE(t.high, total[i]) << "ST" << i + 1 << " = " << t.value;
    EXPECT_LT(s.high - s.low, 0.06);
    EXPECT_LT(t.high - t.low, 0.06);
    EXPECT_NEAR(s.value, first[i], 0.03);
    EXPECT_NEAR(t.value, total[i], 0.03);
  }
}

TEST(SobolIndices, IshigamiIndicesOnSobolPointsMatchTheClosedFormsWithFewerRuns) {
  // A and B from one Sobol sequence in 6 dimensions: a fifth of the rows above, the same accuracy.
  const IshigamiIndices exact = ishigami_indices();
  const double v = exact.variance;
  const auto& first = exact.first;
  const auto& total = exact.total;
  const int samples = 4096;
  const SobolIndices indices = sobol_indices(ishigami_outputs(samples, nullptr, StudyDesign::Points::sobol_sequence), samples, 3, 200, 5);
  EXPECT_NEAR(indices.variance, v, 0.03 * v);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(indices.first_order[i].low, first[i]) << "S" << i + 1 << " = " << indices.first_order[i].value;
    EXPECT_GE(indices.first_order[i].high, first[i]) << "S" << i + 1 << " = " << indices.first_order[i].value;
    EXPECT_LE(indices.total[i].low, total[i]) << "ST" << i + 1 << " = " << indices.total[i].value;
    EXPECT_GE(indices.total[i].high, total[i]) << "ST" << i + 1 << " = " << indices.total[i].value;
    EXPECT_NEAR(indices.first_order[i].value, first[i], 0.03);
    EXPECT_NEAR(indices.total[i].value, total[i], 0.03);
  }
}

TEST(SobolIndices, FailedRunsLeaveTheirRowsOutAndTooFewRowsThrow) {
  const int samples = 2000;
  std::vector<double> outputs = ishigami_outputs(samples);
  // Row 7's run of A_B^2 failed: row 7 goes from every estimate.
  outputs[static_cast<std::size_t>(3 * samples + 7)] = std::numeric_limits<double>::quiet_NaN();
  const SobolIndices indices = sobol_indices(outputs, samples, 3, 0);
  EXPECT_EQ(indices.rows_used, samples - 1);
  EXPECT_TRUE(std::isfinite(indices.first_order[0].value));
  EXPECT_THROW(sobol_indices(std::vector<double>(5 * 2, std::nan("")), 2, 3), std::invalid_argument);
  EXPECT_THROW(sobol_indices(outputs, samples, 2), std::invalid_argument) << "sizes that do not match";
}

} // namespace
} // namespace cvs
