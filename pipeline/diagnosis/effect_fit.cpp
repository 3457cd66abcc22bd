#include "pipeline/diagnosis/effect_fit.hpp"

#include "core/forward_sensitivities.hpp"
#include "core/outputs.hpp"
#include "core/simulate.hpp"
#include "pipeline/diagnosis/parameter_corrections.hpp"
#include "pipeline/diagnosis/sensitivity_jacobian.hpp"
#include "pipeline/parallel_for.hpp"

#include <Eigen/Dense>
#include <nlopt.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cvs {

namespace {

// A fitted coordinate: which effect and parameter, mapped onto [0, 1] (log where flagged).
struct Coordinate {
  std::size_t effect = 0, parameter = 0;
  double lower = 0.0, upper = 1.0;
  bool logarithmic = false;
  double to_value(double z) const {
    z = std::clamp(z, 0.0, 1.0);
    return logarithmic ? lower * std::pow(upper / lower, z) : lower + z * (upper - lower);
  }
  // d value / d z at z (the chain rule from unit coordinates to SI).
  double value_per_unit(double z) const {
    return logarithmic ? to_value(z) * std::log(upper / lower) : upper - lower;
  }
  double to_unit(double value) const {
    value = std::clamp(value, lower, upper);
    return logarithmic ? std::log(value / lower) / std::log(upper / lower) : (value - lower) / (upper - lower);
  }
};

struct Problem {
  const Model* base = nullptr;
  const std::vector<DiagnosisChannel>* channels = nullptr;
  const Results* base_run = nullptr;
  std::vector<EnabledEffect> fixed; // applied to every run, not fitted
  std::vector<EnabledEffect> effects;
  std::vector<Coordinate> coordinates;
  std::atomic<int> evaluations{0};
  int threads = 1; // the runs of a Jacobian in parallel
  bool integrator_sensitivities = false; // Jacobians from CVODES (else forward differences of runs)
  int max_iterations = 0;        // Levenberg-Marquardt iterations at most (0: no limit)
  bool truncated = false;        // an iteration limit stopped it
  double first_objective = -1.0; // the objective where the first Jacobian was taken (< 0: none yet)
  double first_predicted_fall = 0.0; // its Gauss-Newton predicted fall
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_z;
  std::vector<double> best_residuals;
  std::vector<Signal> best_curves; // the simulated curves at best_z
  std::vector<std::pair<double, std::vector<double>>> starts; // objective and point of each start tried
  std::string last_error;

