// Parameter studies end to end (pipeline/study/sweep, study_file, study_results_file) on a case
// whose scalar is analytic in its inputs: a free ball thrown along z under gravity, whose position
// at T = 0.5 s is z(T) = z0 + v0 T + g T^2 / 2. Linear in its inputs, so each input's first-order
// and total Sobol indices are equal, its share of the variance: c_i^2 Var(x_i) / sum, with c =
// (1, T, T^2 / 2) and uniform inputs of variance (high - low)^2 / 12.
#include "pipeline/study/study_results_file.hpp"
#include "pipeline/study/sweep.hpp"

#include "pipeline/json/case_error.hpp"
#include "tests/test_support/free_ball_case.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>

namespace cvs {
namespace {

constexpr double end_of_throw = 0.5;

std::string ball_case() { return test::free_ball_case("thrown_ball", 386.0886, end_of_throw).dump(1); }

class Sweep : public test::ScratchDirectoryTest {
 protected:
  std::filesystem::path write_study(const nlohmann::json& design, const nlohmann::json& inputs) {
    std::ofstream(directory_ / "ball.json") << ball_case();
    const nlohmann::json study = {{"name", "ball_study"},
                                  {"case", "ball.json"},
                                  {"inputs", inputs},
                                  {"design", design},
                                  {"outputs", {{{"scalar", "z_end"}}}}};
    std::ofstream(directory_ / "study.json") << study.dump(1);
    return directory_ / "study.json";
  }
  nlohmann::json three_inputs() const {
    return nlohmann::json::parse(R"([
      {"name": "z0", "pointer": "/initial_state/segments/BALL/position/2", "uniform": [-10, 10]},
      {"name": "v0", "pointer": "/initial_state/segments/BALL/velocity/2", "uniform": [-20, 20]},
      {"name": "g", "pointer": "/gravity/2", "uniform": [350, 420]}])");
  }
};

TEST_F(Sweep, ThrownBallRunsMatchTheClosedFormAndItsSobolIndicesTheVarianceSharesClosedForm) {
  const Study study = load_study(write_study({{"kind", "saltelli"}, {"samples", 256}, {"seed", 4}}, three_inputs()));
  const StudyResults results = run_study(study, 2);
  ASSERT_EQ(results.runs.size(), 256u * 5u);
  EXPECT_EQ(results.failed_runs, 0);
  const double t = end_of_throw;
  for (const StudyRun& run : results.runs) {
    const double exact = run.inputs[0] + run.inputs[1] * t + 0.5 * run.inputs[2] * t * t;
    ASSERT_NEAR(run.outputs[0], exact, 1e-6) << run.error;
  }
  const double shares[] = {400.0 / 12.0, t * t * 1600.0 / 12.0, std::pow(0.5 * t * t, 2) * 4900.0 / 12.0};
  const double variance = shares[0] + shares[1] + shares[2];
  ASSERT_EQ(results.indices.size(), 1u);
  ASSERT_TRUE(results.indices[0].has_value()) << results.index_errors[0];
  const SobolIndices& indices = *results.indices[0];
  for (int i = 0; i < 3; ++i) {
    const double exact = shares[i] / variance;
    EXPECT_LE(indices.first_order[i].low, exact) << study.inputs[i].name << " S = " << indices.first_order[i].value;
    EXPECT_GE(indices.first_order[i].high, exact) << study.inputs[i].name << " S = " << indices.first_order[i].value;
    EXPECT_LE(indices.total[i].low, exact) << study.inputs[i].name << " ST = " << indices.total[i].value;
    EXPECT_GE(indices.total[i].high, exact) << study.inputs[i].name << " ST = " << indices.total[i].value;
    EXPECT_NEAR(indices.first_order[i].value, exact, 0.08);
    EXPECT_NEAR(indices.total[i].value, exact, 0.08);
  }
}

TEST_F(Sweep, OneThreadAndTwoGiveTheSameTableAndTheFileReadsBackIdentical) {
  const Study study = load_study(write_study({{"kind", "latin_hypercube"}, {"samples", 12}, {"seed", 9}}, three_inputs()));
  const StudyResults one = run_study(study, 1), two = run_study(study, 2);
  ASSERT_EQ(one.runs.size(), 12u);
  for (std::size_t k = 0; k < one.runs.size(); ++k) {
    EXPECT_EQ(one.runs[k].inputs, two.runs[k].inputs);
    EXPECT_EQ(one.runs[k].outputs, two.runs[k].outputs) << "bit for bit";
  }
  write_study_results(directory_ / "ball_study.h5", two);
  const StudyResults read = read_study_results(directory_ / "ball_study.h5");
  EXPECT_EQ(read.study, "ball_study");
  EXPECT_EQ(read.input_names, (std::vector<std::string>{"z0", "v0", "g"}));
  EXPECT_EQ(read.output_labels, (std::vector<std::string>{"scalar:z_end"}));
  ASSERT_EQ(read.runs.size(), two.runs.size());
  for (std::size_t k = 0; k < read.runs.size(); ++k) {
    EXPECT_EQ(read.runs[k].inputs, two.runs[k].inputs);
    EXPECT_EQ(read.runs[k].outputs, two.runs[k].outputs);
    EXPECT_EQ(read.runs[k].error, "");
  }
}

TEST_F(Sweep, ARunWithABadValueKeepsItsErrorAndTheOthersRun) {
  // Weights from -2 to 10 lb: the runs below zero fail at the case's weight, the rest run.
  const Study study = load_study(write_study(
      {{"kind", "full_factorial"}, {"levels", 4}},
      nlohmann::json::parse(R"([{"name": "weight", "pointer": "/segments/0/weight", "levels": [-2, 2, 6, 10]}])")));
  const StudyResults results = run_study(study, 2);
  ASSERT_EQ(results.runs.size(), 4u);
  EXPECT_EQ(results.failed_runs, 1);
  EXPECT_NE(results.runs[0].error.find("ball.json: /segments/0/weight"), std::string::npos) << results.runs[0].error;
  EXPECT_TRUE(std::isnan(results.runs[0].outputs[0]));
  // The fall does not depend on the weight.
  const double fallen = 0.5 * 386.0886 * end_of_throw * end_of_throw;
  for (std::size_t k = 1; k < 4; ++k) EXPECT_NEAR(results.runs[k].outputs[0], fallen, 1e-6) << results.runs[k].error;
}

TEST_F(Sweep, AScalarTheStudyDefinesIsAddedToEveryRunsCase) {
  // The highest point of a ball thrown up at v0 from z0 = 0 (Z down: the smallest z) is -v0^2 / 2g.
  std::ofstream(directory_ / "ball.json") << ball_case();
  const nlohmann::json study = nlohmann::json::parse(R"({
    "name": "apex", "case": "ball.json",
    "inputs": [{"name": "v0", "pointer": "/initial_state/segments/BALL/velocity/2", "levels": [-40, -80, -120]}],
    "design": {"kind": "full_factorial"},
    "outputs": [{"scalar": "apex", "define": {"channel": "ball.z", "statistic": "min"}}]})");
  std::ofstream(directory_ / "apex.json") << study.dump(1);
  const StudyResults results = run_study(load_study(directory_ / "apex.json"), 1);
  ASSERT_EQ(results.runs.size(), 3u);
  for (const StudyRun& run : results.runs) {
    const double v0 = run.inputs[0];
    // Sampled every 0.01 s: within the fall of half a sample about the apex, g (0.005 s)^2 / 2.
    EXPECT_NEAR(run.outputs[0], -v0 * v0 / (2.0 * 386.0886), 0.5 * 386.0886 * 0.005 * 0.005 + 1e-9) << run.error;
  }
}

