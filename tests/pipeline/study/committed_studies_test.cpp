// The committed studies (cases/studies/) run whole, and their indices say what the model's
// semantics fix in advance: the honeycomb's R and G shape only its unloading (CVS's R/G rule,
// core/force_deflection_history), so they cannot move what happens while it loads (the crush
// depth, the chest's peak at the deepest crush), and the rebound is theirs.
#include "pipeline/study/sweep.hpp"

#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace cvs {
namespace {

TEST(CommittedStudies, HoneycombUnloadingParametersMoveTheReboundOnlyAndFrictionTheLoading) {
  const Study study = load_study(test::source_directory / "cases/studies/torso_honeycomb_sensitivity.json");
  const StudyResults results = run_study(study, 2);
  EXPECT_EQ(results.failed_runs, 0);
  ASSERT_EQ(results.output_labels, (std::vector<std::string>{"scalar:honeycomb.largest_deflection", "scalar:rebound_pitch",
                                                              "scalar:chest_peak"}));
  ASSERT_EQ(results.indices.size(), 3u);
  for (std::size_t o = 0; o < 3; ++o) ASSERT_TRUE(results.indices[o].has_value()) << results.index_errors[o];
  const auto& crush = *results.indices[0];
  const auto& rebound = *results.indices[1];
  const auto& chest = *results.indices[2];
  // Inputs: R, G, friction. While it loads, R and G do nothing: total indices zero to rounding.
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(crush.total[i].value, 1e-9) << study.inputs[i].name;
    EXPECT_LT(chest.total[i].value, 1e-9) << study.inputs[i].name;
  }
  EXPECT_GT(crush.total[2].low, 0.5) << "friction sets the crush";
  // The rebound: G's share above R's and friction's, each interval apart.
  EXPECT_GT(rebound.first_order[1].low, rebound.first_order[0].high);
  EXPECT_GT(rebound.first_order[1].low, rebound.first_order[2].high);
  EXPECT_GT(rebound.total[0].low, 0.0) << "R acts on the rebound too";
}

TEST(CommittedStudies, EveryCommittedStudyLoadsAndItsDesignAndPointersHold) {
  // Too long to run here (the sleds' studies take about a minute each): their design, and every
  // input's pointer into the case's text, are checked.
  std::size_t studies = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_directory / "cases/studies")) {
    if (entry.path().extension() != ".json") continue;
    ++studies;
    const Study study = load_study(entry.path());
    std::string case_text;
    StudyResults prepared;
    ASSERT_NO_THROW(prepared = prepare_study(study, case_text)) << entry.path();
    ASSERT_FALSE(prepared.runs.empty()) << entry.path();
    EXPECT_NO_THROW(case_variant(study, case_text, prepared.runs.front().inputs)) << entry.path();
  }
  EXPECT_GE(studies, 3u);
  const Study screening = load_study(test::source_directory / "cases/studies/belted_sled_screening.json");
  EXPECT_EQ(screening.design.kind, StudyDesign::Kind::morris);
  EXPECT_EQ(design_runs(screening.inputs, screening.design).size(), 8u * 7u);
}

} // namespace
} // namespace cvs
