#include "pipeline/diagnosis/numerical_spread.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace cvs {

Model with_halved_tolerances(const Model& model) {
  Model finer = model;
  finer.solver.relative_tolerance *= 0.5;
  finer.solver.absolute_tolerance *= 0.5;
  for (Harness& harness : finer.harnesses) {
    harness.tolerance *= 0.5;
    harness.max_iterations *= 2;
  }
  return finer;
}

double residual_spread(const std::vector<double>& nominal, const std::vector<double>& finer) {
  if (nominal.size() != finer.size()) throw std::invalid_argument("residual_spread: residuals of different lengths");
  double sum = 0.0;
  for (std::size_t k = 0; k < nominal.size(); ++k) sum += (nominal[k] - finer[k]) * (nominal[k] - finer[k]);
  return sum;
}

std::string numerical_spread_caution(double spread, double noise_objective) {
  if (!(spread > numerical_spread_caution_fraction * noise_objective)) return {};
  char text[600];
  std::snprintf(text, sizeof text,
                "the model at half its tolerances moves its curves by %.3g times the noise's residual: the fits "
                "resolve parameters no more finely than the integration does, and a parameter off by less than "
                "that spread cannot be told from the truth; tighten the case's solver and belt tolerances, or "
                "read the fitted values as uncertain beyond their standard errors",
                spread / std::max(noise_objective, 1e-300));
  return text;
}

} // namespace cvs
