#include "pipeline/metrics/iso18571.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace cvs {
namespace {

// ISO/TS 18571 parameters (reference implementation defaults).
constexpr int corridor_exponent = 2;             // kz
constexpr double maximum_shift_fraction = 0.2;   // εp = 1 − init_min, init_min = 0.8
constexpr double magnitude_error_limit = 0.5;    // εm, with km = 1
constexpr double slope_error_limit = 2.0;        // eS at which ES reaches 0
constexpr double dtw_window_fraction = 0.1;      // Sakoe-Chiba band, fraction of the length
constexpr double slope_time_step = 1e-4;         // dt of the central difference (cancels in eS)
constexpr double corridor_weight = 0.4, phase_weight = 0.2, magnitude_weight = 0.2, slope_weight = 0.2;

// A shifted candidate is taken only if its ρ exceeds the best so far by more than this: the
// reference's "strictly greater" with room for the rounding of the cumulative sums, so an exact
// tie still keeps the smaller shift (the hardened C++ scorer uses the same tolerance).
constexpr double correlation_tie_tolerance = 1e-12;

// Where the two curves overlap after a phase shift.
struct Alignment {
  std::size_t test_start = 0, cae_start = 0, length = 0;
  int shift_samples = 0; // signed as Iso18571Rating::phase_shift_samples
};

bool equal_ranges(const double* x, const double* y, std::size_t n) { return std::equal(x, x + n, y); }

// Pearson ρ by the two-pass formula; for fewer than two samples or a constant window (where
// corrcoef is NaN) 1 if the windows are equal and 0 if not, as the hardened reference does.
double pearson_direct(const double* x, const double* y, std::size_t n) {
  if (n < 2) return equal_ranges(x, y, n) ? 1.0 : 0.0;
  const bool x_constant = std::all_of(x, x + n, [&](double v) { return v == x[0]; });
  const bool y_constant = std::all_of(y, y + n, [&](double v) { return v == y[0]; });
  if (x_constant || y_constant) return equal_ranges(x, y, n) ? 1.0 : 0.0;
  double x_mean = 0.0, y_mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    x_mean += x[k];
    y_mean += y[k];
  }
  x_mean /= static_cast<double>(n);
  y_mean /= static_cast<double>(n);
  double xx = 0.0, yy = 0.0, xy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = x[k] - x_mean, dy = y[k] - y_mean;
    xx += dx * dx;
    yy += dy * dy;
    xy += dx * dy;
  }
  if (!(xx > 0.0) || !(yy > 0.0)) return equal_ranges(x, y, n) ? 1.0 : 0.0;
  return std::clamp(xy / std::sqrt(xx * yy), -1.0, 1.0);
}

// Σ x[k]·y[k], with four partial sums so the loop pipelines without reassociation flags.
double dot_product(const double* x, const double* y, std::size_t n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += x[k] * y[k];
    s1 += x[k + 1] * y[k + 1];
    s2 += x[k + 2] * y[k + 2];
    s3 += x[k + 3] * y[k + 3];
  }
  for (; k < n; ++k) s0 += x[k] * y[k];
  return (s0 + s1) + (s2 + s3);
}

// Cumulative sums of values and squares of each curve, centred on the curve's mean (ρ does not
// change, and centring limits the cancellation in Σx² − (Σx)²/n): the window sums of any shift in
// O(1), so the scan costs only the cross products, O(N·shift) (docs/iso18571-dtw-experiment-log.md
// of yeonsoo-p/ISO18571 reports about 10× over per-shift corrcoef).
class ShiftCorrelation {
 public:
  ShiftCorrelation(const std::vector<double>& test, const std::vector<double>& cae)
      : test_(test), cae_(cae), test_centred_(centred(test)), cae_centred_(centred(cae)),
        test_sum_(cumulative(test_centred_, false)), test_square_sum_(cumulative(test_centred_, true)),
        cae_sum_(cumulative(cae_centred_, false)), cae_square_sum_(cumulative(cae_centred_, true)) {}

