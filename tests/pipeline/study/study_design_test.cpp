// The study designs (pipeline/study/study_design) against their definitions: Latin hypercube
// strata, the factorial's combinations, the Saltelli layout, and the normal quantile against
// tabulated values.
#include "pipeline/study/study_design.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace cvs {
namespace {

StudyInput uniform_input(const std::string& name, double low, double high) {
  StudyInput input;
  input.name = name;
  input.low = low;
  input.high = high;
  return input;
}

TEST(StudyDesign, NormalQuantileMatchesTabulatedValues) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-8);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167814, 1e-8);
  EXPECT_NEAR(normal_quantile(1e-6), -4.753424308822899, 1e-7);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, 1e-8);
  EXPECT_THROW(normal_quantile(0.0), std::invalid_argument);
}

TEST(StudyDesign, LatinHypercubePutsOnePointInEachStratumOfEveryInput) {
  const int count = 50;
  const auto rows = latin_hypercube(count, 4, 7);
  ASSERT_EQ(rows.size(), 50u);
  for (int d = 0; d < 4; ++d) {
    std::set<int> strata;
    for (const auto& row : rows) {
      ASSERT_GT(row[d], 0.0);
      ASSERT_LT(row[d], 1.0);
      strata.insert(static_cast<int>(std::floor(row[d] * count)));
    }
    EXPECT_EQ(strata.size(), 50u) << "input " << d;
  }
  EXPECT_EQ(latin_hypercube(count, 4, 7), rows) << "seeded: the same points";
  EXPECT_NE(latin_hypercube(count, 4, 8), rows);
}

TEST(StudyDesign, FullFactorialTakesEveryCombinationOfTheLevels) {
  StudyInput discrete;
  discrete.name = "friction";
  discrete.distribution = StudyInput::Distribution::levels;
  discrete.levels = {0.1, 0.5};
  StudyDesign design;
  design.kind = StudyDesign::Kind::full_factorial;
  design.levels = 3;
  const auto runs = design_runs({uniform_input("force", 100.0, 200.0), discrete}, design);
  ASSERT_EQ(runs.size(), 6u);
  const std::vector<std::vector<double>> expected{{100, 0.1}, {100, 0.5}, {150, 0.1}, {150, 0.5}, {200, 0.1}, {200, 0.5}};
  EXPECT_EQ(runs, expected);
}

TEST(StudyDesign, SaltelliRunsAreABThenAWithEachColumnFromB) {
  StudyDesign design;
  design.kind = StudyDesign::Kind::saltelli;
  design.samples = 16;
  const std::vector<StudyInput> inputs{uniform_input("x", 0.0, 1.0), uniform_input("y", 10.0, 20.0), uniform_input("z", -1.0, 1.0)};
  const auto runs = design_runs(inputs, design);
  ASSERT_EQ(runs.size(), 16u * 5u);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 16; ++j) {
      const auto& mixed = runs[(2 + i) * 16 + j];
      for (int c = 0; c < 3; ++c) EXPECT_EQ(mixed[c], c == i ? runs[16 + j][c] : runs[j][c]) << i << " " << j << " " << c;
    }
  for (const auto& run : runs) {
    EXPECT_GE(run[1], 10.0);
    EXPECT_LE(run[1], 20.0);
  }
  design.samples = 1;
  EXPECT_THROW(design_runs(inputs, design), std::invalid_argument);
}

} // namespace
} // namespace cvs