  std::vector<EnabledEffect> at(const std::vector<double>& z) const {
    std::vector<EnabledEffect> set = effects;
    for (std::size_t i = 0; i < coordinates.size(); ++i)
      set[coordinates[i].effect].parameters[coordinates[i].parameter] = coordinates[i].to_value(z[i]);
    return set;
  }
  // The residuals at z; `curves` (optional) receives the simulated curves.
  std::vector<double> residuals(const std::vector<double>& z, std::vector<Signal>* curves = nullptr) {
    ++evaluations;
    std::vector<EnabledEffect> set = at(z);
    set.insert(set.end(), fixed.begin(), fixed.end());
    return channel_residuals(*channels, run_with_effects(*base, set, base_run), curves);
  }
  // A start point: its objective, kept among the starts (and as the best when it is).
  double objective(const std::vector<double>& z) {
    double value = std::numeric_limits<double>::max();
    std::vector<double> r;
    std::vector<Signal> curves;
    try {
      r = residuals(z, &curves);
      value = sum_of_squares(r);
    } catch (const std::exception& error) {
      last_error = error.what();
    }
    starts.emplace_back(value, z);
    if (value < best) {
      best = value;
      best_z = z;
      best_residuals = std::move(r);
      best_curves = std::move(curves);
    }
    return value;
  }
};

double nlopt_objective(unsigned count, const double* z, double* gradient, void* data) {
  (void)gradient;
  auto* problem = static_cast<Problem*>(data);
  return problem->objective(std::vector<double>(z, z + count));
}

// Step of the forward differences in the unit coordinates: 1e-3, where the runs' relative
// tolerance (1e-7 to 1e-9) makes the difference quotient's error about 1e-5 of the derivative.
// A run integrated loosely (the belted sled at 1e-3, its belts balanced to 1e-3 every 0.1 ms)
// moves by about its tolerance between neighbouring parameters: a step of sqrt(tolerance) keeps
// that error and the truncation error alike, each about sqrt(tolerance) of the derivative.
double difference_step(const Model& model) { return std::max(1e-3, std::sqrt(model.solver.relative_tolerance)); }

// The residuals' Jacobian at z: from the integrator's forward sensitivities where the runs
// integrate, else (the runs reuse the base run: sensor effects, record offsets) by forward
// differences (backward at the upper bound), one cheap run per coordinate. Throws when a run fails.
Eigen::MatrixXd forward_jacobian(Problem& problem, const std::vector<double>& z, const std::vector<double>& residuals) {
  const std::size_t n = z.size();
  if (problem.integrator_sensitivities) {
    problem.evaluations += static_cast<int>(n);
    const auto adjustments_at = [&](const std::vector<double>& point) {
      std::vector<EnabledEffect> set = problem.at(point);
      set.insert(set.end(), problem.fixed.begin(), problem.fixed.end());
      return set;
    };
    return sensitivity_jacobian(*problem.base, *problem.channels, adjustments_at, z, problem.threads).jacobian;
  }
  Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(residuals.size()), static_cast<Eigen::Index>(n));
  std::vector<std::string> errors(n);
  const auto column = [&](std::size_t i) {
    try {
      std::vector<double> moved = z;
      const double full_step = difference_step(*problem.base);
      const double step = z[i] + full_step <= 1.0 ? full_step : -full_step;
      moved[i] = z[i] + step;
      const std::vector<double> shifted = problem.residuals(moved);
      if (shifted.size() != residuals.size()) throw std::runtime_error("the residuals changed size");
      for (std::size_t k = 0; k < residuals.size(); ++k)
        jacobian(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = (shifted[k] - residuals[k]) / step;
    } catch (const std::exception& error) {
      errors[i] = error.what();
    }
  };
  // The columns are independent runs.
  parallel_for(n, problem.threads, column);
  for (const std::string& error : errors)
    if (!error.empty()) throw std::runtime_error(error);
  return jacobian;
}

// Levenberg-Marquardt on the unit coordinates within [0, 1]^n, steps projected onto the bounds,
// the Jacobian J by forward differences at each accepted point. A wrong candidate leaves a large
// residual, where J^T J alone underestimates the curvature and Gauss-Newton steps overshoot back
// and forth; the model Hessian is therefore J^T J + A, with A the second-order term sum r_i H_i
// built by the structured secant update of Dennis, Gay and Welsch (NL2SOL, ACM TOMS 7, 1981).
// Marquardt's damping scales the diagonal. Starts at the given point; returns false when
// a coordinate has no sensitivity there (the residual is flat or jumps in it: the derivative-free
// fit must take over). `jacobian` is left at `jacobian_point`.
bool levenberg_marquardt(Problem& problem, std::vector<double> z, int max_evaluations, Eigen::MatrixXd& jacobian,
                         std::vector<double>& jacobian_point) {
  std::vector<double> residuals;
  try {
    residuals = z == problem.best_z && !problem.best_residuals.empty() ? problem.best_residuals : problem.residuals(z);
  } catch (const std::exception&) {
    return false;
  }
  const auto n = static_cast<Eigen::Index>(z.size());
  double objective = sum_of_squares(residuals);
  double damping = 1e-3;
  Eigen::MatrixXd second_order = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd previous_jacobian;
  Eigen::VectorXd previous_gradient, previous_z;
  int iterations = 0;
  while (problem.evaluations + n + 1 <= max_evaluations) {
    try {
      jacobian = forward_jacobian(problem, z, residuals);
    } catch (const std::exception&) {
      return false;
    }
    jacobian_point = z;
    // No sensitivity: across its whole range the coordinate would move the residual by less than
    // a thousandth (below that, the runs' own tolerance shows in the differences).
    for (Eigen::Index i = 0; i < n; ++i)
      if (!(jacobian.col(i).norm() > 1e-3 * std::sqrt(objective))) return false;
    const Eigen::Map<const Eigen::VectorXd> r(residuals.data(), static_cast<Eigen::Index>(residuals.size()));
    const Eigen::Map<const Eigen::VectorXd> point(z.data(), n);
    const Eigen::VectorXd gradient = jacobian.transpose() * r;
    // The structured secant update of the second-order term from the last accepted step.
    if (previous_jacobian.size() > 0) {
      const Eigen::VectorXd step = point - previous_z;
      const Eigen::VectorXd change = gradient - previous_gradient;
      const Eigen::VectorXd structured = (jacobian - previous_jacobian).transpose() * r;
      const double curvature = change.dot(step);
      if (curvature > 1e-14 * change.norm() * step.norm()) {
        const Eigen::VectorXd miss = structured - second_order * step;
        second_order += (miss * change.transpose() + change * miss.transpose()) / curvature -
                        (miss.dot(step) / (curvature * curvature)) * change * change.transpose();
      }
    }
    previous_jacobian = jacobian;
    previous_gradient = gradient;
    previous_z = point;
    // Converged: no descent left within the bounds (the projected gradient vanishes).
    double projected = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const bool held = (z[i] <= 0.0 && gradient[i] > 0.0) || (z[i] >= 1.0 && gradient[i] < 0.0);
      if (!held) projected = std::max(projected, std::abs(gradient[i]));
    }
    if (projected <= 1e-12 * std::max(objective, 1e-300)) break;
    Eigen::MatrixXd hessian = jacobian.transpose() * jacobian;
    const Eigen::MatrixXd augmented = hessian + second_order;
    // The augmented model only where it stays convex.
    if (Eigen::LLT<Eigen::MatrixXd>(augmented).info() == Eigen::Success) hessian = augmented;
    // Coordinates on a bound whose gradient points out of the box stay there; the step is solved
    // for the others.
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!((z[i] <= 0.0 && gradient[i] > 0.0) || (z[i] >= 1.0 && gradient[i] < 0.0))) free.push_back(i);
    const auto m = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd reduced(m, m);
    Eigen::VectorXd reduced_gradient(m);
    for (Eigen::Index a = 0; a < m; ++a) {
      reduced_gradient[a] = gradient[free[a]];
      for (Eigen::Index b = 0; b < m; ++b) reduced(a, b) = hessian(free[a], free[b]);
    }
    // Converged too when the model's own step would gain less than a ten-thousandth: its predicted
    // fall g^T H^-1 g (S = |r|^2, gradient 2 g, Hessian 2 H) is below what ranks candidates.
    const double predicted_fall = m > 0 ? reduced_gradient.dot(reduced.ldlt().solve(reduced_gradient)) : 0.0;
    if (problem.first_objective < 0.0) {
      problem.first_objective = objective;
      problem.first_predicted_fall = std::max(0.0, predicted_fall);
    }
    if (m > 0 && predicted_fall < 1e-4 * objective) break;
    bool accepted = false, finished = false;
    while (!accepted && !finished && problem.evaluations < max_evaluations) {
      Eigen::MatrixXd system = reduced;
      for (Eigen::Index a = 0; a < m; ++a) system(a, a) += damping * std::max(reduced(a, a), 1e-12);
      const Eigen::VectorXd reduced_step = system.ldlt().solve(-reduced_gradient);
      Eigen::VectorXd step = Eigen::VectorXd::Zero(n);
      for (Eigen::Index a = 0; a < m; ++a) step[free[a]] = reduced_step[a];
      // Tries z + step within the bounds; takes it when it lowers the objective.
      const auto attempt = [&] {
        std::vector<double> trial = z;
        for (Eigen::Index i = 0; i < n; ++i) trial[i] = std::clamp(z[i] + step[i], 0.0, 1.0);
        double trial_objective = std::numeric_limits<double>::infinity();
        std::vector<double> trial_residuals;
        std::vector<Signal> trial_curves;
        try {
          trial_residuals = problem.residuals(trial, &trial_curves);
          trial_objective = sum_of_squares(trial_residuals);
        } catch (const std::exception& error) {
          problem.last_error = error.what();
        }
        if (trial_objective < problem.best) {
          problem.best = trial_objective;
          problem.best_z = trial;
          problem.best_residuals = trial_residuals;
          problem.best_curves = std::move(trial_curves);
        }
        if (!(trial_objective < objective)) return false;
        z = std::move(trial);
        residuals = std::move(trial_residuals);
        objective = trial_objective;
        return true;
      };
      double reach = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) reach = std::max(reach, std::abs(std::clamp(z[i] + step[i], 0.0, 1.0) - z[i]));
      // A step below a hundred-thousandth of the bounds changes no verdict.
      if (reach < 1e-5) break;
      const double before = objective;
      if (attempt()) {
        accepted = true;
        damping = std::max(damping / 3.0, 1e-9);
        // Converged when a step gains less than a ten-thousandth (for n_eff independent samples
        // that moves the information criterion by n_eff 1e-4, a fraction of what ranks candidates).
        finished = (before - objective) / before < 1e-4;
      } else {
        damping *= 4.0;
        finished = damping > 1e8;
      }
    }
    if (!accepted || finished) break;
    if (problem.max_iterations > 0 && ++iterations >= problem.max_iterations) {
      problem.truncated = true;
      break;
    }
  }
  return true;
}

