#include "pipeline/metrics/injury_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace cvs {

namespace {

// Relative tolerance on window / interval quotients, so that 0.036 / 1e-4 counts as 360 intervals.
constexpr double quotient_tolerance = 1e-9;

// Relative slack on the HIC pruning bounds: covers the few roundings of a bound and of a window value
// (each well under 1e-15 relative), so a pair is only skipped when its computed value is certainly
// below the best computed value so far.
constexpr double bound_slack = 1.0 + 1e-10;

void check_interval(double interval) {
  if (!(interval > 0.0) || !std::isfinite(interval))
    throw std::invalid_argument("injury criteria: the sampling interval must be positive and finite, not " +
                                std::to_string(interval));
}

void check_duration(double duration, const char* what) {
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw std::invalid_argument(std::string("injury criteria: the ") + what + " must be positive and finite, not " +
                                std::to_string(duration));
}

// Sample k clipped at 0 g (a resultant is non-negative; header comment); throws if it is not finite.
double clipped_sample(const std::vector<double>& acceleration_g, std::size_t k) {
  const double a = acceleration_g[k];
  if (!std::isfinite(a))
    throw std::invalid_argument("injury criteria: acceleration sample " + std::to_string(k) + " is not finite");
  return a > 0.0 ? a : 0.0;
}

std::vector<double> clipped_at_zero(const std::vector<double>& acceleration_g) {
  std::vector<double> clipped(acceleration_g.size());
  for (std::size_t k = 0; k < acceleration_g.size(); ++k) clipped[k] = clipped_sample(acceleration_g, k);
  return clipped;
}

// Cumulative trapezoid V_k = ∫ a dt from sample 0 to sample k of the clipped samples; non-decreasing
// because a >= 0 (and each rounded addition of a non-negative term is monotone).
std::vector<double> cumulative_trapezoid(const std::vector<double>& acceleration_g, double interval) {
  std::vector<double> integral(acceleration_g.size(), 0.0);
  double previous = acceleration_g.empty() ? 0.0 : clipped_sample(acceleration_g, 0);
  for (std::size_t k = 1; k < acceleration_g.size(); ++k) {
    const double current = clipped_sample(acceleration_g, k);
    integral[k] = integral[k - 1] + 0.5 * interval * (previous + current);
    previous = current;
  }
  return integral;
}

// x^1.5 without pow, for x >= 0.
double power_1_5(double x) { return x * std::sqrt(x); }

// HIC of one window from its integral I and scale = 1 / T^1.5: T * (I / T)^2.5 = I^2.5 / T^1.5.
// Non-decreasing in I and in scale, each rounding being monotone, which the block bound relies on.
double window_value(double integral, double scale) { return integral * integral * std::sqrt(integral) * scale; }

// The HIC search state shared by the exhaustive and the pruned search: V, 1 / T^1.5 per window width,
// and the best window so far (earliest t1, then earliest t2, among equal values).
struct HicSearch {
  std::vector<double> integral;  // V_k, cumulative trapezoid
  std::vector<double> scale;     // scale[k] = 1 / (k * interval)^1.5, k = 1..widest
  std::size_t widest = 0;        // admissible pairs have j - i <= widest
  double best = 0.0;
  std::size_t best_i = 0, best_j = 0;

  void consider(std::size_t i, std::size_t j) {
    const double value = window_value(integral[j] - integral[i], scale[j - i]);
    if (value > best || (value == best && value > 0.0 && (i < best_i || (i == best_i && j < best_j)))) {
      best = value;
      best_i = i;
      best_j = j;
    }
  }

