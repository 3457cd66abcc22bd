// Speed of `cvs diagnose`: one case's whole diagnosis (baseline evidence, every candidate effect
// fitted on two threads, the verdict) on committed hidden-effect data: the head/neck pendulum with
// a hidden arm mode (11 candidates) and the torso pendulum with two hidden effects at depth 2.
#include "pipeline/diagnosis/diagnose.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

const std::filesystem::path cases = std::filesystem::path(CVS_SOURCE_DIR) / "cases/hidden_effects";

void DiagnoseHeadNeckPendulumMode(benchmark::State& run) {
  cvs::DiagnosisOptions options;
  options.threads = 2;
  for (auto _ : run) {
    const cvs::Diagnosis diagnosis = cvs::diagnose(cases / "head_neck_pendulum_mode.json", options);
    benchmark::DoNotOptimize(diagnosis.rating_after);
    std::size_t candidates = 0;
    for (const auto& candidate : diagnosis.searches.front().candidates) candidates += candidate.error.empty() ? 1 : 0;
    run.counters["candidates_fitted"] = static_cast<double>(candidates);
  }
}
BENCHMARK(DiagnoseHeadNeckPendulumMode)->Unit(benchmark::kSecond)->Iterations(1);

void DiagnoseTorsoTwoEffectsDepthTwo(benchmark::State& run) {
  cvs::DiagnosisOptions options;
  options.threads = 2;
  options.depth = 2;
  for (auto _ : run) {
    const cvs::Diagnosis diagnosis = cvs::diagnose(cases / "torso_rubber_spine_friction_and_mode.json", options);
    benchmark::DoNotOptimize(diagnosis.rating_after);
  }
}
BENCHMARK(DiagnoseTorsoTwoEffectsDepthTwo)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace
