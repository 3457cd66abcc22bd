#include "pipeline/diagnosis/diagnosis_channels.hpp"

#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/metrics/curve_score.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/units/measured_units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cvs {

namespace {

// "CFC180" -> 180; anything else 0.
double filter_class_number(const std::string& filter_class) {
  if (filter_class.rfind("CFC", 0) != 0) return 0.0;
  try {
    return std::stod(filter_class.substr(3));
  } catch (const std::exception&) {
    return 0.0;
  }
}

std::optional<DiagnosisChannel> pair(const MeasuredChannel& measured, const Channel& simulated, const Results& results,
                                     const std::string& source, double cfc_override, double from, double to,
                                     double weight) {
  const auto simulated_unit = find_measured_unit(simulated.unit), measured_unit = find_measured_unit(measured.unit);
  if (simulated_unit && measured_unit && simulated_unit->dimension != measured_unit->dimension)
    throw std::runtime_error(source + ": unit " + measured.unit + " does not measure what " + simulated.name + " (" +
                             simulated.unit + ") does");
  DiagnosisChannel channel;
  channel.name = simulated.name;
  channel.unit = simulated.unit;
  channel.measured_source = source;
  channel.cfc = cfc_override > 0.0 ? cfc_override : filter_class_number(measured.filter_class);
  channel.weight = weight;
  const Signal curve = signal_of(measured);
  const double factor = si_per_unit_or_one(measured.unit) / si_per_unit_or_one(simulated.unit);
  const double start = std::max(results.time.front(), from);
  const double end = to > from ? std::min(results.time.back(), to) : results.time.back();
  for (std::size_t k = 0; k < curve.time.size(); ++k)
    if (curve.time[k] >= start - 1e-12 && curve.time[k] <= end + 1e-12) {
      channel.measured.time.push_back(curve.time[k]);
      channel.measured.values.push_back(curve.values[k] * factor);
    }
  if (channel.measured.time.size() < 16) return std::nullopt;
  // A comparison's class that the lab did not apply filters the measured curve too (as validate does).
  const double recorded = filter_class_number(measured.filter_class);
  if (cfc_override > 0.0 && std::abs(recorded - cfc_override) > 1e-9) channel.measured = cfc_filter(channel.measured, cfc_override);
  channel.scale = 0.0;
  for (double value : channel.measured.values) channel.scale = std::max(channel.scale, std::abs(value));
  if (!(channel.scale > 0.0)) channel.scale = 1.0;
  return channel;
}

} // namespace

std::vector<DiagnosisChannel> diagnosis_channels(const LoadedCase& loaded, const Results& baseline,
                                                 const std::optional<std::filesystem::path>& measured_directory) {
  std::vector<DiagnosisChannel> channels;
  if (measured_directory) {
    const MeasuredDataset dataset = read_iso_mme(*measured_directory);
    for (const MeasuredChannel& measured : dataset.channels) {
      const Channel* simulated = baseline.find_channel(measured.name);
      if (!simulated) continue;
      auto channel = pair(measured, *simulated, baseline, measured_directory->string() + " : " + measured.name, 0.0,
                          0.0, 0.0, 1.0);
      if (channel) channels.push_back(std::move(*channel));
    }
  } else {
    for (const CurveComparisonRequest& request : loaded.comparisons) {
      if (!request.time_zero.empty()) continue; // shifted comparisons are left to validate
      const Channel* simulated = baseline.find_channel(request.channel);
      if (!simulated) continue;
      const MeasuredDataset dataset = std::filesystem::is_directory(request.measured) ? read_iso_mme(request.measured)
                                                                                      : read_measured_csv(request.measured);
      for (const MeasuredChannel& measured : dataset.channels)
        if (measured.name == request.measured_channel || measured.iso_code == request.measured_channel) {
          auto channel = pair(measured, *simulated, baseline, request.measured.string() + " : " + measured.name,
                              request.cfc, request.from, request.to, request.weight);
          if (channel) channels.push_back(std::move(*channel));
          break;
        }
    }
  }
  if (channels.empty())
    throw std::runtime_error(measured_directory ? measured_directory->string() + ": no measured channel is named as a channel of the case"
                                                : loaded.file.string() + ": the case compares no curve with measurements (give --measured DIR)");
  return channels;
}

Signal simulated_on_measured_samples(const DiagnosisChannel& channel, const Results& results) {
  const Channel* simulated = results.find_channel(channel.name);
  if (!simulated) throw std::runtime_error("the results have no channel " + channel.name);
  const std::vector<double>& time = results.time;
  const std::vector<double>& values = simulated->values;
  if (time.size() < 2 || channel.measured.time.front() < time.front() - 1e-9 || channel.measured.time.back() > time.back() + 1e-9)
    throw std::runtime_error("the run does not cover the measured window of " + channel.name);
  Signal curve = interpolated_at({time, values}, channel.measured.time);
  if (channel.cfc > 0.0) curve = cfc_filter(curve, channel.cfc);
  return curve;
}

} // namespace cvs
