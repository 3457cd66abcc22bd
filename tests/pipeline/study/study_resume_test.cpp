// A study killed and restarted resumes (pipeline/study/sweep): `cvs sweep` is killed with SIGKILL
// once its file holds some runs; the restart takes those runs from the file instead of running
// them again, and its table is the uninterrupted run's, bit for bit.
#include "pipeline/study/study_results_file.hpp"
#include "pipeline/study/sweep.hpp"

#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace cvs {
namespace {

class StudyResume : public test::ScratchDirectoryTest {};

TEST_F(StudyResume, AKilledStudyResumesFromItsFileAndEndsWithTheUninterruptedTable) {
  // The committed honeycomb study at 64 rows: 320 runs of about 15 ms, written every 16.
  nlohmann::json study;
  std::ifstream(std::filesystem::path(CVS_SOURCE_DIR) / "cases/studies/torso_honeycomb_sensitivity.json") >> study;
  study["case"] = (std::filesystem::path(CVS_SOURCE_DIR) / "cases/torso_pendulum/rubber_spine_run25.json").string();
  study["design"]["samples"] = 64;
  const std::filesystem::path study_file = directory_ / "study.json", out = directory_ / "study.h5";
  std::ofstream(study_file) << study.dump(1);

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(CVS_BINARY, CVS_BINARY, "sweep", study_file.c_str(), "--out", out.c_str(), "-j", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it as soon as its file holds runs.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(out) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study ended before it was killed";
  const StudyResults partial = read_study_results(out);
  int completed = 0;
  for (const StudyRun& run : partial.runs) completed += run.completed;
  ASSERT_GT(completed, 0);
  ASSERT_LT(completed, 320);

  const test::CommandOutcome restarted = test::run_cvs("sweep '" + study_file.string() + "' --out '" + out.string() + "' -j 2");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output;
  const std::size_t at = restarted.output.find("resumed ");
  ASSERT_NE(at, std::string::npos) << restarted.output;
  EXPECT_GE(std::stoi(restarted.output.substr(at + 8)), completed) << restarted.output;

  const StudyResults whole = read_study_results(out);
  const StudyResults uninterrupted = run_study(load_study(study_file), 2);
  ASSERT_EQ(whole.runs.size(), uninterrupted.runs.size());
  for (std::size_t k = 0; k < whole.runs.size(); ++k) {
    EXPECT_TRUE(whole.runs[k].completed) << k;
    EXPECT_EQ(whole.runs[k].inputs, uninterrupted.runs[k].inputs) << k;
    EXPECT_EQ(whole.runs[k].outputs, uninterrupted.runs[k].outputs) << k;
  }
  // A changed study does not resume: another seed runs everything again.
  study["design"]["seed"] = 2;
  std::ofstream(study_file) << study.dump(1);
  const test::CommandOutcome other = test::run_cvs("sweep '" + study_file.string() + "' --out '" + out.string() + "' -j 2");
  ASSERT_EQ(other.exit_code, 0) << other.output;
  EXPECT_EQ(other.output.find("resumed "), std::string::npos) << other.output;
}

} // namespace
} // namespace cvs
