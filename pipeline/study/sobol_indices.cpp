#include "pipeline/study/sobol_indices.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace cvs {

namespace {

struct Estimates {
  std::vector<double> first, total;
  double variance = 0.0;
};

// The estimators over the rows `rows` (indices into the design's N rows, repeats allowed).
Estimates estimate(const std::vector<double>& f, int n, int k, const std::vector<int>& rows) {
  Estimates e;
  const double count = static_cast<double>(rows.size());
  double sum = 0.0, sum_of_squares = 0.0;
  for (int j : rows)
    for (double value : {f[static_cast<std::size_t>(j)], f[static_cast<std::size_t>(n + j)]}) {
      sum += value;
      sum_of_squares += value * value;
    }
  const double mean = sum / (2.0 * count);
  e.variance = sum_of_squares / (2.0 * count) - mean * mean;
  for (int i = 0; i < k; ++i) {
    double first = 0.0, total = 0.0;
    for (int j : rows) {
      const double a = f[static_cast<std::size_t>(j)], b = f[static_cast<std::size_t>(n + j)];
      const double ab = f[static_cast<std::size_t>((2 + i) * n + j)];
      first += (b - mean) * (ab - a);
      total += (a - ab) * (a - ab);
    }
    e.first.push_back(e.variance > 0.0 ? first / count / e.variance : 0.0);
    e.total.push_back(e.variance > 0.0 ? total / (2.0 * count) / e.variance : 0.0);
  }
  return e;
}

} // namespace

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double at = p * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (at - static_cast<double>(below)) * (values[above] - values[below]);
}

SobolIndices sobol_indices(const std::vector<double>& outputs, int samples, int inputs, int bootstrap, std::uint64_t seed) {
  if (samples < 1 || inputs < 1 || outputs.size() != static_cast<std::size_t>(samples) * static_cast<std::size_t>(inputs + 2))
    throw std::invalid_argument("sobol_indices: expected samples x (inputs + 2) outputs");
  std::vector<int> rows;
  for (int j = 0; j < samples; ++j) {
    bool complete = true;
    for (int m = 0; m < inputs + 2; ++m) complete = complete && std::isfinite(outputs[static_cast<std::size_t>(m * samples + j)]);
    if (complete) rows.push_back(j);
  }
  if (rows.size() < 2) throw std::invalid_argument("sobol_indices: fewer than 2 rows of the design ran");
  const Estimates point = estimate(outputs, samples, inputs, rows);
  SobolIndices indices;
  indices.variance = point.variance;
  indices.rows_used = static_cast<int>(rows.size());
  std::mt19937_64 generator(seed);
  std::vector<std::vector<double>> first(static_cast<std::size_t>(inputs)), total(static_cast<std::size_t>(inputs));
  std::vector<int> resampled(rows.size());
  for (int r = 0; r < bootstrap; ++r) {
    for (int& row : resampled) row = rows[generator() % rows.size()];
    const Estimates e = estimate(outputs, samples, inputs, resampled);
    for (int i = 0; i < inputs; ++i) {
      first[static_cast<std::size_t>(i)].push_back(e.first[static_cast<std::size_t>(i)]);
      total[static_cast<std::size_t>(i)].push_back(e.total[static_cast<std::size_t>(i)]);
    }
  }
  for (int i = 0; i < inputs; ++i) {
    const auto at = static_cast<std::size_t>(i);
    SensitivityIndex s{point.first[at], point.first[at], point.first[at]};
    SensitivityIndex t{point.total[at], point.total[at], point.total[at]};
    if (bootstrap > 1) {
      s.low = percentile(first[at], 0.025);
      s.high = percentile(first[at], 0.975);
      t.low = percentile(total[at], 0.025);
      t.high = percentile(total[at], 0.975);
    }
    indices.first_order.push_back(s);
    indices.total.push_back(t);
  }
  return indices;
}

} // namespace cvs
