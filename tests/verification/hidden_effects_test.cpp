// The loop the user asked for, on data with hidden effects (measured/synthetic/): compare, see
// where the model fails, learn which effect is missing, add it, watch the error fall. For every
// committed dataset the planted effect (read here from its truth recipe, which the diagnosis never
// opens) must rank first, its fitted parameters within 10 % of the truth, and the model with it
// must reach the noise floor; on the noise-only control nothing may be claimed; a planted wrong
// model value is found as a parameter, not an effect; physics outside both leaves the fix empty.
#include "pipeline/validation/correlation_history.hpp"
#include "pipeline/diagnosis/diagnose.hpp"
#include "pipeline/diagnosis/diagnosis_json.hpp"
#include "pipeline/diagnosis/numerical_spread.hpp"
#include "pipeline/diagnosis/synthesize.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;

nlohmann::json truth_of(const std::string& dataset) {
  return test::read_json(test::source_directory / "measured/synthetic/truths" / (dataset + ".json"));
}

struct HiddenEffectCase {
  std::string dataset;
  int depth;
  // At half its tolerances the model with the fix moves by less than a tenth of the noise's
  // residual (no caution); the belted sled's does not, and the diagnosis says so.
  bool runs_resolve_the_fix = true;
};

std::string name_of(const testing::TestParamInfo<HiddenEffectCase>& info) { return info.param.dataset; }

class HiddenEffects : public testing::TestWithParam<HiddenEffectCase> {};