  // ρ of test[test_start, +length) against cae[cae_start, +length).
  double operator()(std::size_t test_start, std::size_t cae_start, std::size_t length) const {
    const double n = static_cast<double>(length);
    const double x_sum = test_sum_[test_start + length] - test_sum_[test_start];
    const double y_sum = cae_sum_[cae_start + length] - cae_sum_[cae_start];
    const double xx = test_square_sum_[test_start + length] - test_square_sum_[test_start];
    const double yy = cae_square_sum_[cae_start + length] - cae_square_sum_[cae_start];
    const double x_variance = xx - x_sum * x_sum / n;
    const double y_variance = yy - y_sum * y_sum / n;
    // A variance lost in rounding (constant window, or ten digits cancelled): the exact formula.
    if (length < 2 || !(x_variance > 1e-10 * xx) || !(y_variance > 1e-10 * yy))
      return pearson_direct(test_.data() + test_start, cae_.data() + cae_start, length);
    const double xy = dot_product(test_centred_.data() + test_start, cae_centred_.data() + cae_start, length);
    return std::clamp((xy - x_sum * y_sum / n) / std::sqrt(x_variance * y_variance), -1.0, 1.0);
  }

 private:
  static std::vector<double> centred(const std::vector<double>& values) {
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    std::vector<double> result(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) result[k] = values[k] - mean;
    return result;
  }
  static std::vector<double> cumulative(const std::vector<double>& values, bool squared) {
    std::vector<double> sums(values.size() + 1, 0.0);
    for (std::size_t k = 0; k < values.size(); ++k)
      sums[k + 1] = sums[k] + (squared ? values[k] * values[k] : values[k]);
    return sums;
  }

  const std::vector<double>& test_;
  const std::vector<double>& cae_;
  std::vector<double> test_centred_, cae_centred_;
  std::vector<double> test_sum_, test_square_sum_, cae_sum_, cae_square_sum_;
};

// ISO/TS 18571 phase: for m = 1..floor(εp·N), ρ with the CAE shifted left (test[:-m] vs cae[m:])
// first, then right (test[m:] vs cae[:-m]); only a strictly greater ρ replaces the best, so
// ties keep the smaller shift and, at equal shift, the left one.
Alignment find_phase_alignment(const std::vector<double>& test, const std::vector<double>& cae) {
  const std::size_t n = test.size();
  Alignment best{0, 0, n, 0};
  double best_correlation = pearson_direct(test.data(), cae.data(), n);
  if (best_correlation >= 1.0) return best; // nothing can be strictly greater
  const auto maximum_shift = static_cast<std::size_t>(std::floor(static_cast<double>(n) * maximum_shift_fraction));
  const ShiftCorrelation correlation(test, cae);
  for (std::size_t m = 1; m <= maximum_shift && m < n; ++m) {
    const std::size_t length = n - m;
    const double left = correlation(0, m, length);
    if (left > best_correlation + correlation_tie_tolerance) {
      best_correlation = left;
      best = Alignment{0, m, length, static_cast<int>(m)};
    }
    const double right = correlation(m, 0, length);
    if (right > best_correlation + correlation_tie_tolerance) {
      best_correlation = right;
      best = Alignment{m, 0, length, -static_cast<int>(m)};
    }
  }
  return best;
}

// ISO/TS 18571 corridor rating Z of the unshifted curves, kz = 2; a zero test curve rates the
// fraction of exactly equal samples (hardened reference).
double corridor_rating(const std::vector<double>& test, const std::vector<double>& cae) {
  const std::size_t n = test.size();
  double test_norm = 0.0;
  for (double v : test) test_norm = std::max(test_norm, std::abs(v));
  double sum = 0.0;
  if (test_norm == 0.0) {
    for (std::size_t k = 0; k < n; ++k) sum += test[k] == cae[k] ? 1.0 : 0.0;
    return sum / static_cast<double>(n);
  }
  const double inner = iso18571_inner_corridor_fraction * test_norm, outer = iso18571_outer_corridor_fraction * test_norm;
  for (std::size_t k = 0; k < n; ++k) {
    const double difference = std::abs(cae[k] - test[k]);
    if (difference < inner)
      sum += 1.0;
    else if (difference <= outer)
      sum += std::pow((outer - difference) / (outer - inner), corridor_exponent);
  }
  return sum / static_cast<double>(n);
}

// ISO/TS 18571 phase rating EP = ((εp·N − |n_ε|)/(εp·N))^kp, kp = 1; 1 at no shift, 0 at or beyond εp·N.
double phase_rating(std::size_t n, int shift_samples) {
  const double threshold = static_cast<double>(n) * maximum_shift_fraction;
  const double shift = std::abs(static_cast<double>(shift_samples));
  if (shift_samples == 0) return 1.0;
  if (shift >= threshold) return 0.0;
  return (threshold - shift) / threshold;
}

