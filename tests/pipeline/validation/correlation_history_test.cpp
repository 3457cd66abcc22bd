#include "pipeline/validation/correlation_history.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace cvs {
namespace {

CaseValidation validation(const std::string& version, const std::string& sha, double rating) {
  CaseValidation v;
  v.case_name = "case_a";
  v.code_version = version;
  v.case_sha256 = sha;
  v.succeeded = true;
  CurveComparison curve;
  curve.channel = "honeycomb.force";
  curve.score.iso18571.overall = rating;
  curve.score.iso18571.grade = iso18571_grade(rating);
  v.curves.push_back(curve);
  ScalarComparison scalar;
  scalar.name = "time_to_impact";
  scalar.relative_error = -0.02;
  v.scalars.push_back(scalar);
  return v;
}

TEST(CorrelationHistory, AppendsReadsBackAndFindsADrop) {
  const auto file = std::filesystem::temp_directory_path() / ("cvs_history_test_" + std::to_string(::getpid())) / "history.tsv";
  std::filesystem::remove_all(file.parent_path());
  append_history(file, history_rows(validation("v1", "aaa", 0.90), "2026-01-01T00:00:00Z"));
  append_history(file, history_rows(validation("v1", "aaa", 0.90), "2026-01-02T00:00:00Z"));
  EXPECT_TRUE(rating_drops(read_history(file), 0.02).empty());
  // A model change (new case hash) that lowers the rating by 0.1.
  append_history(file, history_rows(validation("v1", "bbb", 0.80), "2026-01-03T00:00:00Z"));
  const auto history = read_history(file);
  ASSERT_EQ(history.size(), 6u);
  EXPECT_EQ(history[4].comparison, "honeycomb.force");
  EXPECT_NEAR(history[5].overall, 0.98, 1e-12); // scalar: 1 - |relative error|
  const auto drops = rating_drops(history, 0.02);
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0].comparison, "honeycomb.force");
  EXPECT_NEAR(drops[0].previous, 0.90, 1e-9);
  EXPECT_NEAR(drops[0].now, 0.80, 1e-9);
  // A rise is no regression.
  append_history(file, history_rows(validation("v2", "bbb", 0.95), "2026-01-04T00:00:00Z"));
  EXPECT_TRUE(rating_drops(read_history(file), 0.02).empty());
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp." + std::to_string(::getpid())));
  std::filesystem::remove_all(file.parent_path());
}

} // namespace
} // namespace cvs
