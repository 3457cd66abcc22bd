// Variance-based sensitivity (Sobol indices) of one output from the runs of a Saltelli design
// (pipeline/study/study_design): with f_A, f_B and f_ABi the output on the rows of A, B and A_B^i,
//   V    = the variance of f_A and f_B together
//   S_i  = mean((f_B - m) (f_ABi - f_A)) / V    first order (Saltelli et al. 2010, their Table 2, b,
//                                               centred on m, the mean of f_A and f_B: the same
//                                               expectation, but an output far from zero no
//                                               longer swamps its variance)
//   ST_i = mean((f_A - f_ABi)^2) / 2 / V        total (Jansen 1999; Saltelli et al. 2010, f)
// S_i is the share of the output's variance that input i causes alone; ST_i adds its
// interactions (ST_i - S_i) with the others; an input with ST_i near 0 can be fixed anywhere in
// its range. Each index carries a 95 % percentile bootstrap interval (the design's rows resampled
// with replacement, seeded). Rows where a run failed (NaN) are left out of every estimate.
#pragma once

#include <cstdint>
#include <vector>

namespace cvs {

struct SensitivityIndex {
  double value = 0.0;
  double low = 0.0, high = 0.0; // 95 % bootstrap interval
};

struct SobolIndices {
  std::vector<SensitivityIndex> first_order; // per input
  std::vector<SensitivityIndex> total;       // per input
  double variance = 0.0;
  int rows_used = 0;                         // rows of the design without a failed run
};

// The p-quantile (0 <= p <= 1) of non-empty `values`, interpolated linearly between order
// statistics: the bootstrap intervals' ends.
double percentile(std::vector<double> values, double p);

// `outputs` holds the output of every run of the design in its order (samples x (inputs + 2)).
// Throws std::invalid_argument when the sizes do not match or fewer than 2 rows are complete.
SobolIndices sobol_indices(const std::vector<double>& outputs, int samples, int inputs, int bootstrap = 200,
                           std::uint64_t seed = 1);

} // namespace cvs