// Predecessor of a DTW cell on the optimal path.
enum class Step : std::uint8_t { none, vertical, horizontal, diagonal };

// Σ|x_i − y_j| and Σ|y_j| along a warping path.
struct PathSums {
  double difference = 0.0, reference = 0.0;
};

// ISO/TS 18571 magnitude: DTW of x (CAE) against y (test) with squared local cost, steps (−1,0),
// (0,−1), (−1,−1) of weight 1, in the Sakoe-Chiba band |i − j| < radius, radius = min(n, max(1,
// ceil(0.1·n))). Accumulated costs are kept for two rows only, and the chosen step of every band
// cell in one byte (n·(2·radius − 1) bytes, not n²); ties go vertical, horizontal, diagonal, as the
// ISO back-tracker of the hardened reference. Returns the sums along the path from (n−1, n−1).
PathSums warping_path_sums(const double* x, const double* y, std::size_t n) {
  const auto radius = std::min<std::size_t>(
      n, std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(dtw_window_fraction * static_cast<double>(n)))));
  const std::size_t band_width = 2 * radius - 1;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<Step> steps(n * band_width, Step::none);
  // Rows hold column j at index j + 1. Each row writes ∞ just outside its band (indices first and
  // last + 2), so the next row reads ∞ for cells outside the band without bounds checks (it reads
  // columns first − 1 to last + 1 of its predecessor only). Before row 0, column −1 holds 0, so
  // cell (0, 0) takes its own cost through the diagonal.
  std::vector<double> previous(n + 2, infinity), current(n + 2, infinity);
  previous[0] = 0.0;
  // Band of row i: j in [i − radius + 1, i + radius − 1] ∩ [0, n − 1]; slot j − (i − radius + 1).
  const auto slot = [&](std::size_t i, std::size_t j) { return i * band_width + (j + radius - 1 - i); };

  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = i + 1 >= radius ? i + 1 - radius : 0, last = std::min(n - 1, i + radius - 1);
    const double xi = x[i];
    Step* row_steps = steps.data() + slot(i, first);
    current[first] = infinity;
    current[last + 2] = infinity;
    // Accumulated costs: the minimum of the three predecessors, whatever the tie order. Only this
    // loop carries a dependency (through the left neighbour), so it is kept to a min and an add.
    double left = infinity;
    for (std::size_t j = first; j <= last; ++j) {
      const double delta = xi - y[j];
      const double up = previous[j + 1], diagonal = previous[j];
      const double vertical_or_diagonal = diagonal < up ? diagonal : up;
      const double best = left < vertical_or_diagonal ? left : vertical_or_diagonal;
      left = delta * delta + best;
      current[j + 1] = left;
    }
    // Steps, with the ties of the ISO back-tracker: vertical first, then horizontal, then diagonal,
    // each only when strictly smaller. Branch-free: vertical 1, horizontal 2, diagonal 3.
    for (std::size_t j = first; j <= last; ++j) {
      const double up = previous[j + 1], diagonal = previous[j], horizontal = current[j];
      const int horizontal_smaller = horizontal < up;
      const double vertical_or_horizontal = horizontal_smaller ? horizontal : up;
      const int diagonal_smaller = diagonal < vertical_or_horizontal;
      row_steps[j - first] = static_cast<Step>(1 + horizontal_smaller + diagonal_smaller * (2 - horizontal_smaller));
    }
    std::swap(previous, current);
  }

  PathSums sums;
  std::size_t i = n - 1, j = n - 1;
  while (true) {
    sums.difference += std::abs(x[i] - y[j]);
    sums.reference += std::abs(y[j]);
    if (i == 0 && j == 0) break;
    switch (steps[slot(i, j)]) {
      case Step::vertical: --i; break;
      case Step::horizontal: --j; break;
      case Step::diagonal: --i; --j; break;
      case Step::none: throw std::logic_error("iso18571: DTW path broken"); // unreachable: the diagonal is in the band
    }
  }
  return sums;
}

