// validate_suite, what `cvs validate` runs before it writes the report: small real cases in a
// temporary folder, validated on two threads, with their history, trends and rating drops.
#include "pipeline/validation/validate_suite.hpp"

#include "pipeline/files/atomic_file.hpp"
#include "tests/pipeline/validation/neck_case_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;

// A scratch folder with cases/, out/ and history.tsv.
class ValidateSuite : public ::testing::Test {
protected:
  ValidateSuite() : scratch_(fs::temp_directory_path(), "cvs_validate_suite_") {}

  fs::path folder() const { return scratch_.path(); }
  fs::path cases() const { return folder() / "cases"; }
  fs::path out() const { return folder() / "out"; }
  fs::path history() const { return folder() / "history.tsv"; }

  // The short neck case named `name` in cases/<file>, its joints stiffer by `stiffness_factor`.
  void write_neck(const std::string& file, const std::string& name, double stiffness_factor = 1.0) {
    nlohmann::json text = short_neck_case();
    text["name"] = name;
    if (stiffness_factor != 1.0) stiffen_neck(text, stiffness_factor);
    write_case(text, cases() / file);
  }

  SuiteOptions options() const {
    SuiteOptions options;
    options.cases = cases();
    options.out = out();
    options.history_file = history();
    options.workers = 2;
    return options;
  }

private:
  TemporaryDirectory scratch_;
};

// The history keeps six significant digits.
constexpr double history_precision = 1e-6;

double rating_of(const CaseValidation& validation) {
  return validation.curves.empty() ? -1.0 : validation.curves[0].score.iso18571.overall;
}

TEST_F(ValidateSuite, AFailingCaseDoesNotStopTheOthers) {
  write_neck("a.json", "neck_a");
  std::ofstream(cases() / "b_broken.json") << "{ not json";
  write_neck("c.json", "neck_c");
  // Shared models are not cases.
  fs::create_directories(cases() / "models");
  std::ofstream(cases() / "models" / "part.json") << "{ not a case either";
  SuiteOptions options = this->options();
  std::vector<std::size_t> finished;
  std::set<std::string> reported;
  options.on_case_finished = [&](std::size_t count, std::size_t total, const CaseValidation& validation) {
    EXPECT_EQ(total, 3u);
    finished.push_back(count);
    reported.insert(validation.case_file.filename().string());
  };
  const SuiteValidation suite = validate_suite(options);
  EXPECT_EQ(finished, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(reported, (std::set<std::string>{"a.json", "b_broken.json", "c.json"}));
  ASSERT_EQ(suite.cases.size(), 3u);
  EXPECT_EQ(suite.failed, 1u);
  EXPECT_TRUE(suite.cases[0].succeeded) << suite.cases[0].error;
  EXPECT_FALSE(suite.cases[1].succeeded);
  EXPECT_NE(suite.cases[1].error.find("b_broken.json"), std::string::npos) << suite.cases[1].error;
  EXPECT_TRUE(suite.cases[2].succeeded) << suite.cases[2].error;
  EXPECT_GT(rating_of(suite.cases[2]), 0.99);
  EXPECT_TRUE(fs::exists(out() / "results" / "a.h5"));
  EXPECT_TRUE(fs::exists(out() / "results" / "c.h5"));
  EXPECT_FALSE(fs::exists(out() / "results" / "b_broken.h5"));
  // The failed case has no rating: the history holds the two others.
  EXPECT_EQ(suite.history.size(), 2u);
}

TEST_F(ValidateSuite, HistoryRowsAreAppendedInOneAtomicWrite) {
  write_neck("a.json", "neck_a");
  write_neck("nested/b.json", "neck_b");
  // An earlier row stays first.
  HistoryRow earlier;
  earlier.created_utc = "2026-01-01T00:00:00Z";
  earlier.code_version = "v0.1";
  earlier.case_name = "neck_a";
  earlier.comparison = "head.pitch";
  earlier.overall = 0.5;
  append_history(history(), {earlier});

  const SuiteValidation suite = validate_suite(options());
  const std::vector<HistoryRow> rows = read_history(history());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].code_version, "v0.1");
  // This run's rows, one per case and comparison, all of one time and in the order of the cases.
  EXPECT_EQ(rows[1].case_name, "neck_a");
  EXPECT_EQ(rows[2].case_name, "neck_b");
  EXPECT_EQ(rows[1].created_utc, rows[2].created_utc);
  EXPECT_EQ(rows[2].comparison, "head.pitch");
  EXPECT_NEAR(rows[2].overall, rating_of(suite.cases[1]), history_precision);
  EXPECT_EQ(suite.history.size(), rows.size());
  // Written whole and renamed into place: nothing but the history beside it.
  std::set<std::string> beside;
  for (const auto& entry : fs::directory_iterator(folder())) beside.insert(entry.path().filename().string());
  EXPECT_EQ(beside, (std::set<std::string>{"cases", "out", "history.tsv"}));

  // Without recording, the history is read and left as it was.
  SuiteOptions options = this->options();
  options.record_history = false;
  EXPECT_EQ(validate_suite(options).history.size(), 3u);
  EXPECT_EQ(read_history(history()).size(), 3u);
}

TEST_F(ValidateSuite, ARatingDropOverTheThresholdIsReported) {
  write_neck("neck.json", "neck");
  const SuiteValidation before = validate_suite(options());
  EXPECT_TRUE(before.rating_drops.empty());
  // A model change: the neck's joints 20 % stiffer.
  write_neck("neck.json", "neck", 1.2);
  const SuiteValidation after = validate_suite(options());
  ASSERT_EQ(after.rating_drops.size(), 1u);
  const RatingDrop& drop = after.rating_drops[0];
  EXPECT_EQ(drop.case_name, "neck");
  EXPECT_EQ(drop.comparison, "head.pitch");
  EXPECT_NEAR(drop.previous, rating_of(before.cases[0]), history_precision);
  EXPECT_NEAR(drop.now, rating_of(after.cases[0]), history_precision);
  EXPECT_LT(drop.now, drop.previous - 0.1);
  // The same fall under a threshold above it is not a drop.
  SuiteOptions lenient = options();
  lenient.threshold = 0.9;
  EXPECT_TRUE(validate_suite(lenient).rating_drops.empty());
}

TEST_F(ValidateSuite, TrendsAreGroupedPerCaseAndComparison) {
  write_neck("a.json", "neck_a");
  write_neck("b.json", "neck_b", 1.2);
  const SuiteValidation first = validate_suite(options());
  write_neck("a.json", "neck_a", 1.1);
  const SuiteValidation second = validate_suite(options());
  ASSERT_EQ(second.trends.size(), 2u);
  ASSERT_TRUE(second.trends.count("neck_a/head.pitch"));
  ASSERT_TRUE(second.trends.count("neck_b/head.pitch"));
  const auto& a = second.trends.at("neck_a/head.pitch");
  const auto& b = second.trends.at("neck_b/head.pitch");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  // In chronological order, each point the rating of its run.
  EXPECT_NEAR(a[0].overall, rating_of(first.cases[0]), history_precision);
  EXPECT_NEAR(a[1].overall, rating_of(second.cases[0]), history_precision);
  EXPECT_NEAR(b[0].overall, rating_of(first.cases[1]), history_precision);
  EXPECT_NEAR(b[1].overall, rating_of(second.cases[1]), history_precision);
  EXPECT_GT(a[0].overall, a[1].overall);
  EXPECT_EQ(first.trends.at("neck_a/head.pitch").size(), 1u);
}

} // namespace
} // namespace cvs