// Powell's BOBYQA (NLopt) within [0, 1]^n from the problem's best point; the best point seen is
// kept by the problem.
void bobyqa(Problem& problem, int max_evaluations) {
  const std::size_t n = problem.best_z.size();
  nlopt_opt optimizer = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(n));
  const std::vector<double> lower(n, 0.0), upper(n, 1.0), step(n, 0.05);
  nlopt_set_lower_bounds(optimizer, lower.data());
  nlopt_set_upper_bounds(optimizer, upper.data());
  nlopt_set_min_objective(optimizer, nlopt_objective, &problem);
  nlopt_set_xtol_abs1(optimizer, 1e-5);
  nlopt_set_ftol_rel(optimizer, 1e-10);
  nlopt_set_initial_step(optimizer, step.data());
  nlopt_set_maxeval(optimizer, std::max(10, max_evaluations - problem.evaluations));
  std::vector<double> z = problem.best_z;
  double minimum = 0.0;
  nlopt_optimize(optimizer, z.data(), &minimum);
  nlopt_destroy(optimizer);
}

// Starts Levenberg-Marquardt takes where the residual may have several minima.
constexpr std::size_t multimodal_starts = 3;

// Coarse starting points in [0, 1]^n: 7 along a line, a 3 x 3 grid, or the corners of a
// centred box and its centre.
std::vector<std::vector<double>> coarse_points(std::size_t n) {
  std::vector<std::vector<double>> points;
  if (n == 1) {
    for (double z : {0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95}) points.push_back({z});
  } else if (n == 2) {
    for (double a : {0.15, 0.5, 0.85})
      for (double b : {0.15, 0.5, 0.85}) points.push_back({a, b});
  } else {
    points.push_back(std::vector<double>(n, 0.5));
    for (std::size_t corner = 0; corner < (std::size_t{1} << std::min<std::size_t>(n, 4)); ++corner) {
      std::vector<double> point(n, 0.5);
      for (std::size_t i = 0; i < std::min<std::size_t>(n, 4); ++i) point[i] = (corner >> i) & 1 ? 0.8 : 0.2;
      points.push_back(point);
    }
  }
  return points;
}

} // namespace

