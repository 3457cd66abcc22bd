// Reusing a diagnosis: the key changes with every input that changes the answer (case bytes,
// measured bytes, depth, evaluations, the program) and not with the thread count; a page is reused
// only when its diagnosis.json holds the key and its index.html exists; `cvs diagnose` reuses a
// page and reruns it with --force.
#include "pipeline/diagnosis/diagnosis_reuse.hpp"

#include "pipeline/case/case_loader.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;

class DiagnosisReuse : public test::ScratchDirectoryTest {};

TEST_F(DiagnosisReuse, TheKeyFollowsTheCaseTheDataAndTheOptionsButNotTheThreads) {
  LoadedCase loaded = load_case(test::committed_case_file("hidden_effects/pin_spine_chest_pitch"));
  write_file("data/channels.txt", "one");
  write_file("data/sub/more.txt", "two");
  DiagnosisOptions options;
  options.measured = directory_ / "data";
  const std::string key = diagnosis_input_hash(loaded, options);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(diagnosis_input_hash(loaded, options), key) << "the same inputs give the same key";

  DiagnosisOptions relative = options;
  relative.measured = fs::relative(directory_ / "data", fs::current_path());
  EXPECT_EQ(diagnosis_input_hash(loaded, relative), key) << "the folder named from the working directory";

  DiagnosisOptions more_threads = options;
  more_threads.threads = 7;
  EXPECT_EQ(diagnosis_input_hash(loaded, more_threads), key);

  DiagnosisOptions deeper = options;
  deeper.depth = 2;
  EXPECT_NE(diagnosis_input_hash(loaded, deeper), key);
  DiagnosisOptions shorter = options;
  shorter.max_evaluations = 40;
  EXPECT_NE(diagnosis_input_hash(loaded, shorter), key);

  write_file("data/sub/more.txt", "twO");
  const std::string changed_data = diagnosis_input_hash(loaded, options);
  EXPECT_NE(changed_data, key) << "a byte of a measured file in a subfolder";
  write_file("data/new.txt", "");
  EXPECT_NE(diagnosis_input_hash(loaded, options), changed_data) << "a new measured file";

  const std::string before = diagnosis_input_hash(loaded, options);
  loaded.sha256_input.back() ^= 1;
  EXPECT_NE(diagnosis_input_hash(loaded, options), before) << "a byte of the case";
}

TEST_F(DiagnosisReuse, TheCasesComparisonsNameTheMeasuredFiles) {
  const LoadedCase loaded = load_case(test::committed_case_file("hidden_effects/pin_spine_chest_pitch"));
  const std::vector<fs::path> files = diagnosis_measured_files(loaded, std::nullopt);
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) EXPECT_TRUE(fs::is_regular_file(file)) << file;
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
}

TEST_F(DiagnosisReuse, APageIsReusedOnlyWithItsKeyAndItsIndex) {
  write_file("page/diagnosis.json", R"({"input_hash": "abc", "verdict": "explained"})");
  EXPECT_FALSE(reusable_diagnosis(directory_ / "page", "abc")) << "no index.html";
  write_file("page/index.html", "<html>");
  const auto stored = reusable_diagnosis(directory_ / "page", "abc");
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->at("verdict"), "explained");
  EXPECT_FALSE(reusable_diagnosis(directory_ / "page", "abd"));
  write_file("page/diagnosis.json", "{ not json");
  EXPECT_FALSE(reusable_diagnosis(directory_ / "page", "abc"));
  EXPECT_FALSE(reusable_diagnosis(directory_ / "missing", "abc"));
}

TEST_F(DiagnosisReuse, TheCommandReusesAnUnchangedDiagnosisAndForceRerunsIt) {
  const std::string command = "diagnose '" + test::committed_case_file("hidden_effects/pin_spine_chest_pitch").string() +
                              "' --out '" + (directory_ / "page").string() + "'";
  const test::CommandOutcome first = test::run_cvs(command);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(first.output.find("reused"), std::string::npos) << first.output;
  const auto written = fs::last_write_time(directory_ / "page" / "diagnosis.json");

  const test::CommandOutcome second = test::run_cvs(command + " -j 1");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("reused"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("verdict: explained"), std::string::npos) << second.output;
  EXPECT_EQ(fs::last_write_time(directory_ / "page" / "diagnosis.json"), written) << "nothing rewritten";

  const test::CommandOutcome forced = test::run_cvs(command + " --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(forced.output.find("reused"), std::string::npos) << forced.output;
}

} // namespace
} // namespace cvs
