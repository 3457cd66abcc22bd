// Studies over MPI ranks (pipeline/study/study_ranks): `mpirun -np 2 cvs sweep` gives the same
// HDF5 table as threads for the same seed, bit for bit, failures included; run on this machine
// by `make test` (Open MPI's mpirun, allowed to run as root where the tests do).
#include "pipeline/study/study_results_file.hpp"
#include "pipeline/study/sweep.hpp"

#include "tests/test_support/free_ball_case.hpp"
#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace cvs {
namespace {

class StudyRanks : public test::ScratchDirectoryTest {};

TEST_F(StudyRanks, TwoMpiRanksGiveTheThreadsTableBitForBit) {
  std::ofstream(directory_ / "ball.json") << test::free_ball_case("falling_ball", 0.0, 0.3).dump(1);
  // Weights from -5 lb: the runs below zero fail, on whichever rank they land.
  const nlohmann::json study = nlohmann::json::parse(R"({
    "name": "ranks", "case": "ball.json",
    "inputs": [{"name": "v0", "pointer": "/initial_state/segments/BALL/velocity/2", "uniform": [-50, 50]},
               {"name": "weight", "pointer": "/segments/0/weight", "uniform": [-5, 20]}],
    "design": {"kind": "saltelli", "samples": 40, "seed": 11},
    "outputs": [{"scalar": "z_end"}]})");
  std::ofstream(directory_ / "study.json") << study.dump(1);
  const test::CommandOutcome launch = test::run_cvs_on_ranks(
      2, "sweep '" + (directory_ / "study.json").string() + "' --out '" + (directory_ / "ranks.h5").string() + "'");
  ASSERT_EQ(launch.exit_code, 0) << launch.output;
  const std::string& output = launch.output;
  EXPECT_NE(output.find("160 runs of"), std::string::npos) << output;
  EXPECT_NE(output.find("on 2 MPI ranks"), std::string::npos) << output;
  const StudyResults ranks = read_study_results(directory_ / "ranks.h5");
  const StudyResults threads = run_study(load_study(directory_ / "study.json"), 2);
  ASSERT_EQ(ranks.runs.size(), 160u);
  ASSERT_EQ(threads.runs.size(), 160u);
  int failed = 0;
  for (std::size_t k = 0; k < ranks.runs.size(); ++k) {
    EXPECT_EQ(ranks.runs[k].inputs, threads.runs[k].inputs) << k;
    ASSERT_EQ(ranks.runs[k].outputs.size(), 1u);
    if (std::isnan(threads.runs[k].outputs[0])) {
      EXPECT_TRUE(std::isnan(ranks.runs[k].outputs[0])) << k;
      ++failed;
    } else {
      EXPECT_EQ(ranks.runs[k].outputs[0], threads.runs[k].outputs[0]) << k;
    }
    EXPECT_EQ(ranks.runs[k].error, threads.runs[k].error) << k;
  }
  EXPECT_GT(failed, 0) << "some weights were negative";
  EXPECT_LT(failed, 160);
  // Again on the same file: rank 0 resumes every run, hands none out, and the ranks still end.
  const test::CommandOutcome again = test::run_cvs_on_ranks(
      2, "sweep '" + (directory_ / "study.json").string() + "' --out '" + (directory_ / "ranks.h5").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("resumed 160 runs"), std::string::npos) << again.output;
}

} // namespace
} // namespace cvs