namespace {

// Whether `adjustments` change the accelerometers' sensor terms only: every effect among them a
// sensor effect, and no correction of a model value.
bool sensor_terms_only(const std::vector<EnabledEffect>& adjustments) {
  for (const auto& adjustment : adjustments) {
    if (const ParameterCorrection* correction = find_correction(adjustment.type)) {
      if (correction->apply) return false;
    } else if (const EffectDescriptor* descriptor = find_effect(adjustment.type); !descriptor || !descriptor->sensor_only) {
      return false;
    }
  }
  return true;
}

} // namespace

bool reuses_base_run(const Model& base, const std::vector<EnabledEffect>& effects, const std::vector<EnabledEffect>& fixed) {
  Model model = base;
  std::vector<EnabledEffect> all = effects;
  all.insert(all.end(), fixed.begin(), fixed.end());
  apply_adjustments(model, all);
  return sensor_terms_only(all);
}

Results run_with_effects(const Model& base, const std::vector<EnabledEffect>& effects, const Results* base_run) {
  Model model = base;
  const double offset = apply_adjustments(model, effects);
  Results results;
  if (base_run && sensor_terms_only(effects)) {
    results = *base_run;
    apply_sensor_terms(model, results);
  } else {
    results = simulate(model);
  }
  delay_channels(results, offset);
  return results;
}