TEST_F(Sweep, APartialFileBeforeAnyRunHoldsAWholeTableOfNaNAndARunOfTheWrongSizeIsRefused) {
  // Found by AddressSanitizer: a partial file written before a run's outputs existed read past them.
  const Study study = load_study(write_study({{"kind", "latin_hypercube"}, {"samples", 6}}, three_inputs()));
  std::string case_text;
  StudyResults results = prepare_study(study, case_text);
  write_study_results(directory_ / "partial.h5", results);
  const StudyResults read = read_study_results(directory_ / "partial.h5");
  ASSERT_EQ(read.runs.size(), 6u);
  for (const StudyRun& run : read.runs) {
    EXPECT_FALSE(run.completed);
    ASSERT_EQ(run.outputs.size(), 1u);
    EXPECT_TRUE(std::isnan(run.outputs[0]));
  }
  results.runs[2].outputs.clear();
  EXPECT_THROW(write_study_results(directory_ / "partial.h5", results), std::invalid_argument);
}

TEST_F(Sweep, ThrownBallsMorrisEffectsAreEachInputsSlopeTimesItsRangeClosedForm) {
  // z(T) is linear: every effect is c_i (high - low): 20 in for z0, T 40 for v0, T^2 / 2 70 for g.
  const Study study = load_study(write_study({{"kind", "morris"}, {"samples", 10}, {"seed", 2}}, three_inputs()));
  EXPECT_EQ(study.design.levels, 4) << "Morris's default grid";
  const StudyResults results = run_study(study, 2);
  ASSERT_EQ(results.runs.size(), 10u * 4u);
  ASSERT_EQ(results.effects.size(), 1u);
  ASSERT_TRUE(results.effects[0].has_value()) << results.index_errors[0];
  EXPECT_TRUE(results.indices.empty());
  const double t = end_of_throw;
  const double exact[] = {20.0, t * 40.0, 0.5 * t * t * 70.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(results.effects[0]->mean[i], exact[i], 1e-5) << study.inputs[i].name;
    EXPECT_NEAR(results.effects[0]->mean_absolute[i].value, exact[i], 1e-5) << study.inputs[i].name;
    EXPECT_NEAR(results.effects[0]->standard_deviation[i], 0.0, 1e-5) << study.inputs[i].name;
  }
  write_study_results(directory_ / "morris.h5", results);
  EXPECT_EQ(read_study_results(directory_ / "morris.h5").runs.size(), results.runs.size());
}