// ISO/TS 18571 magnitude rating EM = ((εm − eM)/εm)^km, km = 1, eM = ‖C_w − T_w‖₁/‖T_w‖₁;
// 0 beyond εm; a zero warped test curve rates 1 if the difference is zero too, else 0.
double magnitude_rating(const double* test, const double* cae, std::size_t n) {
  const PathSums sums = warping_path_sums(cae, test, n);
  if (sums.reference == 0.0) return sums.difference == 0.0 ? 1.0 : 0.0;
  const double error = sums.difference / sums.reference;
  if (error == 0.0) return 1.0;
  if (error > magnitude_error_limit) return 0.0;
  return (magnitude_error_limit - error) / magnitude_error_limit;
}

// ISO/TS 18571 slope: central-difference derivative (one-sided at the two ends, as numpy.gradient),
// then a moving mean centred on each sample, 9 points inside and 1, 3, 5, 7 points at the four
// samples of each end, i.e. a half width of min(4, i, n − 1 − i).
std::vector<double> smoothed_derivative(const double* values, std::size_t n) {
  std::vector<double> derivative(n, 0.0), smoothed(n, 0.0);
  if (n < 2) return smoothed;
  derivative.front() = (values[1] - values[0]) / slope_time_step;
  derivative.back() = (values[n - 1] - values[n - 2]) / slope_time_step;
  for (std::size_t k = 1; k + 1 < n; ++k) derivative[k] = (values[k + 1] - values[k - 1]) / (2.0 * slope_time_step);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t half_width = std::min<std::size_t>({4, k, n - 1 - k});
    double sum = 0.0;
    for (std::size_t m = k - half_width; m <= k + half_width; ++m) sum += derivative[m];
    smoothed[k] = sum / static_cast<double>(2 * half_width + 1);
  }
  return smoothed;
}

// ISO/TS 18571 slope rating ES = (2 − eS)/2 clipped to [0, 1], eS = ‖C′ − T′‖₁/‖T′‖₁; a zero
// test slope rates 1 if the CAE slope is zero too, else 0.
double slope_rating(const double* test, const double* cae, std::size_t n) {
  const std::vector<double> test_slope = smoothed_derivative(test, n), cae_slope = smoothed_derivative(cae, n);
  double difference = 0.0, reference = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    difference += std::abs(cae_slope[k] - test_slope[k]);
    reference += std::abs(test_slope[k]);
  }
  if (reference == 0.0) return difference == 0.0 ? 1.0 : 0.0;
  const double error = difference / reference;
  return std::clamp((slope_error_limit - error) / slope_error_limit, 0.0, 1.0);
}

} // namespace

std::string iso18571_grade(double overall) {
  if (overall > 0.94) return "excellent";
  if (overall > 0.80) return "good";
  if (overall > 0.58) return "fair";
  return "poor";
}

Iso18571Rating iso18571_rating(const std::vector<double>& test, const std::vector<double>& cae) {
  if (test.empty()) throw std::invalid_argument("iso18571_rating: empty curves");
  if (test.size() != cae.size())
    throw std::invalid_argument("iso18571_rating: the test curve has " + std::to_string(test.size()) +
                                " samples and the CAE curve " + std::to_string(cae.size()) +
                                " (put them on a common base first)");
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!std::all_of(test.begin(), test.end(), finite) || !std::all_of(cae.begin(), cae.end(), finite))
    throw std::invalid_argument("iso18571_rating: a value is not finite");

  const Alignment alignment = find_phase_alignment(test, cae);
  const double* shifted_test = test.data() + alignment.test_start;
  const double* shifted_cae = cae.data() + alignment.cae_start;

  Iso18571Rating rating{};
  rating.corridor = corridor_rating(test, cae);
  rating.phase = phase_rating(test.size(), alignment.shift_samples);
  rating.magnitude = magnitude_rating(shifted_test, shifted_cae, alignment.length);
  rating.slope = slope_rating(shifted_test, shifted_cae, alignment.length);
  rating.phase_shift_samples = alignment.shift_samples;
  // ISO/TS 18571: R = 0.4·Z + 0.2·EP + 0.2·EM + 0.2·ES.
  rating.overall = corridor_weight * rating.corridor + phase_weight * rating.phase +
                   magnitude_weight * rating.magnitude + slope_weight * rating.slope;
  rating.grade = iso18571_grade(rating.overall);
  return rating;
}

} // namespace cvs
