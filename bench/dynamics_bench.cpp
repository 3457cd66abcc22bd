// Speed of the engine on the 15-segment Part 572 dummy: one right-hand-side evaluation (forward
// dynamics with every CVS joint torque) and a whole 0.2 s fall (cases/dummy/part572_free_fall.json).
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

void FreeFallPart572(benchmark::State& run) {
  const cvs::Model& model = dummy_model();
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
BENCHMARK(FreeFallPart572)->Unit(benchmark::kMillisecond);

} // namespace
