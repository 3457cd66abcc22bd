// The samples of a parameter study: where in its inputs' ranges each run goes. Designs (seeded,
// and the same numbers on every platform: std::mt19937_64 turned into doubles by its top 53 bits):
//   full_factorial   every combination of each input's levels (a uniform input: `levels` points
//                    from its low to its high end; a normal one: its quantiles at (j + 1/2)/levels)
//   latin_hypercube  `samples` points, each input's range cut into `samples` strata of equal
//                    probability with one point in each (McKay, Beckman & Conover 1979)
//   sobol_sequence   the first `samples` points of Sobol's low-discrepancy sequence (Joe & Kuo
//                    2008 direction numbers, Boost.Random's sobol engine), point 0 included, with a
//                    random digital shift from the seed (each coordinate's bits XOR a seeded word):
//                    every run of 2^m points from the start stays a (t, m, s)-net, each input's
//                    range cut into 2^m equal strata with one point in each
//   saltelli         the radial design of Saltelli et al. (2010) for Sobol indices: two matrices
//                    A and B of `samples` rows (the halves of one Latin hypercube, or of one Sobol
//                    sequence in 2k dimensions, `points`), then for each input i the matrix A_B^i
//                    (A with column i from B): samples x (inputs + 2) runs, in the order A, B,
//                    A_B^1 .. A_B^k
//   morris           Morris's (1991) one-at-a-time trajectories for elementary effects: `samples`
//                    trajectories of inputs + 1 runs on a grid of `levels` (even) probabilities
//                    j / (levels - 1); each starts at a random grid point and moves every input once,
//                    in a random order, by delta = levels / (2 (levels - 1)) up or down
// A normal input maps a probability u to mean + sd * Phi^-1(u) (Acklam's rational approximation,
// relative error below 1.2e-9); a discrete one ("levels") takes the level floor(u * count).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cvs {

struct StudyInput {
  std::string name;
  std::string pointer;           // JSON pointer into the case file
  enum class Distribution { uniform, normal, levels } distribution = Distribution::uniform;
  double low = 0.0, high = 1.0;  // uniform
  double mean = 0.0, sd = 1.0;   // normal
  std::vector<double> levels;    // levels
};

struct StudyDesign {
  enum class Kind { full_factorial, latin_hypercube, sobol_sequence, saltelli, morris } kind = Kind::latin_hypercube;
  int samples = 0;   // latin_hypercube, sobol_sequence: points; saltelli: rows of A and B; morris: trajectories
  int levels = 3;    // full_factorial: levels of each uniform or normal input; morris: grid levels (default 4)
  enum class Points { latin_hypercube, sobol_sequence } points = Points::latin_hypercube; // saltelli's A and B
  std::uint64_t seed = 1;
};

// An input's value at probability u in (0, 1).
double input_value(const StudyInput& input, double u);

// The standard normal quantile Phi^-1(u), u in (0, 1).
double normal_quantile(double u);

// Latin hypercube probabilities: `count` rows of `dimensions` values in (0, 1), each column with
// exactly one value in each [j / count, (j + 1) / count).
std::vector<std::vector<double>> latin_hypercube(int count, int dimensions, std::uint64_t seed);

// Sobol sequence probabilities: the first `count` points in `dimensions` (at most 3667), digitally
// shifted by words drawn from `seed`; each coordinate in (0, 1).
std::vector<std::vector<double>> sobol_points(int count, int dimensions, std::uint64_t seed);

// A Morris trajectory's grid probabilities: j / (levels - 1) for grid index j. A normal input
// takes its quantile at (j + 1/2) / levels instead (its ends are infinite), a discrete one its
// level nearest to j (count - 1) / (levels - 1).
double morris_value(const StudyInput& input, int grid_index, int levels);

// A Morris design's trajectory t, step m (1..inputs): which input moved and by how much, +1 or -1
// (in units of delta), as design_runs made it; the same seed gives the same trajectories.
struct MorrisStep {
  int input = 0;
  int direction = 1;
};
std::vector<std::vector<MorrisStep>> morris_steps(int trajectories, int inputs, int levels, std::uint64_t seed);

// The design's runs, each a value per input (in the case's units), in the order above. Throws
// std::invalid_argument for no inputs, fewer than 2 samples or levels, or over 1,000,000 runs.
std::vector<std::vector<double>> design_runs(const std::vector<StudyInput>& inputs, const StudyDesign& design);

} // namespace cvs
