// The samples of a parameter study: where in its inputs' ranges each run goes. Designs (seeded,
// and the same numbers on every platform: std::mt19937_64 turned into doubles by its top 53 bits):
//   full_factorial   every combination of each input's levels (a uniform input: `levels` points
//                    from its low to its high end; a normal one: its quantiles at (j + 1/2)/levels)
//   latin_hypercube  `samples` points, each input's range cut into `samples` strata of equal
//                    probability with one point in each (McKay, Beckman & Conover 1979)
//   saltelli         the radial design of Saltelli et al. (2010) for Sobol indices: two Latin
//                    hypercubes A and B of `samples` rows, then for each input i the matrix A_B^i
//                    (A with column i from B): samples x (inputs + 2) runs, in the order A, B,
//                    A_B^1 .. A_B^k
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
  enum class Kind { full_factorial, latin_hypercube, saltelli } kind = Kind::latin_hypercube;
  int samples = 0;   // latin_hypercube: points; saltelli: rows of A and B
  int levels = 3;    // full_factorial: levels of each uniform or normal input
  std::uint64_t seed = 1;
};

// An input's value at probability u in (0, 1).
double input_value(const StudyInput& input, double u);

// The standard normal quantile Phi^-1(u), u in (0, 1).
double normal_quantile(double u);

// Latin hypercube probabilities: `count` rows of `dimensions` values in (0, 1), each column with
// exactly one value in each [j / count, (j + 1) / count).
std::vector<std::vector<double>> latin_hypercube(int count, int dimensions, std::uint64_t seed);

// The design's runs, each a value per input (in the case's units), in the order above. Throws
// std::invalid_argument for no inputs, fewer than 2 samples or levels, or over 1,000,000 runs.
std::vector<std::vector<double>> design_runs(const std::vector<StudyInput>& inputs, const StudyDesign& design);

} // namespace cvs