TEST_F(Sweep, ASobolSequenceStudyRunsItsPointsAndASaltelliOneTakesThemForAAndB) {
  const Study sequence = load_study(write_study({{"kind", "sobol_sequence"}, {"samples", 16}, {"seed", 3}}, three_inputs()));
  const StudyResults points = run_study(sequence, 2);
  ASSERT_EQ(points.runs.size(), 16u);
  // 16 points: each input's range in 16 strata, one run in each.
  std::set<int> strata;
  for (const StudyRun& run : points.runs) strata.insert(static_cast<int>((run.inputs[0] + 10.0) / 20.0 * 16.0));
  EXPECT_EQ(strata.size(), 16u);
  const Study saltelli =
      load_study(write_study({{"kind", "saltelli"}, {"samples", 256}, {"seed", 4}, {"points", "sobol_sequence"}}, three_inputs()));
  EXPECT_EQ(saltelli.design.points, StudyDesign::Points::sobol_sequence);
  const StudyResults results = run_study(saltelli, 2);
  ASSERT_EQ(results.runs.size(), 256u * 5u);
  ASSERT_TRUE(results.indices[0].has_value()) << results.index_errors[0];
  const double t = end_of_throw;
  const double shares[] = {400.0 / 12.0, t * t * 1600.0 / 12.0, std::pow(0.5 * t * t, 2) * 4900.0 / 12.0};
  const double variance = shares[0] + shares[1] + shares[2];
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(results.indices[0]->first_order[i].value, shares[i] / variance, 0.05) << saltelli.inputs[i].name;
    EXPECT_NEAR(results.indices[0]->total[i].value, shares[i] / variance, 0.05) << saltelli.inputs[i].name;
  }
}

TEST_F(Sweep, BadStudiesAndPointersAreNamedWithTheirFileAndJsonPointer) {
  auto error_of = [&](const nlohmann::json& design, const nlohmann::json& inputs) {
    try {
      run_study(load_study(write_study(design, inputs)), 1);
    } catch (const CaseError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const nlohmann::json lhs = {{"kind", "latin_hypercube"}, {"samples", 4}};
  EXPECT_NE(error_of(lhs, nlohmann::json::parse(R"([{"name": "a", "pointer": "/gravity/2", "uniform": [5, 1]}])"))
                .find("study.json: /inputs/0/uniform: expected low < high"),
            std::string::npos);
  EXPECT_NE(error_of({{"kind", "halton"}, {"samples", 4}}, three_inputs()).find("study.json: /design/kind: expected"),
            std::string::npos);
  EXPECT_NE(error_of({{"kind", "latin_hypercube"}, {"samples", 4}, {"points", "sobol_sequence"}}, three_inputs())
                .find("study.json: /design/points: only a Saltelli design takes points"),
            std::string::npos);
  EXPECT_NE(error_of({{"kind", "saltelli"}, {"samples", 4}, {"points", "halton"}}, three_inputs()).find("study.json: /design/points: expected"),
            std::string::npos);
  EXPECT_NE(error_of({{"kind", "morris"}, {"samples", 4}, {"levels", 5}}, three_inputs())
                .find("study.json: /design/levels: a Morris design needs an even number of levels"),
            std::string::npos);
  EXPECT_NE(error_of(lhs, nlohmann::json::parse(R"([{"name": "a", "pointer": "/segments/0", "uniform": [1, 5]}])"))
                .find("study.json: /inputs/0/pointer: /segments/0 addresses object in"),
            std::string::npos);
  EXPECT_NE(error_of(lhs, nlohmann::json::parse(R"([{"name": "a", "pointer": "gravity", "uniform": [1, 5]}])"))
                .find("study.json: /inputs/0/pointer: not a JSON pointer"),
            std::string::npos);
}

} // namespace
} // namespace cvs
