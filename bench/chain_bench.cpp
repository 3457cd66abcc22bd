// Cost against size (issue 18): generated chains of 10 lb segments, 6 in long, on ball or pin
// joints (flexure 5 in-lb/deg, torsion 2 in-lb/deg, viscous 0.01 in-lb-s/deg), hung from the
// reference under gravity across them, every joint turning (20 deg/s alternating, 5 deg/s about
// the segment's axis): one right-hand side, and 20 ms at the default tolerances (BDF, relative
// 1e-8, absolute 1e-10) with the dense and with the Krylov linear solver, per step.
#include "core/simulate.hpp"
#include "core/rotation.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace chain_bench {

cvs::Model chain(int segments, cvs::JointType type) {
  constexpr double inch = 0.0254, pound = 4.4482216152605, degree = M_PI / 180.0;
  cvs::Model model;
  model.name = "chain";
  model.gravity = cvs::Vec3(cvs::standard_gravity, 0.0, 0.0);
  for (int s = 0; s < segments; ++s) {
    cvs::Segment segment;
    segment.name = "S" + std::to_string(s);
    segment.mass = 10.0 * pound / cvs::standard_gravity;
    segment.principal_moments = cvs::Vec3(0.5, 0.5, 0.2) * pound * inch;
    model.segments.push_back(segment);
    cvs::Joint joint;
    joint.name = "J" + std::to_string(s);
    joint.type = type;
    joint.parent = s == 0 ? cvs::reference_frame : s - 1;
    joint.child = s;
    joint.location_in_parent = cvs::Vec3(0.0, 0.0, s == 0 ? 0.0 : 3.0 * inch);
    joint.location_in_child = cvs::Vec3(0.0, 0.0, -3.0 * inch);
    joint.axes[0].spring.linear = 5.0 * pound * inch / degree;
    joint.axes[1].spring.linear = 2.0 * pound * inch / degree;
    joint.axes[0].damping.viscous = 0.01 * pound * inch / degree;
    model.joints.push_back(joint);
    cvs::JointInitialState initial;
    const double swing = (s % 2 ? -20.0 : 20.0) * degree;
    if (type == cvs::JointType::ball) initial.rates = cvs::Vec3(0.0, swing, 5.0 * degree);
    else initial.rates[0] = swing;
    model.initial_state.push_back(initial);
  }
  model.solver.end_time = 0.02;
  model.solver.output_interval = 0.001;
  cvs::finalize_model(model);
  return model;
}

void right_hand_side(benchmark::State& run, cvs::JointType type) {
  const cvs::Model model = chain(static_cast<int>(run.range(0)), type);
  cvs::State state = cvs::make_state(model);
  std::vector<double> y(cvs::flat_state_size(state)), dydt(y.size());
  cvs::store_state(state, y.data());
  for (auto _ : run) {
    cvs::state_derivative(model, state, 0.0, y.data(), dydt.data());
    benchmark::DoNotOptimize(dydt.data());
  }
  run.counters["states"] = static_cast<double>(y.size());
}

void whole_run(benchmark::State& run, cvs::JointType type, cvs::LinearSolver solver) {
  cvs::Model model = chain(static_cast<int>(run.range(0)), type);
  model.solver.linear_solver = solver;
  long steps = 0;
  double seconds = 0.0;
  for (auto _ : run) {
    const cvs::Results results = cvs::simulate(model);
    steps = results.solver.steps;
    seconds = results.solver.wall_seconds;
    if (!results.solver.stopped_early.empty()) run.SkipWithError(results.solver.stopped_early.c_str());
  }
  run.counters["steps"] = static_cast<double>(steps);
  run.counters["ms_per_step"] = steps > 0 ? 1e3 * seconds / static_cast<double>(steps) : 0.0;
}

void BallChainRightHandSide(benchmark::State& run) { right_hand_side(run, cvs::JointType::ball); }
void PinChainRightHandSide(benchmark::State& run) { right_hand_side(run, cvs::JointType::pin); }
void BallChainDense(benchmark::State& run) { whole_run(run, cvs::JointType::ball, cvs::LinearSolver::dense); }
void BallChainKrylov(benchmark::State& run) { whole_run(run, cvs::JointType::ball, cvs::LinearSolver::krylov); }
void PinChainDense(benchmark::State& run) { whole_run(run, cvs::JointType::pin, cvs::LinearSolver::dense); }
void PinChainKrylov(benchmark::State& run) { whole_run(run, cvs::JointType::pin, cvs::LinearSolver::krylov); }

BENCHMARK(BallChainRightHandSide)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(PinChainRightHandSide)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BallChainDense)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond);
BENCHMARK(BallChainKrylov)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond);
BENCHMARK(PinChainDense)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond);
BENCHMARK(PinChainKrylov)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond);

} // namespace chain_bench