std::vector<double> curve_residuals(const std::vector<DiagnosisChannel>& channels, const std::vector<Signal>& curves) {
  if (curves.size() != channels.size()) throw std::invalid_argument("one simulated curve per diagnosis channel is needed");
  std::vector<double> residuals;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const DiagnosisChannel& channel = channels[c];
    const Signal& simulated = curves[c];
    const double factor = channel.weight / channel.scale / std::sqrt(static_cast<double>(simulated.values.size()));
    for (std::size_t k = 0; k < simulated.values.size(); ++k)
      residuals.push_back(factor * (simulated.values[k] - channel.measured.values[k]));
  }
  return residuals;
}

std::vector<double> channel_residuals(const std::vector<DiagnosisChannel>& channels, const Results& results,
                                      std::vector<Signal>* curves) {
  std::vector<Signal> simulated;
  for (const DiagnosisChannel& channel : channels) simulated.push_back(simulated_on_measured_samples(channel, results));
  std::vector<double> residuals = curve_residuals(channels, simulated);
  if (curves) *curves = std::move(simulated);
  return residuals;
}

double sum_of_squares(const std::vector<double>& residuals) {
  double sum = 0.0;
  for (double r : residuals) sum += r * r;
  return sum;
}

double effective_sample_count(const std::vector<DiagnosisChannel>& channels) {
  double count = 0.0;
  for (const DiagnosisChannel& channel : channels) {
    const std::size_t n = channel.measured.time.size();
    const double interval = (channel.measured.time.back() - channel.measured.time.front()) / static_cast<double>(n - 1);
    const double nyquist = 0.5 / interval;
    const double bandwidth = channel.cfc > 0.0 ? std::min(nyquist, 2.0775 * channel.cfc) : nyquist;
    count += static_cast<double>(n) * bandwidth / nyquist;
  }
  return count;
}

