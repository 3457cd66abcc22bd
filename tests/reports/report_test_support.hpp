// Shared helpers of the report tests: a scratch directory, whole-file reading, what the pages
// link to, a pulse, a case that passed, a diagnosed channel, a comparison plotted against another
// channel, and a simulated curve without measurements plotted against one.
#pragma once

#include "pipeline/comparison/case_validation.hpp"
#include "pipeline/comparison/curve_residual.hpp"
#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "pipeline/diagnosis/failure_evidence.hpp"
#include "pipeline/metrics/curve_score.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace cvs::report_test {

// A fresh directory under the system temporary directory, removed with its contents at the end.
class ScratchDirectory {
public:
  ScratchDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "cvs-report-test-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = buffer.data();
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

inline std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The values of every `attribute="..."` in `html`, in order.
inline std::vector<std::string> attribute_values(const std::string& html, const std::string& attribute) {
  std::vector<std::string> values;
  const std::regex pattern("\\b" + attribute + "\\s*=\\s*\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), pattern); it != std::sregex_iterator(); ++it)
    values.push_back((*it)[1].str());
  return values;
}

// The regular files under `directory` (recursively) whose extension is `extension`, e.g. ".svg".
inline std::vector<std::filesystem::path> files_with_extension(const std::filesystem::path& directory,
                                                               const std::string& extension) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory))
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  return files;
}

// Expects no temporary file or staging directory left directly in `directory`.
inline void expect_no_leftovers(const std::filesystem::path& directory) {
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    EXPECT_EQ(name.find("staging"), std::string::npos) << name;
  }
}

// A half-sine pulse of `amplitude` and `width` s from `start`, plus a ripple of amplitude `ripple`
// at `ripple_hz`, sampled at 10 kHz over 0..`duration` s.
inline Signal half_sine_pulse(double start, double width, double amplitude, double duration, double ripple_hz = 0.0,
                              double ripple = 0.0) {
  Signal signal;
  const int samples = static_cast<int>(std::lround(duration / 1e-4));
  for (int k = 0; k <= samples; ++k) {
    const double t = k * 1e-4;
    const double phase = (t - start) / width;
    double value = phase > 0.0 && phase < 1.0 ? amplitude * std::sin(std::numbers::pi * phase) : 0.0;
    value += ripple * std::sin(2.0 * std::numbers::pi * ripple_hz * t);
    signal.time.push_back(t);
    signal.values.push_back(value);
  }
  return signal;
}

// A case that ran and passed, without comparisons.
inline CaseValidation passed_case(const std::string& name) {
  CaseValidation validation;
  validation.case_name = name;
  validation.case_file = "cases/" + name + ".json";
  validation.code_version = "v0.4-7-gdeadbee";
  validation.succeeded = true;
  return validation;
}

// A channel of a diagnosis: `simulated` against `measured` on the same samples, with the evidence
// the diagnosis derives from them (channel_evidence); no noise floor.
inline ChannelDiagnosis diagnosed_channel(const std::string& name, const std::string& unit, const Signal& measured,
                                          const Signal& simulated) {
  ChannelDiagnosis channel = channel_evidence(measured, simulated);
  channel.name = name;
  channel.unit = unit;
  return channel;
}

// An air-bag static test's force against the penetrator's stroke: the stroke goes out to 6 in and
// back over 1 s (loading, then unloading), the force is higher on loading, so that against the
// stroke the curves are loops. Rated over time, with both abscissas filled as compare_case does.
inline CurveComparison force_against_stroke() {
  CurveComparison comparison;
  comparison.channel = "penetrator.force";
  comparison.measured_source = "static_test.csv : penetrator.force";
  comparison.unit = "lb";
  comparison.against = "penetrator.stroke";
  comparison.against_unit = "in";
  comparison.against_source = "static_test.csv : penetrator.stroke";
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 1e-3;
    const double stroke = 6.0 * std::sin(std::numbers::pi * t);
    const double hysteresis = 30.0 * std::sin(2.0 * std::numbers::pi * t);
    for (Signal* signal : {&comparison.measured, &comparison.simulated, &comparison.measured_against,
                           &comparison.simulated_against})
      signal->time.push_back(t);
    comparison.measured.values.push_back(40.0 * stroke + hysteresis);
    comparison.simulated.values.push_back(44.0 * stroke + 0.8 * hysteresis);
    comparison.measured_against.values.push_back(stroke);
    comparison.simulated_against.values.push_back(1.02 * stroke);
  }
  add_residual_and_corridors(comparison);
  comparison.score = score_curves(comparison.measured, comparison.simulated);
  return comparison;
}

// The simulated half of force_against_stroke() as a case's plot without measurements: the force
// against the stroke, out to 6.12 in and back, a loop.
inline CurvePlot force_against_stroke_plot() {
  const CurveComparison comparison = force_against_stroke();
  CurvePlot plot;
  plot.channel = comparison.channel;
  plot.unit = comparison.unit;
  plot.against = comparison.against;
  plot.against_unit = comparison.against_unit;
  plot.curve = comparison.simulated;
  plot.abscissa = comparison.simulated_against;
  return plot;
}

} // namespace cvs::report_test
