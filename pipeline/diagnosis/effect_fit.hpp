// Fitting one effect's parameters to measured curves: bounded nonlinear least squares on the
// normalised residuals of every compared channel, with NLopt (a coarse start sampling, then
// Powell's BOBYQA within the bounds), and the parameters' standard errors from the residual
// Jacobian at the optimum (Gauss-Newton covariance, inflated by the samples' correlation).
#pragma once

#include "core/effects/effect.hpp"
#include "core/results.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"

#include <string>
#include <vector>

namespace cvs {

// The model with `effects` enabled, simulated.
Results run_with_effects(const Model& base, const std::vector<EnabledEffect>& effects);

// Residuals r = w (simulated - measured) / scale / sqrt(n) of every channel, concatenated; the
// objective is their sum of squares. `curves` (optional) receives the simulated curves.
std::vector<double> channel_residuals(const std::vector<DiagnosisChannel>& channels, const Results& results,
                                      std::vector<Signal>* curves = nullptr);
double sum_of_squares(const std::vector<double>& residuals);

// Independent samples the residuals hold: each channel's count scaled by its bandwidth (the
// filter's corner 2.0775 CFC, else Nyquist) over Nyquist.
double effective_sample_count(const std::vector<DiagnosisChannel>& channels);

// One parameter of a fit: its value and standard error (SI), or not fitted.
struct FittedParameter {
  double value = 0.0;
  double uncertainty = 0.0; // one standard error, SI; 0 when not fitted
  bool fitted = false;
  bool at_bound = false;
};

struct EffectFit {
  std::vector<EnabledEffect> effects;       // fitted values
  std::vector<std::vector<FittedParameter>> parameters; // per effect, in descriptor order
  double objective = 0.0;                   // sum of squares at the optimum
  int evaluations = 0;
  std::string error;                        // when the runs failed
};

// Fits the parameters of `effects` (starting values in them; only descriptor-fitted parameters
// move) on top of `base`. `seeds` are extra starting points (full parameter sets per effect) the
// evidence suggests. Never throws for a failed run: the error is recorded.
EffectFit fit_effects(const Model& base, const std::vector<DiagnosisChannel>& channels,
                      const std::vector<EnabledEffect>& effects, const std::vector<std::vector<EnabledEffect>>& seeds,
                      int max_evaluations);

} // namespace cvs
