#include "pipeline/study/study_design.hpp"

#include <boost/random/sobol.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace cvs {

namespace {

// A double in (0, 1) from the generator's top 53 bits, the same on every platform.
double open_unit(std::mt19937_64& generator) { return (static_cast<double>(generator() >> 11) + 0.5) * 0x1.0p-53; }

constexpr long largest_run_count = 1000000;
// Of Boost.Random's Joe-Kuo table.
constexpr int largest_sobol_dimension = static_cast<int>(boost::random::default_sobol_table::max_dimension);

// A Morris trajectory as grid indices per run (inputs + 1 runs), and its steps.
struct MorrisTrajectory {
  std::vector<std::vector<int>> grid;
  std::vector<MorrisStep> steps;
};

std::vector<MorrisTrajectory> morris_trajectories(int trajectories, int inputs, int levels, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  const int jump = levels / 2; // delta in grid steps
  std::vector<MorrisTrajectory> all(static_cast<std::size_t>(trajectories));
  for (MorrisTrajectory& trajectory : all) {
    // A base point whose every coordinate can move by delta, each input's direction, and the order.
    std::vector<int> point(static_cast<std::size_t>(inputs)), direction(static_cast<std::size_t>(inputs)), order(static_cast<std::size_t>(inputs));
    for (int i = 0; i < inputs; ++i) {
      const int base = static_cast<int>(generator() % static_cast<std::uint64_t>(levels - jump));
      direction[static_cast<std::size_t>(i)] = (generator() >> 63) != 0 ? 1 : -1;
      point[static_cast<std::size_t>(i)] = direction[static_cast<std::size_t>(i)] > 0 ? base : base + jump;
    }
    std::iota(order.begin(), order.end(), 0);
    for (int j = inputs - 1; j > 0; --j) std::swap(order[static_cast<std::size_t>(j)], order[generator() % static_cast<std::uint64_t>(j + 1)]);
    trajectory.grid.push_back(point);
    for (const int i : order) {
      point[static_cast<std::size_t>(i)] += direction[static_cast<std::size_t>(i)] * jump;
      trajectory.grid.push_back(point);
      trajectory.steps.push_back({i, direction[static_cast<std::size_t>(i)]});
    }
  }
  return all;
}

} // namespace

std::vector<std::vector<double>> sobol_points(int count, int dimensions, std::uint64_t seed) {
  if (dimensions < 1 || dimensions > largest_sobol_dimension) throw std::invalid_argument("a Sobol sequence takes 1 to 3667 dimensions");
  std::mt19937_64 generator(seed);
  std::vector<std::uint64_t> shift(static_cast<std::size_t>(dimensions));
  for (auto& word : shift) word = generator();
  boost::random::sobol sequence(static_cast<std::size_t>(dimensions));
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(count), std::vector<double>(static_cast<std::size_t>(dimensions)));
  for (int j = 0; j < count; ++j)
    for (int d = 0; d < dimensions; ++d) {
      // Boost's engine starts at point 1; point 0 is the origin.
      const std::uint64_t bits = (j == 0 ? 0 : sequence()) ^ shift[static_cast<std::size_t>(d)];
      rows[static_cast<std::size_t>(j)][static_cast<std::size_t>(d)] = (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
    }
  return rows;
}

double morris_value(const StudyInput& input, int grid_index, int levels) {
  switch (input.distribution) {
    case StudyInput::Distribution::uniform: return input.low + (input.high - input.low) * grid_index / (levels - 1);
    case StudyInput::Distribution::normal: return input_value(input, (grid_index + 0.5) / levels);
    case StudyInput::Distribution::levels: {
      const auto last = static_cast<long>(input.levels.size()) - 1;
      return input.levels[static_cast<std::size_t>(std::lround(static_cast<double>(grid_index) * last / (levels - 1)))];
    }
  }
  return 0.0;
}

std::vector<std::vector<MorrisStep>> morris_steps(int trajectories, int inputs, int levels, std::uint64_t seed) {
  std::vector<std::vector<MorrisStep>> steps;
  for (const MorrisTrajectory& trajectory : morris_trajectories(trajectories, inputs, levels, seed)) steps.push_back(trajectory.steps);
  return steps;
}

double normal_quantile(double u) {
  if (!(u > 0.0 && u < 1.0)) throw std::invalid_argument("normal_quantile: u must lie in (0, 1)");
  // Acklam's coefficients: a rational function in the centre, another in q = sqrt(-2 ln u) in the tails.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double lower = 0.02425;
  if (u < lower || u > 1.0 - lower) {
    const double q = std::sqrt(-2.0 * std::log(u < lower ? u : 1.0 - u));
    const double x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
                     ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    return u < lower ? x : -x;
  }
  const double q = u - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

double input_value(const StudyInput& input, double u) {
  switch (input.distribution) {
    case StudyInput::Distribution::uniform: return input.low + u * (input.high - input.low);
    case StudyInput::Distribution::normal: return input.mean + input.sd * normal_quantile(u);
    case StudyInput::Distribution::levels: {
      const auto count = static_cast<long>(input.levels.size());
      return input.levels[static_cast<std::size_t>(std::clamp(static_cast<long>(std::floor(u * count)), 0L, count - 1))];
    }
  }
  return 0.0;
}

std::vector<std::vector<double>> latin_hypercube(int count, int dimensions, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(count), std::vector<double>(static_cast<std::size_t>(dimensions)));
  std::vector<int> strata(static_cast<std::size_t>(count));
  for (int d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    // Fisher-Yates with the generator's own draws (std::shuffle's are the library's).
    for (int j = count - 1; j > 0; --j) std::swap(strata[static_cast<std::size_t>(j)], strata[generator() % static_cast<std::uint64_t>(j + 1)]);
    for (int j = 0; j < count; ++j) rows[static_cast<std::size_t>(j)][static_cast<std::size_t>(d)] = (strata[static_cast<std::size_t>(j)] + open_unit(generator)) / count;
  }
  return rows;
}

