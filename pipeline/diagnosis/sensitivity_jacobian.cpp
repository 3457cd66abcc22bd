#include "pipeline/diagnosis/sensitivity_jacobian.hpp"

#include "core/forward_sensitivities.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/diagnosis/parameter_corrections.hpp"
#include "pipeline/parallel_for.hpp"

#include <stdexcept>
#include <string>

namespace cvs {

ResidualJacobian sensitivity_jacobian(const Model& base, const std::vector<DiagnosisChannel>& channels,
                                      const std::function<std::vector<EnabledEffect>(const std::vector<double>&)>& adjustments_at,
                                      const std::vector<double>& point, int threads) {
  const std::size_t n = point.size();
  Model nominal = base;
  const double nominal_offset = apply_adjustments(nominal, adjustments_at(point));
  // Coordinate i goes to run i mod runs: each run integrates its own share of the sensitivities.
  const std::size_t runs = std::max<std::size_t>(1, std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, threads))));
  std::vector<std::vector<Model>> perturbed(runs);
  std::vector<std::vector<double>> steps(runs), offsets(runs);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> moved = point;
    const double step = point[i] + sensitivity_step <= 1.0 ? sensitivity_step : -sensitivity_step;
    moved[i] += step;
    Model model = base;
    offsets[i % runs].push_back(apply_adjustments(model, adjustments_at(moved)));
    perturbed[i % runs].push_back(std::move(model));
    steps[i % runs].push_back(step);
  }
  ResidualJacobian result;
  std::vector<SensitivityRun> done(runs);
  std::vector<std::string> errors(runs);
  parallel_for(runs, static_cast<int>(runs), [&](std::size_t run) {
    try {
      done[run] = simulate_with_sensitivities(nominal, perturbed[run], steps[run]);
    } catch (const std::exception& error) {
      errors[run] = error.what();
    }
  });
  for (const std::string& error : errors)
    if (!error.empty()) throw std::runtime_error(error);
  delay_channels(done[0].nominal, nominal_offset);
  result.residuals = channel_residuals(channels, done[0].nominal);
  result.jacobian.resize(static_cast<Eigen::Index>(result.residuals.size()), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t run = i % runs, slot = i / runs;
    Results& moved = done[run].perturbed[slot];
    delay_channels(moved, offsets[run][slot]);
    const std::vector<double> shifted = channel_residuals(channels, moved);
    if (shifted.size() != result.residuals.size()) throw std::runtime_error("the residuals changed size");
    for (std::size_t k = 0; k < shifted.size(); ++k)
      result.jacobian(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) =
          (shifted[k] - result.residuals[k]) / steps[run][slot];
  }
  return result;
}

} // namespace cvs
