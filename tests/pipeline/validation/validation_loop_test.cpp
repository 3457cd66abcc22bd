// The loop a user runs: validate, change the model, validate again, and see the rating move in
// the history and in the report's trend plot.
#include "pipeline/validation/correlation_history.hpp"
#include "pipeline/validation/rating_trends.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "reports/html_report.hpp"
#include "tests/pipeline/validation/neck_case_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <unistd.h>

namespace cvs {
namespace {

namespace fs = std::filesystem;

TEST(ValidationLoop, AModelChangeShowsInTheHistoryAndTheTrendPlot) {
  const fs::path directory = fs::temp_directory_path() / ("cvs_validation_loop_" + std::to_string(::getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  nlohmann::json text = short_neck_case();
  const fs::path case_file = directory / "neck.json";
  const fs::path history_file = directory / "history.tsv";
  auto validate = [&](const std::string& created) {
    write_case(text, case_file);
    const CaseValidation validation = validate_case(case_file, directory / "neck.h5");
    EXPECT_TRUE(validation.succeeded) << validation.error;
    append_history(history_file, history_rows(validation, created));
    return validation;
  };
  const CaseValidation before = validate("2026-01-01T00:00:00Z");
  // A model change: the neck's joints 20 % stiffer.
  stiffen_neck(text, 1.2);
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
  write_html_report({after}, directory / "report", rating_trends(history));
  bool trend_plot = false;
  for (const auto& entry : fs::recursive_directory_iterator(directory / "report"))
    trend_plot = trend_plot || entry.path().filename().string().rfind("trend-", 0) == 0;
  EXPECT_TRUE(trend_plot);
  fs::remove_all(directory);
}

} // namespace
} // namespace cvs
