// Speed of the air bag: one lens penetration of the report's 8 in hemisphere into the 10, 10,
// 15 in bag, and a whole static test (1441 KINSOL equilibria of configuration 2 at 0.31 psi).
#include "core/airbag_penetration.hpp"
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

constexpr double inch = 0.0254;

void PenetrationHemisphereIntoBag(benchmark::State& run) {
  const cvs::PlacedEllipsoid bag{cvs::Vec3::Zero(), cvs::Mat3::Identity(), cvs::Vec3(15, 10, 10) * inch};
  cvs::PlacedEllipsoid body{cvs::Vec3(0, 0, -12 * inch), cvs::Mat3::Identity(), cvs::Vec3::Constant(4 * inch)};
  for (auto _ : run) {
    const cvs::BagPenetration penetration = cvs::ellipsoid_bag_penetration(bag, body);
    benchmark::DoNotOptimize(penetration.volume);
    body.center.z() += 1e-9;
  }
}
BENCHMARK(PenetrationHemisphereIntoBag);

void StaticTestConfigurationTwo(benchmark::State& run) {
  const cvs::Model model =
      cvs::load_case(std::string(CVS_SOURCE_DIR) + "/cases/airbag_static/configuration_2_031psi.json").model;
  long iterations = 0;
  for (auto _ : run) {
    const cvs::Results results = cvs::simulate(model);
    iterations = results.solver.rhs_evaluations;
    benchmark::DoNotOptimize(results.time.data());
  }
  run.counters["newton_iterations"] = static_cast<double>(iterations);
}
BENCHMARK(StaticTestConfigurationTwo)->Unit(benchmark::kMillisecond);

} // namespace
