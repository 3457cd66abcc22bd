// Tasks spread over MPI ranks with every result on every rank (pipeline/ranks/rank_tasks), as
// `cvs diagnose` uses them: under `mpirun -np 3` the candidates' fits run on three ranks, each
// rank steering its next search by the others' fits, and the diagnosis is the threads' one, every
// number of its diagnosis.json the same but the wall time (run by `make test` with Open MPI's
// mpirun, allowed to run as root where the tests do).
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace cvs {
namespace {

class RankTasks : public test::ScratchDirectoryTest {};

// diagnosis.json without its wall time.
nlohmann::json diagnosis_without_wall_time(const std::filesystem::path& directory) {
  nlohmann::json diagnosis = test::read_json(directory / "diagnosis.json");
  EXPECT_TRUE(diagnosis.contains("wall_seconds"));
  diagnosis.erase("wall_seconds");
  return diagnosis;
}

TEST_F(RankTasks, ThreeMpiRanksFitTheDiagnosisCandidatesAndGiveTheThreadsDiagnosis) {
  const std::filesystem::path case_file = directory_ / "stretch.json";
  std::ofstream(case_file) << test::committed_case_with_absolute_paths("hidden_effects/airbag_config1_031psi_stretch").dump(1);
  const test::CommandOutcome threads = test::run_cvs("diagnose '" + case_file.string() + "' -j 2 --out '" + (directory_ / "threads").string() + "'");
  ASSERT_EQ(threads.exit_code, 0) << threads.output;
  const test::CommandOutcome ranks =
      test::run_cvs_on_ranks(3, "diagnose '" + case_file.string() + "' -j 1 --out '" + (directory_ / "ranks").string() + "'");
  ASSERT_EQ(ranks.exit_code, 0) << ranks.output;
  const std::string& output = ranks.output;
  EXPECT_NE(output.find("the fits on 3 MPI ranks"), std::string::npos) << output;
  // Rank 0 alone prints: one verdict.
  const auto first = output.find("verdict: ");
  ASSERT_NE(first, std::string::npos) << output;
  EXPECT_EQ(output.find("verdict: ", first + 1), std::string::npos) << output;
  const nlohmann::json on_threads = diagnosis_without_wall_time(directory_ / "threads");
  const nlohmann::json on_ranks = diagnosis_without_wall_time(directory_ / "ranks");
  EXPECT_EQ(on_ranks["verdict"], "explained");
  EXPECT_GE(on_ranks["searches"][0]["candidates"].size(), 5u) << "candidates enough to spread";
  EXPECT_EQ(on_ranks.dump(), on_threads.dump()) << "the same diagnosis, number for number";
}

} // namespace
} // namespace cvs
