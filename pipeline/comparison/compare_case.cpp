#include "pipeline/comparison/compare_case.hpp"
#include "pipeline/comparison/curve_residual.hpp"

#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/metrics/replicate_corridor.hpp"
#include "pipeline/units/measured_units.hpp"

#include "pipeline/joined_names.hpp"

#include <algorithm>
#include <tuple>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

namespace cvs {

namespace {

// Measured datasets are read once per run, whatever the number of cases using them.
const MeasuredDataset& measured_dataset(const std::filesystem::path& path) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, MeasuredDataset> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto found = cache.find(path);
  if (found != cache.end()) return found->second;
  MeasuredDataset dataset = std::filesystem::is_directory(path) ? read_iso_mme(path) : read_measured_csv(path);
  return cache.emplace(path, std::move(dataset)).first->second;
}

// The channel of `dataset` with this name or ISO-MME code; null when there is none.
const MeasuredChannel* find_measured_channel(const MeasuredDataset& dataset, const std::string& name) {
  for (const auto& channel : dataset.channels)
    if (channel.name == name || (!channel.iso_code.empty() && channel.iso_code == name)) return &channel;
  return nullptr;
}

const MeasuredChannel& measured_channel(const MeasuredDataset& dataset, const std::string& name, const std::filesystem::path& path) {
  if (const MeasuredChannel* channel = find_measured_channel(dataset, name)) return *channel;
  throw std::runtime_error(path.string() + ": no channel " + name);
}

double scalar_named(const Results& results, const std::string& name) {
  if (const Scalar* scalar = results.find_scalar(name)) return scalar->value;
  throw std::runtime_error("no scalar " + name + " in the results");
}

// Whether the measured channel's recorded filter class is "CFC<cfc>".
bool already_filtered_at(const MeasuredChannel& channel, double cfc) {
  if (channel.filter_class.rfind("CFC", 0) != 0) return false;
  try {
    return std::abs(std::stod(channel.filter_class.substr(3)) - cfc) < 1e-9;
  } catch (const std::exception&) {
    return false;
  }
}

// The factor taking values in `unit` into `target`; throws when the two measure different quantities.
double conversion_factor(const std::string& unit, const std::string& target) {
  const auto unit_found = find_measured_unit(unit), target_found = find_measured_unit(target);
  if (unit_found && target_found && unit_found->dimension != target_found->dimension)
    throw std::runtime_error("units " + target + " and " + unit + " do not measure the same quantity");
  return si_per_unit_or_one(unit) / si_per_unit_or_one(target);
}

// The abscissa the comparison is plotted against: the simulated channel at the simulated curve's
// times (its time zero applied), and the measured source's channel `measured_against`, in the
// simulated abscissa's unit, at the measured curve's times; when the source has no such channel,
// the simulated abscissa at the measured curve's times stands in. Neither is filtered.
void fill_abscissa(const CurveComparisonRequest& request, const Channel& simulated_abscissa,
                   const std::vector<double>& simulated_times, const MeasuredDataset& measured_data,
                   CurveComparison& comparison) {
  const Signal simulated{simulated_times, simulated_abscissa.values};
  comparison.simulated_against = interpolated_at(simulated, comparison.simulated.time);
  const std::string measured_name = request.measured_against.empty() ? request.against : request.measured_against;
  const MeasuredChannel* measured = find_measured_channel(measured_data, measured_name);
  if (!measured) {
    comparison.measured_against_simulated = true;
    comparison.against_source = "simulated " + request.against + " (" + request.measured.string() + " has no channel " +
                                measured_name + ")";
    comparison.measured_against = interpolated_at(simulated, comparison.measured.time);
    return;
  }
  comparison.against_source = request.measured.string() + " : " + measured_name;
  Signal abscissa = signal_of(*measured);
  const double factor = conversion_factor(measured->unit, simulated_abscissa.unit);
  for (double& value : abscissa.values) value *= factor;
  comparison.measured_against = interpolated_at(abscissa, comparison.measured.time);
}

Signal window_of(const Signal& signal, double from, double to) {
  Signal window;
  for (std::size_t k = 0; k < signal.time.size(); ++k)
    if (signal.time[k] >= from - 1e-12 && (to <= from || signal.time[k] <= to + 1e-12)) {
      window.time.push_back(signal.time[k]);
      window.values.push_back(signal.values[k]);
    }
  return window;
}

// The base interval of a comparison: ISO/TS 18571's 10 kHz, unless the record is longer than 20 s
// (a static test sampled at 10 Hz over minutes, where 10 kHz would invent samples by the
// million): then the measured rate, or 200,000 samples over the record if that is coarser.
double base_interval_for(const Signal& test) {
  const double duration = test.time.size() > 1 ? test.time.back() - test.time.front() : 0.0;
  const double measured_interval = test.time.size() > 1 ? duration / static_cast<double>(test.time.size() - 1) : 0.0;
  constexpr double iso_interval = 1e-4, longest_base = 2e5;
  return duration / iso_interval > longest_base ? std::max({iso_interval, measured_interval, duration / longest_base})
                                                : iso_interval;
}

// One measured test's curve in `unit`, with the channel it came from.
struct MeasuredTest {
  const MeasuredDataset* dataset = nullptr;
  const MeasuredChannel* channel = nullptr;
  Signal curve;
};

MeasuredTest measured_test(const std::filesystem::path& path, const std::string& channel_name, const std::string& unit) {
  MeasuredTest test;
  test.dataset = &measured_dataset(path);
  test.channel = &measured_channel(*test.dataset, channel_name, path);
  const double factor = conversion_factor(test.channel->unit, unit);
  test.curve = signal_of(*test.channel);
  for (double& value : test.curve.values) value *= factor;
  return test;
}

// A measured test on the base it shares with the simulated curve, filtered at `cfc` unless the
// lab already filtered it at that class (ISO-MME records it): it is not filtered twice.
Signal measured_on_base(const MeasuredTest& test, const Signal& simulated, double interval, double cfc) {
  Signal base = common_base(test.curve, simulated, interval);
  if (cfc > 0.0 && !already_filtered_at(*test.channel, cfc)) base = cfc_filter(base, cfc);
  return base;
}

// The replicate tests' mean as the measured curve, each test with its own rating, their spread
// and the corridor rating widened by it; `simulated_base` is the filtered simulated curve.
void compare_with_replicates(const CurveComparisonRequest& request, const std::string& unit, const Signal& simulated,
                             const Signal& simulated_base, double interval, CurveComparison& comparison) {
  std::vector<Signal> tests;
  for (const auto& path : request.replicate_tests)
    tests.push_back(measured_on_base(measured_test(path, request.measured_channel, unit), simulated, interval, request.cfc));
  const ReplicateCorridor corridor = replicate_corridor(tests, interval);
  comparison.measured = window_of(corridor.mean, request.from, request.to);
  comparison.simulated = window_of(interpolated_at(simulated_base, corridor.mean.time), request.from, request.to);
  comparison.spread = window_of(Signal{corridor.mean.time, corridor.spread}, request.from, request.to).values;
  for (std::size_t i = 0; i < corridor.tests.size(); ++i) {
    ReplicateCurve replicate;
    replicate.source = request.replicate_tests[i].string() + " : " + request.measured_channel;
    replicate.measured = window_of(corridor.tests[i], request.from, request.to);
    replicate.score = score_curves(replicate.measured, comparison.simulated, interval);
    comparison.replicates.push_back(std::move(replicate));
  }
  comparison.spread_corridor_rating = spread_corridor_rating(comparison.measured.values, comparison.spread, comparison.simulated.values);
}

CurveComparison compare_curve(const CurveComparisonRequest& request, const Results& results) {
  CurveComparison comparison;
  comparison.channel = request.channel;
  comparison.measured_source = request.measured.string() + " : " + request.measured_channel;
  if (!request.replicate_tests.empty())
    comparison.measured_source = "the mean of " + std::to_string(request.replicate_tests.size()) + " replicate tests : " + request.measured_channel;
  comparison.cfc = request.cfc;
  comparison.weight = request.weight;
  comparison.against = request.against;
  try {
    const Channel* simulated_channel = results.find_channel(request.channel);
    if (!simulated_channel) throw std::runtime_error("the results have no channel " + request.channel);
    comparison.unit = simulated_channel->unit;
    // The abscissa of the plots, when the case names one, must be simulated too.
    const Channel* simulated_abscissa = nullptr;
    if (!request.against.empty()) {
      simulated_abscissa = results.find_channel(request.against);
      if (!simulated_abscissa)
        throw std::runtime_error("the results have no channel " + request.against + " to plot " + request.channel + " against");
      comparison.against_unit = simulated_abscissa->unit;
    }
    const MeasuredTest test = measured_test(request.measured, request.measured_channel, simulated_channel->unit);
    Signal simulated{results.time, simulated_channel->values};
    if (!request.time_zero.empty()) {
      const double zero = scalar_named(results, request.time_zero);
      if (!(zero >= 0.0)) throw std::runtime_error("time zero " + request.time_zero + " did not happen in the run");
      for (double& t : simulated.time) t -= zero;
    }
    // Both curves on the common base, filtered there with the same class (the simulated one as
    // the lab filtered the test), then windowed.
    const double base_interval = base_interval_for(test.curve);
    // With replicates the simulated curve is filtered over its whole range, then taken at the
    // times every test shares with it.
    Signal simulated_base = request.replicate_tests.empty()
                                ? common_base(simulated, test.curve, base_interval)
                                : resample(simulated, simulated.time.front(), simulated.time.back(), base_interval);
    if (request.cfc > 0.0) simulated_base = cfc_filter(simulated_base, request.cfc);
    if (request.replicate_tests.empty()) {
      comparison.measured = window_of(measured_on_base(test, simulated, base_interval, request.cfc), request.from, request.to);
      comparison.simulated = window_of(simulated_base, request.from, request.to);
    } else {
      compare_with_replicates(request, simulated_channel->unit, simulated, simulated_base, base_interval, comparison);
    }
    add_residual_and_corridors(comparison);
    if (simulated_abscissa) fill_abscissa(request, *simulated_abscissa, simulated.time, *test.dataset, comparison);
    comparison.score = score_curves(comparison.measured, comparison.simulated, base_interval);
  } catch (const std::exception& error) {
    comparison.error = error.what();
  }
  return comparison;
}

ScalarComparison compare_scalar(const ScalarComparisonRequest& request, const Results& results) {
  ScalarComparison comparison;
  comparison.name = request.scalar;
  comparison.measured_source = request.measured.string() + " : " + request.measured_scalar;
  comparison.uncertainty = std::numeric_limits<double>::quiet_NaN();
  try {
    const Scalar* simulated = results.find_scalar(request.scalar);
    if (!simulated) throw std::runtime_error("the results have no scalar " + request.scalar);
    const std::vector<MeasuredScalar> measured = read_measured_scalars(request.measured);
    // A measured value in the simulated scalar's unit, with its uncertainty.
    const auto measured_value = [&](const std::string& name) {
      const auto found = std::find_if(measured.begin(), measured.end(), [&](const MeasuredScalar& m) { return m.name == name; });
      if (found == measured.end()) throw std::runtime_error(request.measured.string() + ": no scalar " + name);
      const double factor = si_per_unit_or_one(found->unit) / si_per_unit_or_one(simulated->unit);
      return std::pair{found->value * factor, found->uncertainty * factor};
    };
    comparison.unit = simulated->unit;
    comparison.simulated = simulated->value;
    std::tie(comparison.measured, comparison.uncertainty) = measured_value(request.measured_scalar);
    if (!request.replicate_scalars.empty()) {
      // Replicates: their mean, and their sample standard deviation as its uncertainty.
      for (const auto& name : request.replicate_scalars) comparison.replicate_values.push_back(measured_value(name).first);
      std::tie(comparison.measured, comparison.uncertainty) = mean_and_sample_deviation(comparison.replicate_values);
      comparison.measured_source = request.measured.string() + " : the mean of " + joined(request.replicate_scalars);
    }
    comparison.relative_error = (comparison.simulated - comparison.measured) / std::abs(comparison.measured);
  } catch (const std::exception& error) {
    comparison.error = error.what();
  }
  return comparison;
}

// The simulated channel `name` over the results' time; throws naming it (and `role`) when the
// results lack it or its samples do not match the times.
Signal simulated_curve(const Results& results, const std::string& name, const std::string& role, std::string& unit) {
  const Channel* channel = results.find_channel(name);
  if (!channel) throw std::runtime_error("the results have no channel " + name + role);
  if (channel->values.size() != results.time.size())
    throw std::runtime_error("channel " + name + " has " + std::to_string(channel->values.size()) + " samples for " +
                             std::to_string(results.time.size()) + " times");
  unit = channel->unit;
  return {results.time, channel->values};
}

CurvePlot curve_plot(const PlotRequest& request, const Results& results) {
  CurvePlot plot;
  plot.channel = request.channel;
  plot.against = request.against;
  try {
    Signal curve = simulated_curve(results, request.channel, "", plot.unit);
    if (!request.against.empty())
      plot.abscissa = simulated_curve(results, request.against, " to plot " + request.channel + " against",
                                      plot.against_unit);
    plot.curve = std::move(curve);
  } catch (const std::exception& error) {
    plot.abscissa = {};
    plot.error = error.what();
  }
  return plot;
}

} // namespace

std::vector<CurvePlot> curve_plots(const std::vector<PlotRequest>& requests, const Results& results) {
  std::vector<CurvePlot> plots;
  plots.reserve(requests.size());
  for (const auto& request : requests) plots.push_back(curve_plot(request, results));
  return plots;
}

void compare_with_measurements(const LoadedCase& loaded, const Results& results, CaseValidation& validation) {
  for (const auto& request : loaded.comparisons) validation.curves.push_back(compare_curve(request, results));
  for (const auto& request : loaded.scalar_comparisons) validation.scalars.push_back(compare_scalar(request, results));
  for (const auto& name : loaded.injury_channels) {
    const Channel* channel = results.find_channel(name);
    if (!channel) {
      validation.warnings.push_back("injury criteria: the results have no channel " + name);
      continue;
    }
    // To g whatever the channel's unit.
    Signal curve{results.time, channel->values};
    const double factor = si_per_unit_or_one(channel->unit) / 9.80665;
    for (double& value : curve.values) value *= factor;
    validation.injuries.push_back({name, injury_summary(curve)});
  }
  validation.plots = curve_plots(loaded.plots, results);
}

} // namespace cvs
