#include "pipeline/study/elementary_effects.hpp"

#include "pipeline/study/study_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace cvs {

ElementaryEffects elementary_effects(const std::vector<double>& outputs, int trajectories, int inputs, int levels,
                                     std::uint64_t seed, int bootstrap) {
  if (trajectories < 1 || inputs < 1 || outputs.size() != static_cast<std::size_t>(trajectories) * static_cast<std::size_t>(inputs + 1))
    throw std::invalid_argument("elementary effects need trajectories x (inputs + 1) outputs");
  if (levels < 2 || levels % 2 != 0) throw std::invalid_argument("elementary effects need an even number of levels");
  const double delta = levels / (2.0 * (levels - 1));
  const std::vector<std::vector<MorrisStep>> steps = morris_steps(trajectories, inputs, levels, seed);
  // effect[t][i]: trajectory t's effect of input i, NaN where a run failed.
  std::vector<std::vector<double>> effect(static_cast<std::size_t>(trajectories),
                                          std::vector<double>(static_cast<std::size_t>(inputs), std::numeric_limits<double>::quiet_NaN()));
  for (int t = 0; t < trajectories; ++t)
    for (int m = 0; m < inputs; ++m) {
      const std::size_t before = static_cast<std::size_t>(t) * static_cast<std::size_t>(inputs + 1) + static_cast<std::size_t>(m);
      const MorrisStep& step = steps[static_cast<std::size_t>(t)][static_cast<std::size_t>(m)];
      effect[static_cast<std::size_t>(t)][static_cast<std::size_t>(step.input)] = (outputs[before + 1] - outputs[before]) / (step.direction * delta);
    }
  ElementaryEffects result;
  std::mt19937_64 generator(seed ^ 0x9e3779b97f4a7c15ULL);
  for (int i = 0; i < inputs; ++i) {
    std::vector<double> used;
    for (int t = 0; t < trajectories; ++t)
      if (const double e = effect[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)]; std::isfinite(e)) used.push_back(e);
    if (used.empty()) throw std::invalid_argument("an input has no elementary effect: every run around its steps failed");
    double sum = 0.0, absolute = 0.0;
    for (const double e : used) {
      sum += e;
      absolute += std::fabs(e);
    }
    const double n = static_cast<double>(used.size());
    const double mean = sum / n;
    double squares = 0.0;
    for (const double e : used) squares += (e - mean) * (e - mean);
    // mu* over trajectories drawn with replacement.
    std::vector<double> replicates;
    for (int b = 0; b < bootstrap; ++b) {
      double total = 0.0;
      for (std::size_t k = 0; k < used.size(); ++k) total += std::fabs(used[generator() % used.size()]);
      replicates.push_back(total / n);
    }
    result.mean.push_back(mean);
    const double mean_absolute = absolute / n;
    result.mean_absolute.push_back(
        replicates.empty() ? SensitivityIndex{mean_absolute, mean_absolute, mean_absolute}
                           : SensitivityIndex{mean_absolute, percentile(replicates, 0.025), percentile(replicates, 0.975)});
    result.standard_deviation.push_back(used.size() > 1 ? std::sqrt(squares / (n - 1.0)) : std::numeric_limits<double>::quiet_NaN());
    result.effects_used.push_back(static_cast<int>(used.size()));
  }
  return result;
}

} // namespace cvs
