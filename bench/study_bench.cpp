// Speed of `cvs sweep`: the committed torso-pendulum study (1280 runs of about 15 ms) on threads
// in this process, and under `mpirun -np N` (the built cvs program, launch included), in runs
// per second of wall time; the parallel efficiency is the rate on N against N times the rate on 1.
#include "pipeline/study/sweep.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

const std::filesystem::path study_file = std::filesystem::path(CVS_SOURCE_DIR) / "cases/studies/torso_honeycomb_sensitivity.json";

void StudyOnThreads(benchmark::State& run) {
  const cvs::Study study = cvs::load_study(study_file);
  std::size_t runs = 0;
  for (auto _ : run) {
    const cvs::StudyResults results = cvs::run_study(study, static_cast<int>(run.range(0)));
    benchmark::DoNotOptimize(results.runs.data());
    runs += results.runs.size();
  }
  run.SetItemsProcessed(static_cast<std::int64_t>(runs));
}
BENCHMARK(StudyOnThreads)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void StudyOnMpiRanks(benchmark::State& run) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("cvs_study_bench_" + std::to_string(run.range(0)));
  const std::string command = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " +
                              std::to_string(run.range(0)) + " '" + CVS_BINARY + "' sweep '" + study_file.string() + "' --out '" +
                              (out / "study.h5").string() + "' --page '" + (out / "page").string() + "' > /dev/null";
  for (auto _ : run) {
    // A fresh file each time: nothing to resume.
    std::filesystem::remove_all(out);
    if (std::system(command.c_str()) != 0) run.SkipWithError("mpirun cvs sweep failed");
  }
  std::filesystem::remove_all(out);
  run.SetItemsProcessed(static_cast<std::int64_t>(run.iterations()) * 1280);
}
BENCHMARK(StudyOnMpiRanks)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

} // namespace
