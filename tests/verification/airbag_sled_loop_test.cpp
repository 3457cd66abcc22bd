// The report's loop on its own failure (Section 5.2): the air-bag sled's HIC against the 1109
// measured is rated and recorded in the history; the diagnosis of data made with the effects the
// report names (liner voids, the bag drooping over the dash panel's edge) gives a fix; with the
// fix in the case the HIC's error falls, and the history records the fall under the fix's effects.
#include "pipeline/diagnosis/diagnose.hpp"
#include "pipeline/validation/correlation_history.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;

class AirbagSledLoop : public test::ScratchDirectoryTest {};

TEST_F(AirbagSledLoop, DiagnosedLinerVoidsAndDroopLowerTheHeadInjuryCriterionsErrorInTheHistory) {
  DiagnosisOptions options;
  options.depth = 2;
  const Diagnosis diagnosis = diagnose(test::committed_case_file("hidden_effects/airbag_sled_voids_and_droop"), options);
  ASSERT_EQ(diagnosis.verdict, "explained") << diagnosis.reason;
  nlohmann::json text = test::committed_case_with_absolute_paths("airbag_sled/run_preinflated_bag");
  const fs::path case_file = directory_ / "airbag_sled.json";
  const fs::path history_file = directory_ / "history.tsv";
  auto validate = [&](const std::string& created) {
    std::ofstream(case_file) << text.dump(2);
    const CaseValidation validation = validate_case(case_file, directory_ / "airbag_sled.h5");
    EXPECT_TRUE(validation.succeeded) << validation.error;
    append_history(history_file, history_rows(validation, created));
  };
  validate("2026-01-01T00:00:00Z");
  text["effects"] = diagnosis.fix["effects"];
  validate("2026-01-02T00:00:00Z");

  const std::vector<HistoryRow> rows = read_history(history_file);
  std::vector<HistoryRow> hic;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(hic), [](const HistoryRow& row) { return row.comparison == "scalar:head.hic"; });
  ASSERT_EQ(hic.size(), 2u);
  EXPECT_EQ(hic[0].effects, "");
  EXPECT_NE(hic[1].effects.find("bag_liner_voids@bag"), std::string::npos) << hic[1].effects;
  EXPECT_NE(hic[1].effects.find("panel_edge_droop@bag.panel_dash"), std::string::npos) << hic[1].effects;
  RecordProperty("hic_error_before", std::to_string(hic[0].peak_error));
  RecordProperty("hic_error_after", std::to_string(hic[1].peak_error));
  // The HIC is still above the 1109 measured, but nearer it.
  EXPECT_GT(hic[1].peak_error, 0.0);
  EXPECT_LT(hic[1].peak_error, hic[0].peak_error - 0.2);
  EXPECT_GT(hic[1].overall, hic[0].overall + 0.2);
}

} // namespace
} // namespace cvs
