// Speed of the engine on the 15-segment Part 572 dummy: one right-hand-side evaluation (forward
// dynamics with every CVS joint torque) and a whole 0.2 s fall (cases/dummy/part572_free_fall.json).
#include "core/forward_sensitivities.hpp"
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

const cvs::Model& dummy_model() {
  static const cvs::Model model = cvs::load_case(std::string(CVS_SOURCE_DIR) + "/cases/dummy/part572_free_fall.json").model;
  return model;
}

void RightHandSidePart572(benchmark::State& run) {
  const cvs::Model& model = dummy_model();
  cvs::State state = cvs::make_state(model);
  std::vector<double> y(cvs::flat_state_size(state)), dydt(y.size());
  cvs::store_state(state, y.data());
  double time = 0.0;
  for (auto _ : run) {
    cvs::state_derivative(model, state, time, y.data(), dydt.data());
    benchmark::DoNotOptimize(dydt.data());
    time += 1e-6;
  }
  run.counters["dofs"] = state.velocity_size;
}
BENCHMARK(RightHandSidePart572);

// Whole runs of a model, with the solver's step and right-hand-side counts.
void time_whole_runs(benchmark::State& run, const cvs::Model& model) {
  long steps = 0, evaluations = 0;
  for (auto _ : run) {
    const cvs::Results results = cvs::simulate(model);
    steps = results.solver.steps;
    evaluations = results.solver.rhs_evaluations;
    benchmark::DoNotOptimize(results.time.data());
  }
  run.counters["steps"] = static_cast<double>(steps);
  run.counters["rhs_evaluations"] = static_cast<double>(evaluations);
}

void FreeFallPart572(benchmark::State& run) { time_whole_runs(run, dummy_model()); }
BENCHMARK(FreeFallPart572)->Unit(benchmark::kMillisecond);

// The belted sled (report Section 5.1, cases/belted_sled/run2049_harness.json): the seated start
// and 140 ms of the dummy in a three-belt harness under a 30 mph pulse, the belts rebalanced every
// 0.1 ms. The target: under 2 s on one core.
void BeltedSledRun(benchmark::State& run) {
  static const cvs::Model model =
      cvs::load_case(std::string(CVS_SOURCE_DIR) + "/cases/belted_sled/run2049_harness.json").model;
  time_whole_runs(run, model);
}
BENCHMARK(BeltedSledRun)->Unit(benchmark::kSecond)->Iterations(1);

// The air-bag sled (report Section 5.2, cases/airbag_sled/run_preinflated_bag.json): the seated
// start and 150 ms of the unbelted dummy against the inflating bag, its panels and the knee
// bolster (the full inflation a root where the integrator restarts). The target: under 3 s.
void AirbagSledRun(benchmark::State& run) {
  static const cvs::Model model =
      cvs::load_case(std::string(CVS_SOURCE_DIR) + "/cases/airbag_sled/run_preinflated_bag.json").model;
  time_whole_runs(run, model);
}
BENCHMARK(AirbagSledRun)->Unit(benchmark::kSecond)->Iterations(1);

// The rubber-spine torso pendulum (run 16: contacts with R/G memory, Coulomb friction) alone and
// with forward sensitivities to the weights of 1 or 3 segments, against the one or three extra runs forward differences would take.
const cvs::Model& torso_model() {
  static const cvs::Model model = cvs::load_case(std::string(CVS_SOURCE_DIR) + "/cases/torso_pendulum/rubber_spine_run16.json").model;
  return model;
}

std::vector<cvs::Model> torso_perturbed(int count) {
  std::vector<cvs::Model> models;
  for (int i = 0; i < count; ++i) {
    cvs::Model model = torso_model();
    model.segments[static_cast<std::size_t>(i)].mass *= 1.0 + 1e-6;
    cvs::finalize_model(model);
    models.push_back(std::move(model));
  }
  return models;
}

void TorsoPendulumRun(benchmark::State& run) {
  for (auto _ : run) {
    const cvs::Results results = cvs::simulate(torso_model());
    benchmark::DoNotOptimize(results.time.data());
  }
}
BENCHMARK(TorsoPendulumRun)->Unit(benchmark::kMillisecond);

void TorsoPendulumRunWithSensitivities(benchmark::State& run) {
  const int count = static_cast<int>(run.range(0));
  const std::vector<cvs::Model> perturbed = torso_perturbed(count);
  const std::vector<double> steps(static_cast<std::size_t>(count), 1e-6);
  for (auto _ : run) {
    const cvs::SensitivityRun results = cvs::simulate_with_sensitivities(torso_model(), perturbed, steps);
    benchmark::DoNotOptimize(results.nominal.time.data());
  }
}
BENCHMARK(TorsoPendulumRunWithSensitivities)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

} // namespace
