// Loading and running the committed verification cases from the tests.
#pragma once

#include "core/results.hpp"
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/run/case_scalars.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cvs::test {

// Runs a committed case (path under cases/, without .json) with its case scalars.
inline Results run_committed_case(const std::string& path) {
  const LoadedCase loaded = load_case(committed_case_file(path));
  Results results = simulate(loaded.model);
  compute_scalars(loaded.scalars, results);
  return results;
}

inline Results run_verification_case(const std::string& name) { return run_committed_case("verification/" + name); }

inline double scalar_value(const Results& results, const std::string& name) {
  for (const auto& scalar : results.scalars)
    if (scalar.name == name) return scalar.value;
  throw std::runtime_error("no scalar " + name);
}

inline const std::vector<double>& channel_values(const Results& results, const std::string& name) {
  const Channel* channel = results.find_channel(name);
  if (!channel) throw std::runtime_error("no channel " + name);
  return channel->values;
}

// Times at which a sampled signal crosses `level` upward, by linear interpolation.
inline std::vector<double> upward_crossings(const std::vector<double>& time, const std::vector<double>& values, double level) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i - 1] < level && values[i] >= level)
      crossings.push_back(time[i - 1] + (level - values[i - 1]) / (values[i] - values[i - 1]) * (time[i] - time[i - 1]));
  return crossings;
}

// Local extremes (value and time, by a parabola through the three samples around each).
struct Extreme {
  double time = 0.0;
  double value = 0.0;
};
inline std::vector<Extreme> local_extremes(const std::vector<double>& time, const std::vector<double>& values) {
  std::vector<Extreme> extremes;
  for (std::size_t i = 1; i + 1 < values.size(); ++i) {
    const double a = values[i - 1], b = values[i], c = values[i + 1];
    if ((b > a && b >= c) || (b < a && b <= c)) {
      const double curvature = a - 2 * b + c;
      const double offset = curvature != 0.0 ? 0.5 * (a - c) / curvature : 0.0;
      const double dt = time[i + 1] - time[i];
      extremes.push_back({time[i] + offset * dt, b - 0.25 * (a - c) * offset});
    }
  }
  return extremes;
}

} // namespace cvs::test