TEST_P(HiddenEffects, PlantedEffectsRankFirstInOrderWithinTenPercentAndReachTheNoiseFloor) {
  const HiddenEffectCase& test = GetParam();
  const nlohmann::json truth = truth_of(test.dataset);
  DiagnosisOptions options;
  options.depth = test.depth;
  // The belted sled's whole 1 s runs on both cores: its two sets are the suite's longest tests.
  if (!test.runs_resolve_the_fix) options.threads = 2;
  const Diagnosis diagnosis = diagnose(test::committed_case_file("hidden_effects/" + test.dataset), options);
  const nlohmann::json& planted = truth["effects"];
  ASSERT_GE(diagnosis.searches.size(), planted.size());
  // Each search's best candidate is the next planted effect, the larger first.
  for (std::size_t k = 0; k < planted.size(); ++k) {
    const CandidateDiagnosis& best = diagnosis.searches[k].candidates.front();
    EXPECT_EQ(best.effect, planted[k]["type"].get<std::string>()) << "search " << k + 1;
    EXPECT_EQ(best.on, planted[k]["on"].get<std::string>()) << "search " << k + 1;
    EXPECT_TRUE(best.claimed) << diagnosis.searches[k].reason;
  }
  // The fix holds the planted effects with every planted parameter within 10 %.
  EXPECT_EQ(diagnosis.verdict, "explained") << diagnosis.reason;
  const nlohmann::json& fix = diagnosis.fix["effects"];
  ASSERT_EQ(fix.size(), planted.size()) << diagnosis.fix.dump();
  for (const auto& effect : planted) {
    const auto found = std::find_if(fix.begin(), fix.end(), [&](const nlohmann::json& entry) {
      return entry["type"] == effect["type"] && entry["on"] == effect["on"];
    });
    ASSERT_NE(found, fix.end()) << effect.dump();
    for (const auto& [key, value] : effect.items()) {
      if (key == "type" || key == "on") continue;
      const double expected = value.get<double>();
      EXPECT_NEAR((*found)[key].get<double>(), expected, 0.10 * std::abs(expected)) << effect["type"] << " " << key;
    }
  }
  // With them the rating reaches the noise floor, and the residual the noise's.
  EXPECT_GE(diagnosis.rating_after, diagnosis.noise_floor - diagnosis.noise_floor_tolerance);
  EXPECT_GT(diagnosis.rating_after, diagnosis.rating_before);
  EXPECT_LE(diagnosis.objective_after, 2.0 * diagnosis.noise_objective);
  // The case's runs resolve the fits: at half its tolerances the model moves by less than a tenth
  // of the noise's residual; where they do not, the diagnosis cautions.
  if (test.runs_resolve_the_fix) {
    EXPECT_TRUE(diagnosis.numerical_caution.empty()) << diagnosis.numerical_caution;
  } else {
    EXPECT_GT(diagnosis.numerical_spread, numerical_spread_caution_fraction * diagnosis.noise_objective);
    EXPECT_FALSE(diagnosis.numerical_caution.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Datasets, HiddenEffects,
                         testing::Values(HiddenEffectCase{"torso_rubber_spine_wall_friction", 1},
                                         HiddenEffectCase{"head_neck_pendulum_mode", 1},
                                         HiddenEffectCase{"pin_spine_chest_pitch", 1},
                                         HiddenEffectCase{"neck_torsion_fixture_1_viscoelastic", 1},
                                         HiddenEffectCase{"neck_torsion_fixture_2_viscoelastic", 1},
                                         HiddenEffectCase{"neck_torsion_fixture_3_viscoelastic", 1},
                                         HiddenEffectCase{"torso_rubber_spine_friction_and_mode", 2},
                                         HiddenEffectCase{"airbag_config1_031psi_stretch", 1},
                                         HiddenEffectCase{"airbag_config2_031psi_stretch", 1},
                                         HiddenEffectCase{"airbag_config2_057psi_creep", 1},
                                         HiddenEffectCase{"airbag_sled_liner_voids", 1},
                                         HiddenEffectCase{"airbag_sled_voids_and_droop", 2}),
                         name_of);

// The belted sled. Its runs resolve the model as given (the control below) but not every fit:
// where the latch plate slides up the pelvis, at about 50 ms (42 ms with a softer chest), no
// equilibrium of the tie is near, and a fitted chest or limiter moves the curves there by up to
// 90 times the noise's residual at half the tolerances. The first fits of the chest set stop in a minimum of that making (833 lb/in,
// ratio 0.30, 78 times the noise's residual); the diagnosis sees the spread at its best fit and
// fits the leading candidates again from coarse starts (pipeline/diagnosis/diagnose). Each set
// takes whole 1 s runs: about 4 and 6 minutes on one core.
INSTANTIATE_TEST_SUITE_P(BeltedSled, HiddenEffects,
                         testing::Values(HiddenEffectCase{"belted_sled_chest_compliance", 1, false},
                                         HiddenEffectCase{"belted_sled_limiter_and_slip", 2, false}),
                         name_of);

// A noise-only control, and the case's runs resolve its noise: at half its tolerances the model
// moves by less than a tenth of the noise's residual (the pendulum, the air-bag sled and, its
// belts balanced to 1e-6, the belted sled).
class HiddenEffectsControl : public testing::TestWithParam<std::string> {};

TEST_P(HiddenEffectsControl, NoiseOnlyDataHaveNothingMissingAndNothingIsFitted) {
  const std::string& dataset = GetParam();
  ASSERT_TRUE(truth_of(dataset)["effects"].empty());
  DiagnosisOptions options;
  options.depth = 2;
  const Diagnosis diagnosis = diagnose(test::committed_case_file("hidden_effects/" + dataset), options);
  EXPECT_EQ(diagnosis.verdict, "nothing_missing") << diagnosis.reason;
  EXPECT_TRUE(diagnosis.found.empty());
  EXPECT_TRUE(diagnosis.fix["effects"].empty());
  EXPECT_TRUE(diagnosis.leads.empty());
  ASSERT_EQ(diagnosis.searches.size(), 1u);
  EXPECT_TRUE(diagnosis.searches[0].candidates.empty()) << "nothing to explain: no candidate is fitted";
  // The residual is the noise's: the model is at the floor.
  EXPECT_LE(diagnosis.objective_before, 2.0 * diagnosis.noise_objective);
  EXPECT_LT(diagnosis.numerical_spread, numerical_spread_caution_fraction * diagnosis.noise_objective);
  EXPECT_TRUE(diagnosis.numerical_caution.empty()) << diagnosis.numerical_caution;
}

INSTANTIATE_TEST_SUITE_P(Datasets, HiddenEffectsControl,
                         testing::Values("torso_rubber_spine_noise_only", "belted_sled_noise_only", "airbag_sled_noise_only"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

// The commonest error of a real model is a wrong value, not a missing mechanism. On committed data
// made from a model with one value off (truth key "parameters"), the verdict is "parameter": the
// correction ranks first, its value within 10 % of the truth, no effect is offered, and with it
// the model reaches the noise floor.
class HiddenParameters : public testing::TestWithParam<std::string> {};

TEST_P(HiddenParameters, TheWrongValueIsFoundAsAParameterWithinTenPercentAndNoEffectIsOffered) {
  const nlohmann::json truth = truth_of(GetParam());
  ASSERT_EQ(truth["parameters"].size(), 1u);
  const nlohmann::json& planted = truth["parameters"][0];
  const std::string type = planted["correction"].get<std::string>();
  DiagnosisOptions options;
  options.depth = 2;
  const Diagnosis diagnosis = diagnose(test::committed_case_file("hidden_effects/" + GetParam()), options);
  EXPECT_EQ(diagnosis.verdict, "parameter") << diagnosis.reason;
  ASSERT_FALSE(diagnosis.searches.empty());
  const CandidateDiagnosis& best = diagnosis.searches[0].candidates.front();
  EXPECT_EQ(best.effect, type);
  EXPECT_EQ(best.on, planted["on"].get<std::string>());
  EXPECT_TRUE(best.correction);
  EXPECT_TRUE(diagnosis.fix["effects"].empty()) << diagnosis.fix.dump();
  ASSERT_EQ(diagnosis.fix["parameters"].size(), 1u) << diagnosis.fix.dump();
  const nlohmann::json& fixed = diagnosis.fix["parameters"][0];
  EXPECT_EQ(fixed["correction"], type);
  for (const auto& [key, value] : planted.items()) {
    if (key == "correction" || key == "on") continue;
    const double expected = value.get<double>();
    EXPECT_NEAR(fixed[key].get<double>(), expected, 0.10 * std::abs(expected)) << key;
    EXPECT_LT(fixed["uncertainty"].get<double>(), 0.05 * std::abs(expected)) << "a value it cannot pin down is no fix";
  }
  EXPECT_TRUE(fixed["corrected"].is_object() && !fixed["corrected"].empty()) << fixed.dump();
  EXPECT_GE(diagnosis.rating_after, diagnosis.noise_floor - diagnosis.noise_floor_tolerance);
  EXPECT_LE(diagnosis.objective_after, 2.0 * diagnosis.noise_objective);
  EXPECT_TRUE(diagnosis.leads.empty());
}

INSTANTIATE_TEST_SUITE_P(Datasets, HiddenParameters,
                         testing::Values("head_neck_pendulum_heavy_head", "torso_rubber_spine_stiff_honeycomb",
                                         "pin_spine_trigger_delay", "neck_torsion_fixture_2_soft_neck"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

// Physics outside the library and outside the parameters: data made in the test from the
// committed case with the head accelerometer mounted 2 in forward and 1.5 in up of the head's CG
// (it then reads the head's angular acceleration and centripetal terms too). Nothing reaches the
// noise floor: the verdict is unexplained and the fix is empty.
class HiddenModelError : public test::ScratchDirectoryTest {};

TEST_F(HiddenModelError, AnAccelerometerMovedOnTheHeadIsUnexplainedWithAnEmptyFix) {
  const fs::path model_file = test::source_directory / "cases/models/head_neck_pendulum.json";
  nlohmann::json variant = test::committed_case_copy("hidden_effects/head_neck_pendulum_mode");
  variant["include"] = {model_file.string()};
  variant["segments"] = {{{"name", "HEAD"}, {"points", {{{"name", "accelerometer"}, {"position", {2.0, 0.0, -1.5}}}}}}};
  nlohmann::json truth = truth_of("head_neck_pendulum_mode");
  truth.erase("effects");
  synthesize(write_json("moved_accelerometer.json", variant), write_json("truth.json", truth), directory_ / "data");

  DiagnosisOptions options;
  options.depth = 2;
  options.measured = directory_ / "data";
  const Diagnosis diagnosis = diagnose(test::committed_case_file("hidden_effects/head_neck_pendulum_mode"), options);
  EXPECT_EQ(diagnosis.verdict, "unexplained") << diagnosis.reason;
  EXPECT_TRUE(diagnosis.found.empty());
  EXPECT_TRUE(diagnosis.fix["effects"].empty()) << diagnosis.fix.dump();
  EXPECT_FALSE(diagnosis.fix.contains("parameters")) << diagnosis.fix.dump();
  EXPECT_LT(diagnosis.searches.back().candidates.front().rating_after, diagnosis.noise_floor - diagnosis.noise_floor_tolerance);
  EXPECT_TRUE(to_json(diagnosis)["fix"]["effects"].empty());
}

// Identifiability: two identical pendulums swinging side by side, measured only through their
// total kinetic energy, with the first launched 10 % faster. Launching the second 10 % faster gives
// the same curve: the data cannot tell the two corrections apart, and the diagnosis says so
// instead of picking one (the reason, the search's alternatives and the fix's).
TEST_F(HiddenModelError, TwoCorrectionsTheDataCannotTellApartAreBothGiven) {
  nlohmann::json pendulums = test::committed_case_copy("verification/compound_pendulum");
  pendulums["name"] = "twin_pendulums";
  nlohmann::json second = pendulums["segments"][0];
  second["name"] = "PEND_B";
  pendulums["segments"].push_back(second);
  nlohmann::json pivot = pendulums["joints"][0];
  pivot["name"] = "PT_B";
  pivot["child"] = "PEND_B";
  pendulums["joints"].push_back(pivot);
  pendulums["initial_state"]["joints"] = {{"PT", {{"angle", -30}, {"rate", 40}}}, {"PT_B", {{"angle", -30}, {"rate", 40}}}};
  pendulums["solver"]["end_time"] = 0.5;
  pendulums["solver"]["output_interval"] = 0.001;
  pendulums["outputs"] = {{{"name", "energy"}, {"kind", "energy"}, {"components", {"kinetic"}}, {"unit", "J"}}};
  const fs::path case_file = write_json("twin_pendulums.json", pendulums);
  const nlohmann::json truth = {
      {"parameters", {{{"correction", "initial_velocity_scale"}, {"on", "PT"}, {"factor", 1.1}}}},
      {"sensor", {{"sampling_rate_hz", 1000}, {"seed", 5}, {"channels", {{"energy.kinetic", {{"noise", 0.5}}}}}}}};
  synthesize(case_file, write_json("truth.json", truth), directory_ / "data");

  DiagnosisOptions options;
  options.measured = directory_ / "data";
  const Diagnosis diagnosis = diagnose(case_file, options);
  EXPECT_EQ(diagnosis.verdict, "parameter") << diagnosis.reason;
  ASSERT_FALSE(diagnosis.searches.empty());
  const DiagnosisSearch& search = diagnosis.searches.front();
  ASSERT_FALSE(search.candidates.empty());
  const CandidateDiagnosis& best = search.candidates.front();
  EXPECT_EQ(best.effect, "initial_velocity_scale");
  const std::string other = best.on == "PT" ? "PT_B" : "PT";
  EXPECT_NE(std::find(search.alternatives.begin(), search.alternatives.end(), "initial_velocity_scale " + other),
            search.alternatives.end())
      << diagnosis.reason;
  EXPECT_NE(diagnosis.reason.find("cannot tell them apart"), std::string::npos) << diagnosis.reason;
  ASSERT_TRUE(diagnosis.fix.contains("alternatives")) << diagnosis.fix.dump();
  bool listed = false;
  for (const nlohmann::json& alternative : diagnosis.fix["alternatives"])
    listed = listed || (alternative["correction"] == "initial_velocity_scale" && alternative["on"] == other &&
                        std::abs(alternative["factor"].get<double>() - 1.1) < 0.01);
  EXPECT_TRUE(listed) << diagnosis.fix.dump();
  EXPECT_NEAR(diagnosis.fix["parameters"][0]["factor"].get<double>(), 1.1, 0.01);
}

// Pasting the fix into the case and validating again records the rise in the history.
struct LoopCase {
  std::string dataset;
  std::string effects; // the history's effects column once the fix is in
};

std::string loop_name(const testing::TestParamInfo<LoopCase>& info) { return info.param.dataset; }

class HiddenEffectsLoop : public test::ScratchDirectoryTest, public testing::WithParamInterface<LoopCase> {};

TEST_P(HiddenEffectsLoop, EnablingTheFixRaisesEveryRatingInTheHistory) {
  const LoopCase& loop = GetParam();
  const fs::path& directory = directory_;
  // The copy finds the shared model and the measured data by absolute paths.
  nlohmann::json text = test::committed_case_with_absolute_paths("hidden_effects/" + loop.dataset);
  const fs::path case_file = directory / "hidden.json";
  const fs::path history_file = directory / "history.tsv";
  auto validate = [&](const std::string& created) {
    std::ofstream(case_file) << text.dump(2);
    const CaseValidation validation = validate_case(case_file, directory / "hidden.h5");
    EXPECT_TRUE(validation.succeeded) << validation.error;
    append_history(history_file, history_rows(validation, created));
  };
  validate("2026-01-01T00:00:00Z");
  std::ofstream(case_file) << text.dump(2);
  const Diagnosis diagnosis = diagnose(case_file, {});
  ASSERT_EQ(diagnosis.verdict, "explained") << diagnosis.reason;
  text["effects"] = diagnosis.fix["effects"];
  validate("2026-01-02T00:00:00Z");

  const std::vector<HistoryRow> rows = read_history(history_file);
  ASSERT_EQ(rows.size(), 2 * text["comparisons"].size());
  const std::size_t half = rows.size() / 2;
  double before = 0.0, after = 0.0;
  for (std::size_t k = 0; k < half; ++k) {
    EXPECT_EQ(rows[k].comparison, rows[half + k].comparison);
    EXPECT_EQ(rows[k].effects, "");
    EXPECT_EQ(rows[half + k].effects, loop.effects);
    EXPECT_GE(rows[half + k].overall, rows[k].overall - 1e-3) << rows[k].comparison;
    before += rows[k].overall;
    after += rows[half + k].overall;
  }
  EXPECT_GT(after / half, before / half + 0.1);
}

// Screening stops a candidate after one Levenberg-Marquardt iteration when even twice its first
// gain leaves it far behind the best. Fitted to convergence (--no-screening), every screened
// candidate must indeed stay behind: neither the best nor an alternative is lost.
TEST(HiddenEffectsScreening, ScreenedCandidatesStayFarBehindWhenFittedToConvergence) {
  const fs::path case_file = test::committed_case_file("hidden_effects/head_neck_pendulum_mode");
  DiagnosisOptions screened_options;
  DiagnosisOptions full_options;
  full_options.screening = false;
  const Diagnosis screened = diagnose(case_file, screened_options);
  const Diagnosis full = diagnose(case_file, full_options);
  EXPECT_EQ(screened.verdict, full.verdict);
  EXPECT_EQ(screened.fix.dump(), full.fix.dump());
  ASSERT_EQ(screened.searches.size(), full.searches.size());
  const DiagnosisSearch& with = screened.searches.front();
  const DiagnosisSearch& without = full.searches.front();
  EXPECT_EQ(with.alternatives, without.alternatives);
  const CandidateDiagnosis& best = without.candidates.front();
  int screened_count = 0, evaluations_with = 0, evaluations_without = 0;
  for (const CandidateDiagnosis& candidate : without.candidates) {
    evaluations_without += candidate.evaluations;
    EXPECT_FALSE(candidate.screened);
  }
  for (const CandidateDiagnosis& candidate : with.candidates) {
    evaluations_with += candidate.evaluations;
    if (!candidate.screened) continue;
    ++screened_count;
    const auto converged = std::find_if(without.candidates.begin(), without.candidates.end(), [&](const CandidateDiagnosis& other) {
      return other.effect == candidate.effect && other.on == candidate.on;
    });
    ASSERT_NE(converged, without.candidates.end()) << candidate.effect << " on " << candidate.on;
    EXPECT_GT(converged->information_criterion, best.information_criterion + 6.0) << candidate.effect << " on " << candidate.on;
    // The screening fit is the first iteration of the full one: its criterion bounds the converged one.
    EXPECT_GE(candidate.information_criterion, converged->information_criterion - 1e-6 * std::abs(converged->information_criterion))
        << candidate.effect << " on " << candidate.on;
  }
  EXPECT_GT(screened_count, 0);
  EXPECT_LT(evaluations_with, evaluations_without);
  RecordProperty("screened", screened_count);
  RecordProperty("evaluations", std::to_string(evaluations_with) + " instead of " + std::to_string(evaluations_without));
}

INSTANTIATE_TEST_SUITE_P(Datasets, HiddenEffectsLoop,
                         testing::Values(LoopCase{"torso_rubber_spine_wall_friction", "contact_wall_friction@honeycomb"},
                                         LoopCase{"airbag_config1_031psi_stretch", "bag_fabric_stretch@bag"}),
                         loop_name);

} // namespace
} // namespace cvs
