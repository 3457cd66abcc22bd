// The loop a user runs: validate, change the model, validate again, and see the rating move in
// the history and in the report's trend plot.
#include "pipeline/validation/correlation_history.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "reports/html_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace cvs {
namespace {

namespace fs = std::filesystem;

TEST(ValidationLoop, AModelChangeShowsInTheHistoryAndTheTrendPlot) {
  const fs::path directory = fs::temp_directory_path() / ("cvs_validation_loop_" + std::to_string(::getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  // The two-joint neck against its exact reference, the reference found by an absolute path.
  std::ifstream source(fs::path(CVS_SOURCE_DIR) / "cases/verification/neck_two_joint_oscillation.json");
  nlohmann::json text = nlohmann::json::parse(source);
  text["comparisons"][0]["measured"] = (fs::path(CVS_SOURCE_DIR) / "measured/verification/neck_two_joint_oscillation/exact.csv").string();
  text.erase("scalar_comparisons");
  text["solver"]["end_time"] = 0.5;
  const fs::path case_file = directory / "neck.json";
  const fs::path history_file = directory / "history.tsv";
  auto validate = [&](const std::string& created) {
    std::ofstream(case_file) << text.dump(2);
    const CaseValidation validation = validate_case(case_file, directory / "neck.h5");
    EXPECT_TRUE(validation.succeeded) << validation.error;
    append_history(history_file, history_rows(validation, created));
    return validation;
  };
  const CaseValidation before = validate("2026-01-01T00:00:00Z");
  // A model change: the neck's joints 20 % stiffer.
  for (auto& joint : text["joints"]) joint["flexure"]["linear"] = 29.95 * 1.2;
  const CaseValidation after = validate("2026-01-02T00:00:00Z");
  ASSERT_EQ(before.curves.size(), 1u);
  ASSERT_EQ(after.curves.size(), 1u);
  EXPECT_GT(before.curves[0].score.iso18571.overall, 0.99);
  EXPECT_LT(after.curves[0].score.iso18571.overall, before.curves[0].score.iso18571.overall - 0.1);
  EXPECT_NE(before.case_sha256, after.case_sha256);
  // The history holds both ratings and the regression gate sees the fall.
  const std::vector<HistoryRow> history = read_history(history_file);
  ASSERT_EQ(history.size(), 2u);
  const auto drops = rating_drops(history, 0.02);
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0].comparison, "head.pitch");
  // The report draws the trend.
  std::map<std::string, std::vector<HistoryPoint>> trends;
  for (const auto& row : history) trends[history_key(row.case_name, row.comparison)].push_back({row.code_version, row.created_utc, row.overall});
  write_html_report({after}, directory / "report", trends);
  bool trend_plot = false;
  for (const auto& entry : fs::recursive_directory_iterator(directory / "report"))
    trend_plot = trend_plot || entry.path().filename().string().rfind("trend-", 0) == 0;
  EXPECT_TRUE(trend_plot);
  fs::remove_all(directory);
}

} // namespace
} // namespace cvs
