// The study designs (pipeline/study/study_design) against their definitions: Latin hypercube
// strata, the factorial's combinations, the Saltelli layout, Sobol's sequence (Joe & Kuo's
// published first points, its nets), Morris's trajectories, and the normal quantile against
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

// The bits of a probability as sobol_points makes it, (bits >> 11 + 1/2) 2^-53, but the lowest few
// (the half is rounded off where the bits fill the double's 53, and a carry runs up the XOR).
std::uint64_t top_bits(double u) { return static_cast<std::uint64_t>(std::floor(u * 0x1.0p53)); }

TEST(StudyDesign, SobolPointsAreJoeKuosSequenceUnderADigitalShift) {
  // Joe & Kuo's (2008) first points in three dimensions, from point 1 (point 0 is the origin).
  const double published[][3] = {{0.5, 0.5, 0.5}, {0.75, 0.25, 0.25}, {0.25, 0.75, 0.75}, {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125}};
  for (const std::uint64_t seed : {1u, 7u}) {
    const auto points = sobol_points(6, 3, seed);
    for (int j = 1; j < 6; ++j)
      for (int d = 0; d < 3; ++d) {
        // XOR with point 0 (the shift itself) takes the shift off.
        const double unshifted = static_cast<double>(top_bits(points[j][d]) ^ top_bits(points[0][d])) * 0x1.0p-53;
        EXPECT_NEAR(unshifted, published[j - 1][d], 1e-12) << "seed " << seed << " point " << j << " dimension " << d;
      }
  }
  EXPECT_NE(sobol_points(4, 2, 1)[0], sobol_points(4, 2, 2)[0]) << "another seed, another shift";
  EXPECT_EQ(sobol_points(4, 2, 5), sobol_points(4, 2, 5));
  EXPECT_THROW(sobol_points(4, 3668, 1), std::invalid_argument);
}

TEST(StudyDesign, SobolPointsFromTheStartAreNetsOneInEachElementaryBox) {
  // 2^8 points: every input's range in 256 strata with one point in each, and the first two
  // dimensions a (0, 8, 2)-net: every box of 2^-a by 2^-b with a + b = 8 holds one point.
  const int count = 256;
  const auto points = sobol_points(count, 5, 3);
  for (int d = 0; d < 5; ++d) {
    std::set<int> strata;
    for (const auto& point : points) {
      EXPECT_GT(point[d], 0.0);
      EXPECT_LT(point[d], 1.0);
      strata.insert(static_cast<int>(point[d] * count));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(count)) << "dimension " << d;
  }
  for (int a = 0; a <= 8; ++a) {
    std::set<std::pair<int, int>> boxes;
    for (const auto& point : points) boxes.insert({static_cast<int>(std::ldexp(point[0], a)), static_cast<int>(std::ldexp(point[1], 8 - a))});
    EXPECT_EQ(boxes.size(), static_cast<std::size_t>(count)) << "boxes of 2^-" << a << " by 2^-" << 8 - a;
  }
}

TEST(StudyDesign, MorrisTrajectoriesMoveEachInputOnceByDeltaOnTheGrid) {
  StudyDesign design;
  design.kind = StudyDesign::Kind::morris;
  design.samples = 30;
  design.levels = 6;
  design.seed = 4;
  const std::vector<StudyInput> inputs{uniform_input("x", 0.0, 1.0), uniform_input("y", 10.0, 20.0), uniform_input("z", -1.0, 1.0)};
  const auto runs = design_runs(inputs, design);
  ASSERT_EQ(runs.size(), 30u * 4u);
  const auto steps = morris_steps(30, 3, 6, 4);
  const double delta = 6.0 / (2.0 * 5.0);
  std::set<int> directions;
  for (int t = 0; t < 30; ++t) {
    std::set<int> moved;
    for (int m = 0; m < 3; ++m) {
      const auto& before = runs[t * 4 + m];
      const auto& after = runs[t * 4 + m + 1];
      const MorrisStep& step = steps[t][m];
      moved.insert(step.input);
      directions.insert(step.direction);
      for (int i = 0; i < 3; ++i) {
        const double range = inputs[i].high - inputs[i].low;
        if (i == step.input) EXPECT_NEAR(after[i] - before[i], step.direction * delta * range, 1e-12 * range);
        else EXPECT_EQ(after[i], before[i]);
        // On the grid j / 5 of the range, inside it.
        const double grid = (after[i] - inputs[i].low) / range * 5.0;
        EXPECT_NEAR(grid, std::round(grid), 1e-9);
        EXPECT_GE(after[i], inputs[i].low - 1e-12);
        EXPECT_LE(after[i], inputs[i].high + 1e-12);
      }
    }
    EXPECT_EQ(moved.size(), 3u) << "trajectory " << t << " moves every input once";
  }
  EXPECT_EQ(directions, (std::set<int>{-1, 1}));
  design.levels = 5;
  EXPECT_THROW(design_runs(inputs, design), std::invalid_argument) << "odd levels";
}

} // namespace
} // namespace cvs
