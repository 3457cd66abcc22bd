// Speed of the validation metrics on crash-test-sized channels: the ISO/TS 18571 rating of two
// 0.3 s curves at 10 kHz (3001 samples; phase scan over ±600 shifts, DTW band of radius 301) and
// SAE J211-1 CFC 1000 filtering of 0.3 s at 10 kHz.
#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/metrics/iso18571.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace {

constexpr std::size_t curve_samples = 3001; // 0.3 s at 10 kHz
constexpr double curve_interval = 1e-4;

// A chest-deceleration-like pulse (s, peak value, width in s) with some ringing on top.
std::vector<double> crash_pulse(double centre, double peak, double width, double ringing) {
  std::vector<double> values(curve_samples);
  for (std::size_t k = 0; k < curve_samples; ++k) {
    const double t = static_cast<double>(k) * curve_interval;
    values[k] = peak * std::exp(-std::pow((t - centre) / width, 2)) +
                ringing * std::sin(2.0 * std::numbers::pi * 430.0 * t) * std::exp(-t / 0.1);
  }
  return values;
}

void Iso18571RatingTenKilohertz(benchmark::State& run) {
  const std::vector<double> test = crash_pulse(0.080, 420.0, 0.020, 15.0);
  const std::vector<double> cae = crash_pulse(0.083, 455.0, 0.018, 8.0); // 3 ms late, 8 % high
  cvs::Iso18571Rating rating{};
  for (auto _ : run) {
    rating = cvs::iso18571_rating(test, cae);
    benchmark::ClobberMemory();
  }
  run.counters["samples"] = static_cast<double>(curve_samples);
  run.counters["overall"] = rating.overall;
  run.counters["shift"] = rating.phase_shift_samples;
}
BENCHMARK(Iso18571RatingTenKilohertz)->Unit(benchmark::kMillisecond);

void Cfc1000FilterTenKilohertz(benchmark::State& run) {
  const std::vector<double> values = crash_pulse(0.080, 420.0, 0.020, 15.0);
  for (auto _ : run) {
    std::vector<double> filtered = cvs::cfc_filter(values, curve_interval, 1000.0);
    benchmark::DoNotOptimize(filtered.data());
  }
  run.SetItemsProcessed(run.iterations() * static_cast<long>(curve_samples));
}
BENCHMARK(Cfc1000FilterTenKilohertz)->Unit(benchmark::kMicrosecond);

} // namespace
