// Morris screening from the runs of a Morris design (pipeline/study/study_design): along each
// trajectory, one input moves at each step, and its elementary effect is
//   EE = (y_after - y_before) / (direction * delta)
// the output's change per unit of the input's probability range (delta = levels / (2 (levels - 1))),
// so a linear output c x over a uniform input's range [a, b] has EE = c (b - a) exactly. Per input:
//   mu       the mean effect (its sign: whether the output rises with the input)
//   mu_star  the mean of |EE| (Campolongo, Cariboni & Saltelli 2007): how much the input matters,
//            with a 95 % percentile bootstrap interval over the trajectories (seeded)
//   sigma    the effects' standard deviation: large against mu_star where the input acts
//            nonlinearly or through interactions with the others (Morris 1991)
// A step whose run before or after failed (NaN) is left out.
#pragma once

#include "pipeline/study/sobol_indices.hpp"

#include <cstdint>
#include <vector>

namespace cvs {

struct ElementaryEffects {
  std::vector<double> mean;                    // mu, per input
  std::vector<SensitivityIndex> mean_absolute; // mu*, per input, with its bootstrap interval
  std::vector<double> standard_deviation;      // sigma, per input (NaN with fewer than 2 effects)
  std::vector<int> effects_used;               // per input: the trajectories whose step counted
};

// `outputs` holds the output of every run of the design in its order (trajectories x (inputs + 1)).
// Throws std::invalid_argument when the sizes do not match, the levels are not even, or an input
// has no effect left.
ElementaryEffects elementary_effects(const std::vector<double>& outputs, int trajectories, int inputs, int levels,
                                     std::uint64_t seed, int bootstrap = 200);

} // namespace cvs