EffectFit fit_effects(const Model& base, const std::vector<DiagnosisChannel>& channels,
                      const std::vector<EnabledEffect>& effects, const std::vector<std::vector<EnabledEffect>>& seeds,
                      const FitSettings& settings) {
  const int max_evaluations = settings.max_evaluations;
  const Results* base_run = settings.base_run;
  const std::vector<EnabledEffect>& fixed = settings.fixed;
  Problem problem;
  problem.base = &base;
  problem.channels = &channels;
  problem.base_run = base_run;
  problem.fixed = fixed;
  problem.threads = std::max(1, settings.threads);
  problem.max_iterations = std::max(0, settings.max_iterations);
  problem.effects = effects;
  EffectFit fit;
  for (std::size_t e = 0; e < effects.size(); ++e) {
    const std::vector<EffectParameter>& parameters = adjustment_parameters(effects[e].type);
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      const EffectParameter& parameter = parameters[k];
      if (!parameter.fitted) continue;
      problem.coordinates.push_back({e, k, parameter.lower, parameter.upper, parameter.logarithmic && parameter.lower > 0.0});
    }
  }
  const std::size_t n = problem.coordinates.size();
  auto unit_point = [&](const std::vector<EnabledEffect>& set) {
    std::vector<double> z(n);
    for (std::size_t i = 0; i < n; ++i)
      z[i] = problem.coordinates[i].to_unit(set[problem.coordinates[i].effect].parameters[problem.coordinates[i].parameter]);
    return z;
  };
  // The start and the evidence's seeds; a coarse sampling too where the residual may have several
  // minima (a frequency or a time offset: a ringing or a curve matched a period off) or where
  // a run costs no integration (sensor effects and record offsets reuse the base run).
  const std::vector<double> start = unit_point(effects);
  if (settings.start_residuals && settings.start_curves) {
    // The start's run is known (a correction at no change is the base model's run).
    const double value = sum_of_squares(*settings.start_residuals);
    problem.starts.emplace_back(value, start);
    problem.best = value;
    problem.best_z = start;
    problem.best_residuals = *settings.start_residuals;
    problem.best_curves = *settings.start_curves;
  } else {
    problem.objective(start);
  }
  for (const auto& seed : seeds) problem.objective(unit_point(seed));
  // (A time on a linear scale is a shift, which may match a curve a period off; a time constant,
  // on a logarithmic one, moves the residual one way.)
  bool multimodal = settings.rugged;
  for (const Coordinate& coordinate : problem.coordinates) {
    const EffectParameter& parameter = adjustment_parameters(effects[coordinate.effect].type)[coordinate.parameter];
    multimodal = multimodal || parameter.dimension == "frequency" || (parameter.dimension == "time" && !parameter.logarithmic);
  }
  const bool cheap = base_run && reuses_base_run(base, effects, fixed);
  // Where the sensitivities do not cover the model (harness belts, a seated start), differences of runs.
  problem.integrator_sensitivities = settings.jacobian == JacobianSource::integrator_sensitivities && !cheap &&
                                     sensitivities_not_covered(base).empty();
  if (n > 0 && (multimodal || cheap) && !settings.refine)
    for (const auto& point : coarse_points(n)) problem.objective(point);
  if (!std::isfinite(problem.best) || problem.best == std::numeric_limits<double>::max()) {
    fit.error = problem.last_error.empty() ? "every run failed" : problem.last_error;
    fit.evaluations = problem.evaluations;
    return fit;
  }
  // Levenberg-Marquardt from the best start; where the residual does not respond smoothly (a
  // parameter with no local sensitivity: a friction below its threshold), BOBYQA from a coarse
  // sampling instead.
  Eigen::MatrixXd jacobian;
  std::vector<double> jacobian_point;
  if (n > 0) {
    // From the best start; where several minima may be, also from the next best starts that lie
    // apart from it (a tenth of the bounds or more).
    std::vector<std::pair<double, std::vector<double>>> starts = problem.starts;
    std::stable_sort(starts.begin(), starts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::vector<double>> chosen;
    for (const auto& [value, point] : starts) {
      if (chosen.size() >= (multimodal && !settings.refine ? multimodal_starts : 1u) || !(value < std::numeric_limits<double>::max())) break;
      bool apart = true;
      for (const auto& other : chosen) {
        double distance = 0.0;
        for (std::size_t i = 0; i < n; ++i) distance = std::max(distance, std::abs(point[i] - other[i]));
        apart = apart && distance > 0.1;
      }
      if (apart) chosen.push_back(point);
    }
    bool smooth = true;
    double best_found = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      Eigen::MatrixXd local_jacobian;
      std::vector<double> local_point;
      const bool local_smooth = levenberg_marquardt(problem, chosen[k], max_evaluations, local_jacobian, local_point);
      if (k == 0) smooth = local_smooth;
      if (local_smooth && problem.best < best_found) {
        best_found = problem.best;
        jacobian = std::move(local_jacobian);
        jacobian_point = std::move(local_point);
      }
    }
    if (!smooth) {
      if (!multimodal && !cheap)
        for (const auto& point : coarse_points(n)) problem.objective(point);
      bobyqa(problem, max_evaluations);
      jacobian.resize(0, 0);
    }
  }
  fit.effects = problem.at(problem.best_z);
  fit.objective = problem.best;
  fit.curves = problem.best_curves;
  fit.method = n == 0 ? "none" : jacobian.size() > 0 ? "levenberg_marquardt" : "bobyqa";
  fit.truncated = problem.truncated && jacobian.size() > 0;
  if (fit.truncated) {
    const double fall = std::max(problem.first_predicted_fall, problem.first_objective - problem.best);
    fit.optimistic_objective = std::max(0.0, problem.best - 2.0 * fall);
  }

  // Standard errors: the residuals' Jacobian at the optimum, s^2 (J^T J)^-1 with
  // s^2 = S / (n_eff - p): the residuals are already normalised by sqrt(n), so the samples'
  // correlation enters once, through n_eff (a further factor n / n_eff would count it twice).
  fit.parameters.resize(effects.size());
  for (std::size_t e = 0; e < effects.size(); ++e) {
    const std::size_t count = adjustment_parameters(effects[e].type).size();
    fit.parameters[e].resize(count);
    for (std::size_t k = 0; k < count; ++k) fit.parameters[e][k].value = fit.effects[e].parameters[k];
  }
  if (n > 0) {
    bool ok = true;
    if (jacobian.size() == 0 || (jacobian_point != problem.best_z && !fit.truncated)) {
      try {
        jacobian = forward_jacobian(problem, problem.best_z, problem.residuals(problem.best_z));
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (ok) {
      const double independent = std::max(effective_sample_count(channels), static_cast<double>(n) + 1.0);
      const double variance = fit.objective / std::max(1.0, independent - static_cast<double>(n));
      // In the unit coordinates (parameters of very different magnitudes, e.g. m^3/Pa and s,
      // would make the SI information matrix too ill-scaled for its pseudo-inverse); SI after.
      const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
      const Eigen::MatrixXd covariance = information.completeOrthogonalDecomposition().pseudoInverse() * variance;
      for (std::size_t i = 0; i < n; ++i) {
        const Coordinate& coordinate = problem.coordinates[i];
        FittedParameter& parameter = fit.parameters[coordinate.effect][coordinate.parameter];
        const auto index = static_cast<Eigen::Index>(i);
        parameter.fitted = true;
        parameter.uncertainty = coordinate.value_per_unit(problem.best_z[i]) * std::sqrt(std::max(0.0, covariance(index, index)));
        parameter.at_bound = problem.best_z[i] < 1e-4 || problem.best_z[i] > 1.0 - 1e-4;
      }
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
          const double spread = std::sqrt(covariance(a, a) * covariance(b, b));
          if (!(spread > 0.0)) continue;
          const double correlation = covariance(a, b) / spread;
          if (std::abs(correlation) > 0.9)
            fit.correlated.push_back({problem.coordinates[i].effect, problem.coordinates[i].parameter, problem.coordinates[j].effect,
                                      problem.coordinates[j].parameter, correlation});
        }
    }
  }
  fit.evaluations = problem.evaluations;
  return fit;
}

} // namespace cvs