  HeadInjuryCriterion result(double interval, double start_time) const {
    return {best, start_time + static_cast<double>(best_i) * interval,
            start_time + static_cast<double>(best_j) * interval};
  }
};

HicSearch make_hic_search(const std::vector<double>& acceleration_g, double interval, double maximum_window) {
  check_interval(interval);
  check_duration(maximum_window, "maximum HIC window");
  const double intervals = std::floor(maximum_window / interval * (1.0 + quotient_tolerance));
  if (intervals < 1.0)
    throw std::invalid_argument("injury criteria: the maximum HIC window (" + std::to_string(maximum_window) +
                                " s) is shorter than one sampling interval (" + std::to_string(interval) + " s)");
  HicSearch search;
  search.integral = cumulative_trapezoid(acceleration_g, interval);
  const std::size_t n = search.integral.size();
  search.widest = n < 2 ? 0 : static_cast<std::size_t>(std::min(intervals, static_cast<double>(n - 1)));
  search.scale.assign(search.widest + 1, 0.0);
  for (std::size_t k = 1; k <= search.widest; ++k)
    search.scale[k] = 1.0 / power_1_5(static_cast<double>(k) * interval);
  return search;
}

// Per t1 = sample i, an upper bound of every window value starting there. With D_i the largest
// trapezoid step V_{k+1} - V_k in the window and e_i = min(i + widest, n - 1) its last admissible t2:
//   I^2.5 / T^1.5 = I * (I / T)^1.5 <= (V_{e_i} - V_i) * (D_i / interval)^1.5,
// since V is non-decreasing and a mean of steps is at most their maximum.
struct StartBound {
  double bound;        // upper bound of every window value from this start
  double mean_bound;   // (D_i / interval)^1.5, the bound of (I / T)^1.5
  std::size_t start;   // i
  std::size_t last;    // e_i
};

// D_i as a sliding maximum by van Herk / Gil-Werman: with blocks of `widest` steps, the steps
// [i, e_i - 1] lie in i's block or in it and the next one; their maximum is the suffix maximum from i
// within i's block, joined with the prefix maximum up to e_i - 1 when that is in the next block.
// (Branch-free passes: a monotone deque mispredicts on noisy data.)
class StartBounds {
 public:
  explicit StartBounds(const HicSearch& search)
      : integral_(search.integral), width_(search.widest), steps_(integral_.size() - 1), prefix_(steps_),
        suffix_(steps_) {
    for (std::size_t block = 0; block < steps_; block += width_) {
      const std::size_t block_end = std::min(block + width_, steps_);
      prefix_[block] = step(block);
      for (std::size_t k = block + 1; k < block_end; ++k) prefix_[k] = std::max(prefix_[k - 1], step(k));
      suffix_[block_end - 1] = step(block_end - 1);
      for (std::size_t k = block_end - 1; k-- > block;) suffix_[k] = std::max(suffix_[k + 1], step(k));
    }
  }

  std::size_t starts() const { return steps_; }

  // The bounds of starts 0 .. n-2 in order; next_block (the block after i's) avoids integer division.
  std::vector<double> bounds(double interval) const {
    std::vector<double> bound(steps_);
    std::size_t next_block = width_;
    for (std::size_t i = 0; i < steps_; ++i) {
      if (i == next_block) next_block += width_;
      bound[i] = make(i, next_block, interval).bound;
    }
    return bound;
  }

  StartBound at(std::size_t i, double interval) const { return make(i, (i / width_ + 1) * width_, interval); }

 private:
  double step(std::size_t k) const { return integral_[k + 1] - integral_[k]; }

  StartBound make(std::size_t i, std::size_t next_block, double interval) const {
    const std::size_t last = std::min(i + width_, steps_), end = last - 1;
    const double largest_step = end < next_block ? suffix_[i] : std::max(suffix_[i], prefix_[end]);
    const double mean_bound = power_1_5(largest_step / interval);
    return {(integral_[last] - integral_[i]) * mean_bound, mean_bound, i, last};
  }

  const std::vector<double>& integral_;
  std::size_t width_, steps_;
  std::vector<double> prefix_, suffix_;
};

// Window widths per block of candidate t2 in the pruned search: about sqrt(widest), so that the
// per-block bounds and the scans of unpruned blocks cost about the same.
std::size_t block_width(std::size_t widest) {
  const auto root = static_cast<std::size_t>(std::sqrt(static_cast<double>(widest)));
  return std::clamp<std::size_t>(root, 4, 64);
}

} // namespace

