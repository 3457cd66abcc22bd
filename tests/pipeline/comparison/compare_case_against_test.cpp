// A curve comparison plotted against another channel (the case's "against"): the abscissa comes
// from the simulated results and from the measured source (or, when the source has none, from the
// simulation), sampled with each curve and left unfiltered, while the rating stays over time.
#include "pipeline/comparison/compare_case.hpp"

#include "tests/reports/report_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

namespace cvs {
namespace {

using report_test::ScratchDirectory;
namespace fs = std::filesystem;

constexpr double sample_interval = 1e-3; // s, of the results and the measured file
constexpr int sample_count = 1001;       // 0 to 1 s

// The penetrator's stroke in inches: out to 6 in and back (a static test's loading and
// unloading), with a 200 Hz ripple that a CFC 60 filter would all but remove.
double stroke(double t) {
  return 6.0 * std::sin(std::numbers::pi * t) + 0.05 * std::sin(2.0 * std::numbers::pi * 200.0 * t);
}

// The bag's force in pounds, stiffer on loading than on unloading.
double force(double t) { return 40.0 * stroke(t) + 30.0 * std::sin(2.0 * std::numbers::pi * t); }

Results airbag_static_results() {
  Results results;
  results.case_name = "airbag_static";
  Channel force_channel{"penetrator.force", "lb", "", "", {}};
  Channel stroke_channel{"penetrator.stroke", "in", "", "", {}};
  for (int k = 0; k < sample_count; ++k) {
    const double t = k * sample_interval;
    results.time.push_back(t);
    force_channel.values.push_back(force(t));
    stroke_channel.values.push_back(stroke(t));
  }
  results.channels = {force_channel, stroke_channel};
  results.scalars.push_back({"penetrator.time_of_first_contact", 0.1, "s", ""});
  return results;
}

// A measured CSV of the force in pounds and, when `stroke_column` is not empty, a stroke in mm
// that is `stroke_scale` times the simulated one.
fs::path write_measured(const fs::path& directory, const std::string& stroke_column, double stroke_scale) {
  const fs::path file = directory / "static_test.csv";
  std::ofstream out(file);
  out << "time [s],penetrator.force [lb]";
  if (!stroke_column.empty()) out << "," << stroke_column << " [mm]";
  out << "\n";
  out.precision(17);
  for (int k = 0; k < sample_count; ++k) {
    const double t = k * sample_interval;
    out << t << "," << 1.05 * force(t);
    if (!stroke_column.empty()) out << "," << 25.4 * stroke_scale * stroke(t);
    out << "\n";
  }
  return file;
}

CurveComparisonRequest force_against_stroke_request(const fs::path& measured) {
  CurveComparisonRequest request;
  request.channel = "penetrator.force";
  request.measured = measured;
  request.measured_channel = "penetrator.force";
  request.cfc = 60;
  request.against = "penetrator.stroke";
  request.measured_against = "penetrator.stroke"; // the loader's default: the same name
  return request;
}

// The comparisons of `requests` with the static test's results.
CaseValidation compared(const std::vector<CurveComparisonRequest>& requests, const Results& results) {
  LoadedCase loaded;
  loaded.comparisons = requests;
  CaseValidation validation;
  compare_with_measurements(loaded, results, validation);
  return validation;
}

// Expects `abscissa` sampled at `curve`'s times and equal to `expected(t)` at every sample that is
// one of the source's own samples (every 10th of the 10 kHz base), where no interpolation blurs a
// filter's work: a filtered abscissa would have lost most of the ripple there.
template <typename Expected>
void expect_unfiltered_abscissa(const Signal& abscissa, const Signal& curve, Expected expected) {
  ASSERT_EQ(abscissa.time, curve.time);
  ASSERT_EQ(abscissa.values.size(), curve.time.size());
  ASSERT_GT(curve.time.size(), 1000u);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < curve.time.size(); ++k) {
    const double source_sample = curve.time[k] / sample_interval;
    if (std::abs(source_sample - std::round(source_sample)) > 1e-6) continue;
    ASSERT_NEAR(abscissa.values[k], expected(curve.time[k]), 1e-9) << "at t = " << curve.time[k];
    ++checked;
  }
  EXPECT_GT(checked, 900u);
}

TEST(CompareCaseAgainst, TheMeasuredAbscissaComesFromTheMeasuredSourceInTheSimulatedUnit) {
  ScratchDirectory scratch;
  const fs::path measured = write_measured(scratch.path(), "penetrator.stroke", 1.1);
  CurveComparisonRequest over_time = force_against_stroke_request(measured);
  over_time.against.clear();
  over_time.measured_against.clear();
  const CaseValidation validation = compared({force_against_stroke_request(measured), over_time}, airbag_static_results());
  ASSERT_EQ(validation.curves.size(), 2u);
  const CurveComparison& curve = validation.curves[0];
  ASSERT_EQ(curve.error, "");

  EXPECT_EQ(curve.against, "penetrator.stroke");
  EXPECT_EQ(curve.against_unit, "in");
  EXPECT_FALSE(curve.measured_against_simulated);
  EXPECT_EQ(curve.against_source, measured.string() + " : penetrator.stroke");
  expect_unfiltered_abscissa(curve.simulated_against, curve.simulated, stroke);
  // The measured stroke, 10 % longer than the simulated one, converted from mm to in.
  expect_unfiltered_abscissa(curve.measured_against, curve.measured, [](double t) { return 1.1 * stroke(t); });

  // The rating is the one over time, as if the curve were not plotted against the stroke.
  const CurveComparison& plain = validation.curves[1];
  ASSERT_EQ(plain.error, "");
  EXPECT_TRUE(plain.against.empty());
  EXPECT_TRUE(plain.simulated_against.time.empty());
  EXPECT_TRUE(plain.measured_against.time.empty());
  EXPECT_EQ(curve.score.iso18571.overall, plain.score.iso18571.overall);
  EXPECT_EQ(curve.score.peak_error, plain.score.peak_error);
  EXPECT_EQ(curve.measured.values, plain.measured.values);
  EXPECT_EQ(curve.simulated.values, plain.simulated.values);
}

TEST(CompareCaseAgainst, WithoutAMeasuredAbscissaTheSimulatedOneStandsIn) {
  ScratchDirectory scratch;
  const fs::path measured = write_measured(scratch.path(), "", 1.0);
  const CaseValidation validation = compared({force_against_stroke_request(measured)}, airbag_static_results());
  ASSERT_EQ(validation.curves.size(), 1u);
  const CurveComparison& curve = validation.curves[0];
  ASSERT_EQ(curve.error, "");
  EXPECT_TRUE(std::isfinite(curve.score.iso18571.overall)) << "still rated";

  EXPECT_TRUE(curve.measured_against_simulated);
  EXPECT_NE(curve.against_source.find("simulated penetrator.stroke"), std::string::npos) << curve.against_source;
  EXPECT_NE(curve.against_source.find("has no channel penetrator.stroke"), std::string::npos) << curve.against_source;
  expect_unfiltered_abscissa(curve.measured_against, curve.measured, stroke);
  expect_unfiltered_abscissa(curve.simulated_against, curve.simulated, stroke);
}

TEST(CompareCaseAgainst, AMeasuredAbscissaOfAnotherNameFollowsTheSimulatedTimeZero) {
  ScratchDirectory scratch;
  const fs::path measured = write_measured(scratch.path(), "lvdt", 0.9);
  CurveComparisonRequest request = force_against_stroke_request(measured);
  request.measured_against = "lvdt";
  request.time_zero = "penetrator.time_of_first_contact"; // 0.1 s
  const CaseValidation validation = compared({request}, airbag_static_results());
  ASSERT_EQ(validation.curves.size(), 1u);
  const CurveComparison& curve = validation.curves[0];
  ASSERT_EQ(curve.error, "");

  EXPECT_FALSE(curve.measured_against_simulated);
  EXPECT_EQ(curve.against_source, measured.string() + " : lvdt");
  // The simulated curve's time starts at the time zero, and so does its abscissa's.
  expect_unfiltered_abscissa(curve.simulated_against, curve.simulated, [](double t) { return stroke(t + 0.1); });
  expect_unfiltered_abscissa(curve.measured_against, curve.measured, [](double t) { return 0.9 * stroke(t); });
}

TEST(CompareCaseAgainst, AnAbscissaMissingFromTheResultsIsAnErrorNamingIt) {
  ScratchDirectory scratch;
  const fs::path measured = write_measured(scratch.path(), "penetrator.stroke", 1.0);
  CurveComparisonRequest request = force_against_stroke_request(measured);
  request.against = "penetrator.displacement";
  const CaseValidation validation = compared({request}, airbag_static_results());
  ASSERT_EQ(validation.curves.size(), 1u);
  const CurveComparison& curve = validation.curves[0];
  EXPECT_NE(curve.error.find("no channel penetrator.displacement"), std::string::npos) << curve.error;
  EXPECT_EQ(curve.against, "penetrator.displacement") << "the report still says what it was to be plotted against";
  EXPECT_TRUE(curve.measured.time.empty());
  EXPECT_TRUE(curve.simulated_against.time.empty());
}

TEST(CompareCaseAgainst, AMeasuredAbscissaOfAnotherQuantityIsAnError) {
  ScratchDirectory scratch;
  const fs::path file = scratch.path() / "static_test.csv";
  {
    std::ofstream out(file);
    out << "time [s],penetrator.force [lb],penetrator.stroke [lb]\n";
    for (int k = 0; k < sample_count; ++k) out << k * sample_interval << ",1,2\n";
  }
  const CaseValidation validation = compared({force_against_stroke_request(file)}, airbag_static_results());
  ASSERT_EQ(validation.curves.size(), 1u);
  EXPECT_NE(validation.curves[0].error.find("units in and lb do not measure the same quantity"), std::string::npos)
      << validation.curves[0].error;
}

} // namespace
} // namespace cvs
