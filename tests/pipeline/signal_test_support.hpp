// Shared helpers of the signal-analysis tests: curves sampled at 10 kHz from t = 0, malformed
// copies of them, and a reproducible white Gaussian noise.
#pragma once

#include "pipeline/signal/signal.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace cvs::signal_test {

inline constexpr double interval = 1e-4; // 10 kHz

// f(t) at n samples of 10 kHz from t = 0.
inline Signal sampled_count(std::size_t n, const std::function<double(double)>& f) {
  Signal signal;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * interval;
    signal.time.push_back(t);
    signal.values.push_back(f(t));
  }
  return signal;
}

// f(t) sampled at 10 kHz over [0, duration].
inline Signal sampled(double duration, const std::function<double(double)>& f) {
  return sampled_count(static_cast<std::size_t>(std::lround(duration / interval)) + 1, f);
}

// `values` at 10 kHz from t = 0.
inline Signal on_time_base(const std::vector<double>& values) {
  Signal signal;
  for (std::size_t k = 0; k < values.size(); ++k) signal.time.push_back(static_cast<double>(k) * interval);
  signal.values = values;
  return signal;
}

// `signal` without its last sample (time and value).
inline Signal without_last_sample(Signal signal) {
  signal.time.pop_back();
  signal.values.pop_back();
  return signal;
}

// `signal` with every sample time moved by `offset` s (the values unchanged).
inline Signal with_time_offset(Signal signal, double offset) {
  for (double& t : signal.time) t += offset;
  return signal;
}

// n samples of unit white Gaussian noise, Box–Muller on std::mt19937_64 seeded with `seed` (the
// tests' own stream, not the code's).
inline std::vector<double> white_noise(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&] { return (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53; };
  std::vector<double> noise(n);
  for (double& value : noise) value = std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * std::numbers::pi * uniform());
  return noise;
}

} // namespace cvs::signal_test
