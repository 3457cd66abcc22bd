#include "pipeline/diagnosis/effect_fit.hpp"

#include "core/simulate.hpp"

#include <Eigen/Dense>
#include <nlopt.h>

#include <algorithm>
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
  double to_unit(double value) const {
    value = std::clamp(value, lower, upper);
    return logarithmic ? std::log(value / lower) / std::log(upper / lower) : (value - lower) / (upper - lower);
  }
};

struct Problem {
  const Model* base = nullptr;
  const std::vector<DiagnosisChannel>* channels = nullptr;
  std::vector<EnabledEffect> effects;
  std::vector<Coordinate> coordinates;
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_z;
  std::string last_error;

  std::vector<EnabledEffect> at(const std::vector<double>& z) const {
    std::vector<EnabledEffect> set = effects;
    for (std::size_t i = 0; i < coordinates.size(); ++i)
      set[coordinates[i].effect].parameters[coordinates[i].parameter] = coordinates[i].to_value(z[i]);
    return set;
  }
  std::vector<double> residuals(const std::vector<double>& z) {
    ++evaluations;
    return channel_residuals(*channels, run_with_effects(*base, at(z)));
  }
  double objective(const std::vector<double>& z) {
    double value = std::numeric_limits<double>::max();
    try {
      value = sum_of_squares(residuals(z));
    } catch (const std::exception& error) {
      last_error = error.what();
    }
    if (value < best) {
      best = value;
      best_z = z;
    }
    return value;
  }
};

double nlopt_objective(unsigned count, const double* z, double* gradient, void* data) {
  (void)gradient;
  auto* problem = static_cast<Problem*>(data);
  return problem->objective(std::vector<double>(z, z + count));
}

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

Results run_with_effects(const Model& base, const std::vector<EnabledEffect>& effects) {
  Model model = base;
  for (const auto& effect : effects) enable_effect(model, effect);
  return simulate(model);
}

std::vector<double> channel_residuals(const std::vector<DiagnosisChannel>& channels, const Results& results,
                                      std::vector<Signal>* curves) {
  std::vector<double> residuals;
  if (curves) curves->clear();
  for (const DiagnosisChannel& channel : channels) {
    Signal simulated = simulated_on_measured_samples(channel, results);
    const double factor = channel.weight / channel.scale / std::sqrt(static_cast<double>(simulated.values.size()));
    for (std::size_t k = 0; k < simulated.values.size(); ++k)
      residuals.push_back(factor * (simulated.values[k] - channel.measured.values[k]));
    if (curves) curves->push_back(std::move(simulated));
  }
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
                      int max_evaluations) {
  Problem problem;
  problem.base = &base;
  problem.channels = &channels;
  problem.effects = effects;
  EffectFit fit;
  for (std::size_t e = 0; e < effects.size(); ++e) {
    const EffectDescriptor* descriptor = find_effect(effects[e].type);
    if (!descriptor) throw std::invalid_argument("no effect " + effects[e].type);
    for (std::size_t k = 0; k < descriptor->parameters.size(); ++k) {
      const EffectParameter& parameter = descriptor->parameters[k];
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
  // The start, the evidence's seeds and a coarse sampling; the best of them starts BOBYQA.
  const std::vector<double> start = unit_point(effects);
  problem.objective(start);
  for (const auto& seed : seeds) problem.objective(unit_point(seed));
  if (n > 0)
    for (const auto& point : coarse_points(n)) problem.objective(point);
  if (!std::isfinite(problem.best) || problem.best == std::numeric_limits<double>::max()) {
    fit.error = problem.last_error.empty() ? "every run failed" : problem.last_error;
    fit.evaluations = problem.evaluations;
    return fit;
  }
  if (n > 0) {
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
    nlopt_optimize(optimizer, z.data(), &minimum); // the best point seen is kept by the problem
    nlopt_destroy(optimizer);
  }
  fit.effects = problem.at(problem.best_z);
  fit.objective = problem.best;

  // Standard errors: central-difference Jacobian at the optimum, s^2 (J^T J)^-1 with
  // s^2 = S / (n_eff - p): the residuals are already normalised by sqrt(n), so the samples'
  // correlation enters once, through n_eff (a further factor n / n_eff would count it twice).
  fit.parameters.resize(effects.size());
  for (std::size_t e = 0; e < effects.size(); ++e) {
    const EffectDescriptor* descriptor = find_effect(effects[e].type);
    fit.parameters[e].resize(descriptor->parameters.size());
    for (std::size_t k = 0; k < descriptor->parameters.size(); ++k) fit.parameters[e][k].value = fit.effects[e].parameters[k];
  }
  if (n > 0) {
    std::vector<std::vector<double>> columns;
    std::vector<double> steps;
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) {
      const Coordinate& coordinate = problem.coordinates[i];
      const double z = problem.best_z[i];
      const double h = 1e-3;
      const double z_up = std::min(1.0, z + h), z_down = std::max(0.0, z - h);
      std::vector<double> up = problem.best_z, down = problem.best_z;
      up[i] = z_up;
      down[i] = z_down;
      try {
        const std::vector<double> r_up = problem.residuals(up), r_down = problem.residuals(down);
        // In the unit coordinates (parameters of very different magnitudes, e.g. m^3/Pa and s,
        // would make the SI information matrix too ill-scaled for its pseudo-inverse); SI after.
        std::vector<double> column(r_up.size());
        for (std::size_t k = 0; k < r_up.size(); ++k) column[k] = (r_up[k] - r_down[k]) / (z_up - z_down);
        columns.push_back(std::move(column));
        steps.push_back(std::abs(coordinate.to_value(z_up) - coordinate.to_value(z_down)) / (z_up - z_down));
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (ok) {
      const std::size_t m = columns.front().size();
      Eigen::MatrixXd jacobian(m, n);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < m; ++k) jacobian(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = columns[i][k];
      const double independent = std::max(effective_sample_count(channels), static_cast<double>(n) + 1.0);
      const double variance = fit.objective / std::max(1.0, independent - static_cast<double>(n));
      const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
      const Eigen::MatrixXd covariance = information.completeOrthogonalDecomposition().pseudoInverse() * variance;
      for (std::size_t i = 0; i < n; ++i) {
        const Coordinate& coordinate = problem.coordinates[i];
        FittedParameter& parameter = fit.parameters[coordinate.effect][coordinate.parameter];
        parameter.fitted = true;
        parameter.uncertainty =
            steps[i] * std::sqrt(std::max(0.0, covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))));
        parameter.at_bound = problem.best_z[i] < 1e-4 || problem.best_z[i] > 1.0 - 1e-4;
      }
    }
  }
  fit.evaluations = problem.evaluations;
  return fit;
}

} // namespace cvs
