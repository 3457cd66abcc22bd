#include "pipeline/run/case_scalars.hpp"
#include "pipeline/case/case_fields.hpp"
#include "pipeline/metrics/injury_criteria.hpp"
#include "pipeline/units/measured_units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace cvs {

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// The injury criteria's sampling: 10 kHz (SAE J211's usual rate for head accelerations).
constexpr double injury_interval = 1e-4;

bool is_injury_statistic(ScalarRequest::Statistic statistic) {
  using Statistic = ScalarRequest::Statistic;
  return statistic == Statistic::hic || statistic == Statistic::hic15 || statistic == Statistic::hic36 ||
         statistic == Statistic::severity_index;
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

std::string time_text(const ScalarTime& time, const char* fallback) {
  switch (time.kind) {
    case ScalarTime::Kind::none: return fallback;
    case ScalarTime::Kind::seconds: return number_text(time.seconds) + " s";
    case ScalarTime::Kind::scalar: return time.scalar;
  }
  return fallback;
}

std::string composed_description(const ScalarRequest& request) {
  using Statistic = ScalarRequest::Statistic;
  if (request.statistic == Statistic::value_at)
    return "value of " + request.channel + " at " + time_text(request.at, "?");
  const char* what = request.statistic == Statistic::min           ? "minimum of "
                     : request.statistic == Statistic::max         ? "maximum of "
                     : request.statistic == Statistic::time_of_min ? "time of the minimum of "
                     : request.statistic == Statistic::frequency   ? "frequency of the oscillation of "
                     : request.statistic == Statistic::peak_ratio  ? "mean ratio of successive peaks of "
                     : request.statistic == Statistic::hic         ? "HIC (no window limit) of "
                     : request.statistic == Statistic::hic15       ? "HIC15 of "
                     : request.statistic == Statistic::hic36       ? "HIC36 of "
                     : request.statistic == Statistic::severity_index ? "severity index of "
                                                                   : "time of the maximum of ";
  return what + request.channel + " from " + time_text(request.from, "the start") + " to " +
         time_text(request.to, "the end");
}

// Linear interpolation of a sampled channel (times increasing); held at the ends.
double interpolate(const std::vector<double>& time, const std::vector<double>& values, double t) {
  const auto after = std::upper_bound(time.begin(), time.end(), t);
  if (after == time.begin()) return values.front();
  if (after == time.end()) return values.back();
  const std::size_t k = static_cast<std::size_t>(after - time.begin()), i = k - 1;
  const double span = time[k] - time[i];
  if (!(span > 0.0)) return values[k];
  const double fraction = (t - time[i]) / span;
  return values[i] + fraction * (values[k] - values[i]);
}

class Evaluation {
 public:
  Evaluation(const ScalarRequest& request, Results& results) : request_(request), results_(results) {}

  Scalar run() {
    using Statistic = ScalarRequest::Statistic;
    const bool is_time = request_.statistic == Statistic::time_of_min || request_.statistic == Statistic::time_of_max;
    Scalar scalar;
    scalar.name = request_.name;
    scalar.description = request_.description.empty() ? composed_description(request_) : request_.description;
    scalar.value = not_a_number;
    const Channel* channel = results_.find_channel(request_.channel);
    scalar.unit = is_time ? "s" : request_.statistic == Statistic::frequency ? "Hz"
                            : request_.statistic == Statistic::peak_ratio || is_injury_statistic(request_.statistic) ? "1"
                            : channel ? channel->unit : "";
    if (!channel) return failed(scalar, "no channel " + quoted(request_.channel) + " in the results");
    const std::vector<double>& time = results_.time;
    if (time.empty()) return failed(scalar, "the results hold no samples");
    if (channel->values.size() != time.size())
      return failed(scalar, "channel " + quoted(request_.channel) + " has " + std::to_string(channel->values.size()) +
                                " values for " + std::to_string(time.size()) + " samples");
    const double first = time.front(), last = time.back();
    const double tolerance = 1e-9 * std::max(1.0, std::abs(last - first));

    if (request_.statistic == Statistic::value_at) {
      const auto at = resolve(request_.at, "at", first);
      if (!at) return failed(scalar, why_);
      if (*at < first - tolerance || *at > last + tolerance)
        return failed(scalar, "\"at\" " + number_text(*at) + " s is outside the sampled time " + number_text(first) +
                                  " to " + number_text(last) + " s");
      scalar.value = interpolate(time, channel->values, std::clamp(*at, first, last));
      return scalar;
    }

    const auto from = resolve(request_.from, "from", first);
    if (!from) return failed(scalar, why_);
    const auto to = resolve(request_.to, "to", last);
    if (!to) return failed(scalar, why_);
    if (*to < *from)
      return failed(scalar, "the window ends (" + number_text(*to) + " s) before it starts (" + number_text(*from) + " s)");
    if (*from > last + tolerance || *to < first - tolerance)
      return failed(scalar, "the window " + number_text(*from) + " to " + number_text(*to) +
                                " s lies outside the sampled time " + number_text(first) + " to " + number_text(last) + " s");
    const double start = std::clamp(*from, first, last), end = std::clamp(*to, first, last);

    if (request_.statistic == Statistic::frequency || request_.statistic == Statistic::peak_ratio)
      return oscillation(scalar, *channel, start, end);
    if (is_injury_statistic(request_.statistic)) return injury(scalar, *channel, start, end);

    // The interpolated start, every sample strictly inside, the interpolated end; NaNs skipped.
    const bool want_max = request_.statistic == Statistic::max || request_.statistic == Statistic::time_of_max;
    bool found = false;
    double best_value = 0.0, best_time = 0.0;
    auto consider = [&](double t, double value) {
      if (std::isnan(value)) return;
      if (!found || (want_max ? value > best_value : value < best_value)) {
        found = true;
        best_value = value;
        best_time = t;
      }
    };
    consider(start, interpolate(time, channel->values, start));
    for (std::size_t i = 0; i < time.size(); ++i)
      if (time[i] > start && time[i] < end) consider(time[i], channel->values[i]);
    consider(end, interpolate(time, channel->values, end));
    if (!found) return failed(scalar, "channel " + quoted(request_.channel) + " has no numbers in the window");
    scalar.value = is_time ? best_time : best_value;
    return scalar;
  }

 private:
  // HIC or severity index of the channel in g, resampled at injury_interval from `start` to `end`.
  Scalar injury(Scalar scalar, const Channel& channel, double start, double end) {
    const auto unit = find_measured_unit(channel.unit);
    if (!unit || unit->dimension != Dimension::acceleration)
      return failed(scalar, "channel " + quoted(request_.channel) + " is in " + quoted(channel.unit) +
                                ", not an acceleration (g or m/s^2)");
    const double factor = unit->si_per_unit / 9.80665;
    const std::size_t intervals = static_cast<std::size_t>(std::floor((end - start) / injury_interval + 1e-9));
    if (intervals < 1) return failed(scalar, "the window is shorter than one 0.1 ms sample");
    std::vector<double> g(intervals + 1);
    for (std::size_t k = 0; k <= intervals; ++k) {
      g[k] = factor * interpolate(results_.time, channel.values, start + k * injury_interval);
      if (!std::isfinite(g[k])) return failed(scalar, "channel " + quoted(request_.channel) + " is not finite in the window");
    }
    using Statistic = ScalarRequest::Statistic;
    switch (request_.statistic) {
      case Statistic::hic: scalar.value = head_injury_criterion(g, injury_interval, start, intervals * injury_interval).value; break;
      case Statistic::hic15: scalar.value = hic15(g, injury_interval, start).value; break;
      case Statistic::hic36: scalar.value = hic36(g, injury_interval, start).value; break;
      default: scalar.value = severity_index(g, injury_interval); break;
    }
    return scalar;
  }

  // Frequency from upward zero crossings (interpolated), peak ratio from successive extremes.
  Scalar oscillation(Scalar scalar, const Channel& channel, double start, double end) {
    const std::vector<double>& time = results_.time;
    const std::vector<double>& values = channel.values;
    std::vector<double> crossings, extremes;
    for (std::size_t i = 1; i < time.size(); ++i) {
      if (time[i - 1] < start || time[i] > end || std::isnan(values[i - 1]) || std::isnan(values[i])) continue;
      if (values[i - 1] < 0.0 && values[i] >= 0.0)
        crossings.push_back(time[i - 1] + (0.0 - values[i - 1]) / (values[i] - values[i - 1]) * (time[i] - time[i - 1]));
      if (i + 1 < time.size() && time[i + 1] <= end && !std::isnan(values[i + 1])) {
        const double before = values[i - 1], here = values[i], after = values[i + 1];
        if ((here > before && here >= after) || (here < before && here <= after)) extremes.push_back(std::abs(here));
      }
    }
    if (request_.statistic == ScalarRequest::Statistic::frequency) {
      if (crossings.size() < 2) return failed(scalar, "fewer than two upward zero crossings in the window");
      scalar.value = (crossings.size() - 1) / (crossings.back() - crossings.front());
      return scalar;
    }
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 1; k < extremes.size(); ++k)
      if (extremes[k] > 0.0) {
        sum += extremes[k - 1] / extremes[k];
        ++count;
      }
    if (count == 0) return failed(scalar, "fewer than two peaks in the window");
    scalar.value = sum / count;
    return scalar;
  }

  // The time a reference stands for, in s; nullopt (with why_) when it cannot be had.
  std::optional<double> resolve(const ScalarTime& reference, const char* key, double fallback) {
    switch (reference.kind) {
      case ScalarTime::Kind::none: return fallback;
      case ScalarTime::Kind::seconds: return reference.seconds;
      case ScalarTime::Kind::scalar: break;
    }
    const auto found = std::find_if(results_.scalars.begin(), results_.scalars.end(),
                                    [&](const Scalar& s) { return s.name == reference.scalar; });
    const std::string prefix = quoted(key) + " refers to scalar " + quoted(reference.scalar);
    if (found == results_.scalars.end()) {
      why_ = prefix + ", which the results do not hold";
      return std::nullopt;
    }
    if (!std::isfinite(found->value)) {
      why_ = prefix + ", which is " + number_text(found->value);
      return std::nullopt;
    }
    if (found->value < 0.0) {
      why_ = prefix + ", which is " + number_text(found->value) + " (negative: the event did not happen in the run)";
      return std::nullopt;
    }
    return found->value;
  }

  Scalar failed(Scalar scalar, const std::string& why) {
    results_.messages.push_back("case scalar " + quoted(request_.name) + ": " + why + "; its value is NaN");
    scalar.value = not_a_number;
    return scalar;
  }

  const ScalarRequest& request_;
  Results& results_;
  std::string why_;
};

} // namespace

void compute_scalars(const std::vector<ScalarRequest>& requests, Results& results) {
  for (const ScalarRequest& request : requests) {
    const bool taken = std::any_of(results.scalars.begin(), results.scalars.end(),
                                   [&](const Scalar& s) { return s.name == request.name; });
    if (taken) {
      results.messages.push_back("case scalar " + quoted(request.name) +
                                 ": the results already hold a scalar of this name; the case scalar is left out");
      continue;
    }
    Scalar scalar = Evaluation(request, results).run();
    results.scalars.push_back(std::move(scalar));
  }
}

} // namespace cvs
