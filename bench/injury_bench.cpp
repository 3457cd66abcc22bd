// Speed of the injury criteria (pipeline/injury_criteria.hpp) on a 0.3 s head resultant at 10 kHz:
// the pruned exact HIC against the exhaustive O(n w) scan, HIC36 and HIC15, plus HSI and the 3 ms clips.
#include "pipeline/metrics/injury_criteria.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace {

constexpr double interval = 1e-4;  // 10 kHz
constexpr int samples = 3001;      // 0 .. 0.3 s

// A half-sine of `peak` g lasting `duration` s from `begin`, 0 elsewhere.
double half_sine(double t, double begin, double duration, double peak) {
  const double phase = (t - begin) / duration;
  return phase <= 0.0 || phase >= 1.0 ? 0.0 : peak * std::sin(std::numbers::pi * phase);
}

// A frontal-impact head resultant: 30 ms of restraint loading (about 20 g), the head strike (85 g
// over 11 ms at 80 ms), a vertical component (30 g over 25 ms), a rebound (25 g over 15 ms at
// 120 ms), and 0.5 g of sensor noise per axis.
const std::vector<double>& head_resultant() {
  static const std::vector<double> resultant = [] {
    std::mt19937_64 random(572);
    std::normal_distribution<double> noise(0.0, 0.5);
    std::vector<double> a(samples);
    for (int k = 0; k < samples; ++k) {
      const double t = k * interval;
      const double x = half_sine(t, 0.055, 0.030, 20.0) + half_sine(t, 0.080, 0.011, 85.0) -
                       half_sine(t, 0.120, 0.015, 25.0) + noise(random);
      const double y = noise(random);
      const double z = half_sine(t, 0.072, 0.025, 30.0) + noise(random);
      a[k] = std::sqrt(x * x + y * y + z * z);
    }
    return a;
  }();
  return resultant;
}

// An adversarial case for the pruning: 50 g +- 3 g noise for the whole 0.3 s, so that every start
// has nearly the same full-width value and its bound stays above the best one.
const std::vector<double>& noisy_plateau() {
  static const std::vector<double> plateau = [] {
    std::mt19937_64 random(36);
    std::normal_distribution<double> noise(0.0, 3.0);
    std::vector<double> a(samples);
    for (double& sample : a) sample = 50.0 + noise(random);
    return a;
  }();
  return plateau;
}

void report(benchmark::State& run, const cvs::HeadInjuryCriterion& hic) {
  run.counters["hic"] = hic.value;
  run.counters["t1_ms"] = 1e3 * hic.t1;
  run.counters["t2_ms"] = 1e3 * hic.t2;
}

template <cvs::HeadInjuryCriterion (*criterion)(const std::vector<double>&, double, double, double)>
void Hic(benchmark::State& run, const std::vector<double>& a, double window) {
  cvs::HeadInjuryCriterion hic;
  for (auto _ : run) {
    hic = criterion(a, interval, 0.0, window);
    benchmark::DoNotOptimize(hic);
  }
  report(run, hic);
}

void Hic36(benchmark::State& run) { Hic<cvs::head_injury_criterion>(run, head_resultant(), 0.036); }
void Hic15(benchmark::State& run) { Hic<cvs::head_injury_criterion>(run, head_resultant(), 0.015); }
void Hic36Exhaustive(benchmark::State& run) { Hic<cvs::head_injury_criterion_exhaustive>(run, head_resultant(), 0.036); }
void Hic15Exhaustive(benchmark::State& run) { Hic<cvs::head_injury_criterion_exhaustive>(run, head_resultant(), 0.015); }
void Hic36NoisyPlateau(benchmark::State& run) { Hic<cvs::head_injury_criterion>(run, noisy_plateau(), 0.036); }
void Hic36NoisyPlateauExhaustive(benchmark::State& run) {
  Hic<cvs::head_injury_criterion_exhaustive>(run, noisy_plateau(), 0.036);
}
BENCHMARK(Hic36)->Unit(benchmark::kMicrosecond);
BENCHMARK(Hic15)->Unit(benchmark::kMicrosecond);
BENCHMARK(Hic36Exhaustive)->Unit(benchmark::kMicrosecond);
BENCHMARK(Hic15Exhaustive)->Unit(benchmark::kMicrosecond);
BENCHMARK(Hic36NoisyPlateau)->Unit(benchmark::kMicrosecond);
BENCHMARK(Hic36NoisyPlateauExhaustive)->Unit(benchmark::kMicrosecond);

void HeadSeverityIndex(benchmark::State& run) {
  double index = 0.0;
  for (auto _ : run) benchmark::DoNotOptimize(index = cvs::severity_index(head_resultant(), interval));
  run.counters["hsi"] = index;
}
BENCHMARK(HeadSeverityIndex)->Unit(benchmark::kMicrosecond);

void ThreeMsClipCumulative(benchmark::State& run) {
  double clip = 0.0;
  for (auto _ : run) benchmark::DoNotOptimize(clip = cvs::three_ms_clip(head_resultant(), interval));
  run.counters["clip_g"] = clip;
}
BENCHMARK(ThreeMsClipCumulative)->Unit(benchmark::kMicrosecond);

void ThreeMsClipSingle(benchmark::State& run) {
  double clip = 0.0;
  for (auto _ : run) benchmark::DoNotOptimize(clip = cvs::three_ms_clip_single(head_resultant(), interval));
  run.counters["clip_g"] = clip;
}
BENCHMARK(ThreeMsClipSingle)->Unit(benchmark::kMicrosecond);

} // namespace