std::vector<std::vector<double>> design_runs(const std::vector<StudyInput>& inputs, const StudyDesign& design) {
  if (inputs.empty()) throw std::invalid_argument("a study needs at least one input");
  const int k = static_cast<int>(inputs.size());
  std::vector<std::vector<double>> runs;
  auto values_at = [&](const std::vector<double>& probabilities) {
    std::vector<double> values(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) values[i] = input_value(inputs[i], probabilities[i]);
    return values;
  };
  switch (design.kind) {
    case StudyDesign::Kind::full_factorial: {
      if (design.levels < 2) throw std::invalid_argument("a full factorial design needs 2 levels or more");
      std::vector<std::vector<double>> axis(inputs.size());
      long total = 1;
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        const StudyInput& input = inputs[i];
        if (input.distribution == StudyInput::Distribution::levels) axis[i] = input.levels;
        for (int j = 0; input.distribution != StudyInput::Distribution::levels && j < design.levels; ++j)
          axis[i].push_back(input.distribution == StudyInput::Distribution::uniform
                                ? input.low + (input.high - input.low) * j / (design.levels - 1)
                                : input_value(input, (j + 0.5) / design.levels));
        total *= static_cast<long>(axis[i].size());
        if (total > largest_run_count) throw std::invalid_argument("the full factorial design has over 1,000,000 runs");
      }
      // The last input varies fastest.
      for (long n = 0; n < total; ++n) {
        std::vector<double> values(inputs.size());
        long rest = n;
        for (std::size_t i = inputs.size(); i-- > 0;) {
          values[i] = axis[i][static_cast<std::size_t>(rest % static_cast<long>(axis[i].size()))];
          rest /= static_cast<long>(axis[i].size());
        }
        runs.push_back(std::move(values));
      }
      return runs;
    }
    case StudyDesign::Kind::latin_hypercube: {
      if (design.samples < 2) throw std::invalid_argument("a Latin hypercube needs 2 samples or more");
      if (design.samples > largest_run_count) throw std::invalid_argument("the design has over 1,000,000 runs");
      for (const auto& row : latin_hypercube(design.samples, k, design.seed)) runs.push_back(values_at(row));
      return runs;
    }
    case StudyDesign::Kind::sobol_sequence: {
      if (design.samples < 2) throw std::invalid_argument("a Sobol sequence needs 2 samples or more");
      if (design.samples > largest_run_count) throw std::invalid_argument("the design has over 1,000,000 runs");
      if (k > largest_sobol_dimension) throw std::invalid_argument("a Sobol sequence takes at most 3667 inputs");
      for (const auto& row : sobol_points(design.samples, k, design.seed)) runs.push_back(values_at(row));
      return runs;
    }
    case StudyDesign::Kind::morris: {
      if (design.samples < 2) throw std::invalid_argument("a Morris design needs 2 trajectories or more");
      if (design.levels < 2 || design.levels % 2 != 0) throw std::invalid_argument("a Morris design needs an even number of levels");
      if (static_cast<long>(design.samples) * (k + 1) > largest_run_count) throw std::invalid_argument("the design has over 1,000,000 runs");
      for (const MorrisTrajectory& trajectory : morris_trajectories(design.samples, k, design.levels, design.seed))
        for (const auto& grid : trajectory.grid) {
          std::vector<double> values(inputs.size());
          for (std::size_t i = 0; i < inputs.size(); ++i) values[i] = morris_value(inputs[i], grid[i], design.levels);
          runs.push_back(std::move(values));
        }
      return runs;
    }
    case StudyDesign::Kind::saltelli: {
      if (design.samples < 2) throw std::invalid_argument("a Saltelli design needs 2 samples or more");
      if (static_cast<long>(design.samples) * (k + 2) > largest_run_count) throw std::invalid_argument("the design has over 1,000,000 runs");
      if (design.points == StudyDesign::Points::sobol_sequence && 2 * k > largest_sobol_dimension)
        throw std::invalid_argument("a Saltelli design on a Sobol sequence takes at most 1833 inputs");
      // A and B: the two halves of one Latin hypercube, or of one Sobol sequence, in 2k dimensions.
      const auto both = design.points == StudyDesign::Points::sobol_sequence ? sobol_points(design.samples, 2 * k, design.seed)
                                                                             : latin_hypercube(design.samples, 2 * k, design.seed);
      std::vector<std::vector<double>> a, b;
      for (const auto& row : both) {
        a.emplace_back(row.begin(), row.begin() + k);
        b.emplace_back(row.begin() + k, row.end());
      }
      for (const auto& row : a) runs.push_back(values_at(row));
      for (const auto& row : b) runs.push_back(values_at(row));
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < design.samples; ++j) {
          std::vector<double> mixed = a[static_cast<std::size_t>(j)];
          mixed[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
          runs.push_back(values_at(mixed));
        }
      return runs;
    }
  }
  return runs;
}

} // namespace cvs
