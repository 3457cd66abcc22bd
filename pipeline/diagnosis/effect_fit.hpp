// Fitting the parameters of effects or parameter corrections (pipeline/diagnosis/parameter_corrections)
// to measured curves: bounded nonlinear least squares on the normalised residuals of every
// compared channel by Levenberg-Marquardt with forward-difference Jacobians of whole runs (a
// coarse start sampling only where the residual may have several minima: frequencies, time
// offsets, runs that do not resolve the noise), Powell's BOBYQA (NLopt) where a parameter has no smooth sensitivity, and the
// parameters' standard errors from the Jacobian at the optimum (Gauss-Newton covariance).
#pragma once

#include "core/effects/effect.hpp"
#include "core/results.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"

#include <string>
#include <vector>

namespace cvs {

// The model with `effects` (effects or parameter corrections) applied, simulated. When they only
// add sensor terms (a sensor effect) or shift the record in time, and `base_run` is the run of
// `base`, that run is reused: the sensor terms act on its rigid-body accelerometer records
// (core/outputs.hpp apply_sensor_terms), so no integration is repeated.
Results run_with_effects(const Model& base, const std::vector<EnabledEffect>& effects, const Results* base_run = nullptr);

// Whether run_with_effects of `effects` and `fixed` on `base` reuses the base run (no integration).
bool reuses_base_run(const Model& base, const std::vector<EnabledEffect>& effects, const std::vector<EnabledEffect>& fixed = {});

// Residuals r = w (simulated - measured) / scale / sqrt(n) of every channel, concatenated; the
// objective is their sum of squares. `curves` (optional) receives the simulated curves.
std::vector<double> channel_residuals(const std::vector<DiagnosisChannel>& channels, const Results& results,
                                      std::vector<Signal>* curves = nullptr);
// The same residuals from simulated curves already on the measured samples (one per channel, as
// channel_residuals gives them).
std::vector<double> curve_residuals(const std::vector<DiagnosisChannel>& channels, const std::vector<Signal>& curves);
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

// Two fitted parameters whose estimates are strongly correlated (|rho| > 0.9): the data fix a
// combination of them, not each.
struct CorrelatedParameters {
  std::size_t effect_a = 0, parameter_a = 0, effect_b = 0, parameter_b = 0;
  double correlation = 0.0;
};

struct EffectFit {
  std::vector<EnabledEffect> effects;       // fitted values
  std::vector<std::vector<FittedParameter>> parameters; // per effect, in descriptor order
  std::vector<CorrelatedParameters> correlated;
  double objective = 0.0;                   // sum of squares at the optimum
  std::vector<Signal> curves;               // the simulated curves at the optimum, per channel (as channel_residuals gives them)
  std::string method;                       // levenberg_marquardt, bobyqa (no smooth sensitivity), none
  int evaluations = 0;
  // Stopped by FitSettings::max_iterations before converging; the standard errors are then from
  // the last Jacobian, not one at the optimum. optimistic_objective: the least objective a full fit
  // may plausibly reach, the best found less twice the first iteration's fall (its Gauss-Newton
  // prediction or what it gained, the larger).
  bool truncated = false;
  double optimistic_objective = 0.0;
  std::string error;                        // when the runs failed
};

// Where the Levenberg-Marquardt Jacobian comes from where the runs integrate: forward differences
// of whole runs (one more run per parameter), or the integrator's forward sensitivities (CVODES,
// pipeline/diagnosis/sensitivity_jacobian: one run with a sensitivity per parameter). Both cost
// about one run per parameter (a sensitivity's difference-quotient right-hand side is one more
// right-hand side); the differences reuse the point's own run, the sensitivities integrate it
// again, so differences are the default. Runs that reuse the base run, and models the
// sensitivities do not cover (core/forward_sensitivities: sensitivities_not_covered), are always differenced.
enum class JacobianSource { run_differences, integrator_sensitivities };

// How a fit starts and what it may use.
struct FitSettings {
  int max_evaluations = 90;          // runs, at most (a little more to close a Jacobian)
  const Results* base_run = nullptr; // the run of `base`: sensor effects and record offsets reuse it
  std::vector<EnabledEffect> fixed{}; // adjustments applied to every run unchanged, not fitted
  bool refine = false;               // the given values are near the optimum (a joint refit): no coarse start
  // The runs do not resolve the data's noise (pipeline/diagnosis/numerical_spread): the residual is
  // rugged and may have several minima, so the fit starts from a coarse sampling, as for a frequency.
  bool rugged = false;
  int threads = 1;                   // the runs of a Jacobian in parallel
  JacobianSource jacobian = JacobianSource::run_differences;
  // The residuals and curves at the starting values when they are known without a run (both or neither).
  const std::vector<double>* start_residuals = nullptr;
  const std::vector<Signal>* start_curves = nullptr;
  int max_iterations = 0; // Levenberg-Marquardt iterations (Jacobians) at most; 0: until converged
};

// Fits the parameters of `effects` (starting values in them; only descriptor-fitted parameters
// move) on top of `base`. `seeds` are extra starting points (full parameter sets per effect) the
// evidence suggests. Never throws for a failed run: the error is recorded.
EffectFit fit_effects(const Model& base, const std::vector<DiagnosisChannel>& channels,
                      const std::vector<EnabledEffect>& effects, const std::vector<std::vector<EnabledEffect>>& seeds,
                      const FitSettings& settings = {});

} // namespace cvs
