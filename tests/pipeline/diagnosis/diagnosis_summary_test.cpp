// Reading back the diagnosis pages that `cvs diagnose` left under a folder.
#include "pipeline/diagnosis/diagnosis_summary.hpp"

#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;

class DiagnosisSummaries : public test::ScratchDirectoryTest {
protected:
  // A page directory under the scratch directory with its index.html and the given diagnosis.json.
  fs::path page(const std::string& relative, const std::string& json) const {
    write_file(relative + "/index.html", "<html>");
    return write_file(relative + "/diagnosis.json", json).parent_path();
  }
};

TEST_F(DiagnosisSummaries, ReadsEveryPageByCaseName) {
  page("torso", R"({"case": "torso_pendulum", "verdict": "explained", "reason": "r", "rating_before": 0.5,
                    "rating_after": 0.9, "noise_floor": 0.95, "noise_floor_tolerance": 0.02,
                    "fix": {"effects": [{"type": "joint_stop_hardening", "on": "neck"}, {"type": "t", "on": "e"}]}})");
  page("sled/run 7", R"({"verdict": "unexplained", "fix": {"effects": [{"type": "joint_stop_hardening", "on": "neck"}]}})");
  page("broken", "{ not json");
  const auto summaries = find_diagnosis_summaries(directory_);
  ASSERT_EQ(summaries.size(), 3u);
  EXPECT_EQ(summaries[0].case_name, "broken");
  EXPECT_EQ(summaries[0].error, "diagnosis.json is not a JSON object");
  EXPECT_EQ(summaries[1].case_name, "sled/run 7") << "without a case, the directory under the root";
  EXPECT_EQ(summaries[1].verdict, "unexplained");
  EXPECT_TRUE(std::isnan(summaries[1].rating_before));
  EXPECT_EQ(summaries[1].effects, "") << "an unexplained page's fix (from an older version) is not listed";
  EXPECT_EQ(summaries[2].case_name, "torso_pendulum");
  EXPECT_EQ(summaries[2].page, directory_ / "torso");
  EXPECT_EQ(summaries[2].verdict, "explained");
  EXPECT_EQ(summaries[2].reason, "r");
  EXPECT_DOUBLE_EQ(summaries[2].rating_after, 0.9);
  EXPECT_DOUBLE_EQ(summaries[2].noise_floor_tolerance, 0.02);
  EXPECT_EQ(summaries[2].effects, "joint_stop_hardening on neck, t on e");
  EXPECT_TRUE(summaries[2].error.empty());
}

TEST_F(DiagnosisSummaries, SkipsHiddenDeepAndNestedPages) {
  page(".cvs-diagnosis-staging-abc", R"({"case": "hidden"})");
  page("1/2/3/4/5/six_levels", R"({"case": "six"})");
  page("1/2/3/4/5/6/seven_levels", R"({"case": "seven"})");
  page("outer", R"({"case": "outer"})");
  page("outer/plots/inner", R"({"case": "inner"})");
  const auto summaries = find_diagnosis_summaries(directory_);
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[0].case_name, "outer");
  EXPECT_EQ(summaries[1].case_name, "six");
}

TEST_F(DiagnosisSummaries, RootThatIsAPageOrMissing) {
  const fs::path single = page("single", R"({"case": "one"})");
  const auto summaries = find_diagnosis_summaries(single);
  ASSERT_EQ(summaries.size(), 1u);
  EXPECT_EQ(summaries[0].page, single);
  EXPECT_TRUE(find_diagnosis_summaries(directory_ / "no such directory").empty());
  EXPECT_TRUE(find_diagnosis_summaries({}).empty());
}

} // namespace
} // namespace cvs