HeadInjuryCriterion head_injury_criterion_exhaustive(const std::vector<double>& acceleration_g, double interval,
                                                     double start_time, double maximum_window) {
  HicSearch search = make_hic_search(acceleration_g, interval, maximum_window);
  const std::size_t n = search.integral.size();
  const double* integral = search.integral.data();
  const double* scale = search.scale.data();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t widths = std::min(search.widest, n - 1 - i);
    const double base = integral[i];
    // Tight inner loop: strict > keeps the earliest t2 among equal values, the outer loop the earliest t1.
    double best = search.best;
    std::size_t best_width = 0;
    for (std::size_t k = 1; k <= widths; ++k) {
      const double value = window_value(integral[i + k] - base, scale[k]);
      if (value > best) {
        best = value;
        best_width = k;
      }
    }
    if (best_width != 0) {
      search.best = best;
      search.best_i = i;
      search.best_j = i + best_width;
    }
  }
  return search.result(interval, start_time);
}

// Exact branch and bound over the pairs (t1, t2). The start of largest bound (StartBound) is searched
// first, for a first best value; the starts whose bound reaches it are then visited in decreasing order
// of their bound, stopping at the first one whose bound is below the best value found. Within a start,
// candidate t2 come in blocks [j_lo, j_hi], each skipped when
//   (V_{j_hi} - V_i) * (D_i / interval)^1.5   or   (V_{j_hi} - V_i)^2.5 / ((j_lo - i) * interval)^1.5
// is below the best value. Both bound every t2 in the block (V non-decreasing, T >= (j_lo - i) dt; the
// roundings are within bound_slack), so every skipped pair is below the final maximum: the maximum and
// all the windows tied with it are evaluated, and HicSearch::consider's tie rule then picks the window
// the exhaustive scan picks. Worst case O(n * w); on crash pulses only the starts within about one
// window before the peak survive (see bench/injury_bench.cpp).
HeadInjuryCriterion head_injury_criterion(const std::vector<double>& acceleration_g, double interval,
                                          double start_time, double maximum_window) {
  HicSearch search = make_hic_search(acceleration_g, interval, maximum_window);
  if (search.integral.size() < 2) return search.result(interval, start_time);
  const StartBounds start_bounds(search);
  const std::vector<double> bounds = start_bounds.bounds(interval);
  const std::size_t block = block_width(search.widest);
  const double* integral = search.integral.data();
  const double* scale = search.scale.data();
  const auto search_from = [&](const StartBound& start) {
    const std::size_t i = start.start;
    const double base = integral[i];
    for (std::size_t low = i + 1; low <= start.last; low += block) {
      const std::size_t high = std::min(low + block - 1, start.last);
      const double top = integral[high] - base;
      if (top * start.mean_bound * bound_slack < search.best) continue;  // the cheaper bound first
      if (window_value(top, scale[low - i]) * bound_slack < search.best) continue;
      for (std::size_t j = low; j <= high; ++j) search.consider(i, j);
    }
  };
  const auto larger_bound = [](const StartBound& left, const StartBound& right) {
    return left.bound > right.bound || (left.bound == right.bound && left.start < right.start);
  };
  // max_element keeps the first of equal bounds.
  const auto first = static_cast<std::size_t>(std::max_element(bounds.begin(), bounds.end()) - bounds.begin());
  if (!(bounds[first] > 0.0)) return search.result(interval, start_time);
  search_from(start_bounds.at(first, interval));
  std::vector<StartBound> candidates;
  for (std::size_t i = 0; i < bounds.size(); ++i)
    if (i != first && bounds[i] * bound_slack >= search.best) candidates.push_back(start_bounds.at(i, interval));
  std::sort(candidates.begin(), candidates.end(), larger_bound);
  for (const StartBound& start : candidates) {
    if (start.bound * bound_slack < search.best) break;
    search_from(start);
  }
  return search.result(interval, start_time);
}

HeadInjuryCriterion hic15(const std::vector<double>& acceleration_g, double interval, double start_time) {
  return head_injury_criterion(acceleration_g, interval, start_time, 0.015);
}

HeadInjuryCriterion hic36(const std::vector<double>& acceleration_g, double interval, double start_time) {
  return head_injury_criterion(acceleration_g, interval, start_time, 0.036);
}

