#include "pipeline/diagnosis/corridor_windows.hpp"
#include "pipeline/signal/signal.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace cvs {
namespace {


// A run of consecutive samples, first..last inclusive.
struct SampleRange {
  std::size_t first, last;
};

void require_same_uniform_grid(const Signal& measured, const Signal& simulated) {
  const std::string where = "corridor_exceedances: ";
  if (measured.time.size() != measured.values.size() || simulated.time.size() != simulated.values.size())
    throw std::invalid_argument(where + "a curve's time and values differ in size");
  if (measured.time.empty() || simulated.time.empty()) throw std::invalid_argument(where + "a curve is empty");
  if (measured.time.size() != simulated.time.size())
    throw std::invalid_argument(where + "the curves differ in length (put them on a common base first)");
  const std::size_t n = measured.time.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(measured.values[i]) || !std::isfinite(simulated.values[i]))
      throw std::invalid_argument(where + "a value is not finite");
  if (n == 1) {
    if (measured.time[0] != simulated.time[0]) throw std::invalid_argument(where + "the curves' times differ");
    return;
  }
  const auto interval = uniform_interval(measured.time, recorded_grid_tolerance);
  if (!interval) throw std::invalid_argument(where + "the grid is not uniform (resample first)");
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(measured.time[i] - simulated.time[i]) > recorded_grid_tolerance * *interval)
      throw std::invalid_argument(where + "the curves' times differ (put them on a common base first)");
}

// Runs of samples with |r| > threshold, runs whose gap (time from the last sample of one to the
// first of the next) is shorter than merge_gap joined.
std::vector<SampleRange> runs_outside(const std::vector<double>& time, const std::vector<double>& residual,
                                      double threshold, double merge_gap) {
  std::vector<SampleRange> runs;
  for (std::size_t i = 0; i < residual.size(); ++i) {
    if (!(std::abs(residual[i]) > threshold)) continue;
    if (!runs.empty() && (runs.back().last + 1 == i || time[i] - time[runs.back().last] < merge_gap))
      runs.back().last = i;
    else
      runs.push_back({i, i});
  }
  return runs;
}

} // namespace

std::vector<ErrorWindow> corridor_exceedances(const Signal& measured, const Signal& simulated, double inner_fraction,
                                              double merge_gap) {
  if (!(inner_fraction >= 0.0) || !std::isfinite(inner_fraction))
    throw std::invalid_argument("corridor_exceedances: inner_fraction must be non-negative and finite");
  if (!(merge_gap >= 0.0) || !std::isfinite(merge_gap))
    throw std::invalid_argument("corridor_exceedances: merge_gap must be non-negative and finite");
  require_same_uniform_grid(measured, simulated);

  // Residual, its total squared error, and the inner corridor half-width δi = a_0·max|measured|.
  const std::size_t n = measured.values.size();
  std::vector<double> residual(n);
  double total_squared = 0.0, measured_norm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    residual[i] = simulated.values[i] - measured.values[i];
    total_squared += residual[i] * residual[i];
    measured_norm = std::max(measured_norm, std::abs(measured.values[i]));
  }
  const double half_width = inner_fraction * measured_norm;

  // One window per merged run: its squared error, signed peak and mean.
  std::vector<ErrorWindow> windows;
  for (const SampleRange& run : runs_outside(measured.time, residual, half_width, merge_gap)) {
    double squared = 0.0, sum = 0.0, peak = 0.0;
    for (std::size_t i = run.first; i <= run.last; ++i) {
      squared += residual[i] * residual[i];
      sum += residual[i];
      if (std::abs(residual[i]) > std::abs(peak)) peak = residual[i];
    }
    windows.push_back({measured.time[run.first], measured.time[run.last], squared / total_squared, peak,
                       sum / static_cast<double>(run.last - run.first + 1)});
  }

  // Largest share first; equal shares in time order.
  std::stable_sort(windows.begin(), windows.end(),
                   [](const ErrorWindow& a, const ErrorWindow& b) { return a.share_of_error > b.share_of_error; });
  return windows;
}

} // namespace cvs
