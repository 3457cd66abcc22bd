// The reference of issue 18: MuJoCo's mj_forward (MuJoCo 2.2, Debian's libmujoco-dev) on the
// chains of chain_bench.cpp, built as MJCF with the same masses, inertias, lengths, joint
// stiffness and damping, gravity across the chain and the same joint rates. Built only where
// CMake finds MuJoCo.
#include <mujoco/mujoco.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace mujoco_reference_bench {

// MJCF of `segments` bodies nested along -z, each on a ball or hinge joint at its top.
std::string chain_xml(int segments, bool ball) {
  constexpr double inch = 0.0254, pound = 4.4482216152605, degree = M_PI / 180.0;
  const double mass = 10.0 * pound / 9.80665, length = 6.0 * inch;
  const double flexure = 5.0 * pound * inch / degree, viscous = 0.01 * pound * inch / degree;
  char line[400];
  std::string xml = "<mujoco><option gravity=\"9.80665 0 0\" integrator=\"Euler\"/><worldbody>";
  std::string closing;
  for (int s = 0; s < segments; ++s) {
    std::snprintf(line, sizeof line,
                  "<body pos=\"0 0 %g\"><inertial pos=\"0 0 %g\" mass=\"%g\" diaginertia=\"%g %g %g\"/>"
                  "<joint type=\"%s\" axis=\"0 1 0\" stiffness=\"%g\" damping=\"%g\"/>",
                  s == 0 ? 0.0 : -length, -0.5 * length, mass, 0.5 * pound * inch, 0.5 * pound * inch, 0.2 * pound * inch,
                  ball ? "ball" : "hinge", flexure, viscous);
    xml += line;
    closing += "</body>";
  }
  return xml + closing + "</worldbody></mujoco>";
}

void forward(benchmark::State& run, bool ball) {
  const int segments = static_cast<int>(run.range(0));
  const auto file = std::filesystem::temp_directory_path() / ("cvs_mujoco_chain_" + std::to_string(segments) + ".xml");
  std::ofstream(file) << chain_xml(segments, ball);
  char error[1000] = "";
  mjModel* model = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  std::filesystem::remove(file);
  if (!model) {
    run.SkipWithError(error);
    return;
  }
  mjData* data = mj_makeData(model);
  constexpr double degree = M_PI / 180.0;
  for (int j = 0; j < model->nv; ++j) data->qvel[j] = (j % 2 ? -20.0 : 20.0) * degree;
  for (auto _ : run) {
    mj_forward(model, data);
    benchmark::DoNotOptimize(data->qacc);
  }
  run.counters["dofs"] = model->nv;
  mj_deleteData(data);
  mj_deleteModel(model);
}

void MujocoBallChainForward(benchmark::State& run) { forward(run, true); }
void MujocoPinChainForward(benchmark::State& run) { forward(run, false); }
BENCHMARK(MujocoBallChainForward)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(MujocoPinChainForward)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);

} // namespace mujoco_reference_bench