double severity_index(const std::vector<double>& acceleration_g, double interval) {
  check_interval(interval);
  const std::vector<double> a = clipped_at_zero(acceleration_g);
  double sum = 0.0;
  for (std::size_t k = 1; k < a.size(); ++k) {
    const double left = a[k - 1] * power_1_5(a[k - 1]), right = a[k] * power_1_5(a[k]);
    sum += 0.5 * (left + right);
  }
  return sum * interval;
}

std::size_t three_ms_clip_window_samples(double interval, double duration) {
  check_interval(interval);
  check_duration(duration, "clip duration");
  const double intervals = std::ceil(duration / interval * (1.0 - quotient_tolerance));
  return 1 + static_cast<std::size_t>(std::max(intervals, 1.0));
}

namespace {

// The clipped samples of a clip, after checking that the channel spans at least `duration`.
std::vector<double> clip_samples(const std::vector<double>& acceleration_g, double interval, double duration) {
  const std::size_t samples = three_ms_clip_window_samples(interval, duration);
  if (acceleration_g.size() < samples)
    throw std::invalid_argument("injury criteria: a 3 ms clip over " + std::to_string(duration) + " s needs " +
                                std::to_string(samples) + " samples at this interval, the channel has " +
                                std::to_string(acceleration_g.size()));
  return clipped_at_zero(acceleration_g);
}

// Measure of {t : a(t) >= level} (or > level when `strictly`) for the linear interpolant of the samples.
double time_at_level(const std::vector<double>& a, double interval, double level, bool strictly) {
  double time = 0.0;
  for (std::size_t k = 1; k < a.size(); ++k) {
    const double low = std::min(a[k - 1], a[k]), high = std::max(a[k - 1], a[k]);
    if (strictly ? low > level : low >= level)
      time += interval;
    else if (high > level)
      time += interval * (high - level) / (high - low);
  }
  return time;
}

} // namespace

// The time at or above L, tau(L), is non-increasing and affine between consecutive sample values
// (its breakpoints are segment ends); a binary search over the sorted sample values finds the
// bracket [b, b'] with tau(b) >= duration > tau(b'), then the affine piece on (b, b'] is solved.
// "Held" means tau >= duration within the relative 1e-9 of three_ms_clip_window_samples, so that a
// run of 31 samples at 10 kHz (30 summed intervals, a few ulps off 3 ms) holds its level exactly as
// it does for three_ms_clip_single.
double three_ms_clip(const std::vector<double>& acceleration_g, double interval, double duration) {
  const std::vector<double> a = clip_samples(acceleration_g, interval, duration);
  const double held_time = duration * (1.0 - quotient_tolerance);
  std::vector<double> levels = a;
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  // tau(levels[0]) is the whole channel, >= duration by clip_samples; find the last level still held.
  std::size_t held = 0, not_held = levels.size();
  while (not_held - held > 1) {
    const std::size_t middle = held + (not_held - held) / 2;
    if (time_at_level(a, interval, levels[middle], false) >= held_time)
      held = middle;
    else
      not_held = middle;
  }
  if (not_held == levels.size()) return levels[held];
  const double low = levels[held], high = levels[not_held];
  const double above_low = time_at_level(a, interval, low, true);  // tau just above `low`
  const double at_high = time_at_level(a, interval, high, false);
  if (above_low < held_time) return low;
  const double level = low + (above_low - duration) / (above_low - at_high) * (high - low);
  return std::clamp(level, low, high);
}

// Sliding-window minimum over w samples (a monotone deque), maximised over the window positions.
double three_ms_clip_single(const std::vector<double>& acceleration_g, double interval, double duration) {
  const std::vector<double> a = clip_samples(acceleration_g, interval, duration);
  const std::size_t width = three_ms_clip_window_samples(interval, duration);
  std::vector<std::size_t> deque(a.size());
  std::size_t front = 0, back = 0;
  double clip = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    while (back > front && a[deque[back - 1]] >= a[k]) --back;
    deque[back++] = k;
    if (deque[front] + width <= k) ++front;
    if (k + 1 >= width) clip = std::max(clip, a[deque[front]]);
  }
  return clip;
}

} // namespace cvs
