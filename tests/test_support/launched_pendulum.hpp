// The fits' smooth test problem: the compound pendulum (cases/verification) cut to 0.7 s and
// launched at 60 deg/s, its pitch measured from a launch 10 % faster (committed_cases.hpp
// faster_launch_truth), and the diagnosis channels against those measurements.
#pragma once

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/diagnosis/synthesize.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

namespace cvs::test {

struct LaunchedPendulum {
  LoadedCase loaded;
  Results baseline; // the model's own run (launch factor 1)
  std::vector<DiagnosisChannel> channels;
};

// Writes the case, the truth and the measurements under `directory`; `noise` in degrees.
inline LaunchedPendulum launched_pendulum(const std::filesystem::path& directory, double noise) {
  const std::filesystem::path case_file = directory / "launched.json", truth_file = directory / "launch_truth.json";
  std::ofstream(case_file) << short_compound_pendulum(60.0).dump(2);
  std::ofstream(truth_file) << faster_launch_truth(noise).dump(2);
  synthesize(case_file, truth_file, directory / "launch");
  LaunchedPendulum pendulum;
  pendulum.loaded = load_case(case_file);
  pendulum.baseline = simulate(pendulum.loaded.model);
  pendulum.channels = diagnosis_channels(pendulum.loaded, pendulum.baseline, directory / "launch");
  return pendulum;
}

} // namespace cvs::test
