// The model of measured data: curves (channels) of a test, with their units, time base, filter
// class and provenance, and single measured numbers (scalars) such as the report's surviving values.
// Units are the project's names (see pipeline/measured_units.hpp); values are kept in that unit.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace cvs {

// One measured curve.
struct MeasuredChannel {
  std::string name;
  std::string iso_code; // 16-character ISO-MME channel code where one applies, else empty
  std::string unit;     // project unit name, e.g. "m/s^2", "g", "N-m", "deg"
  double sampling_interval = std::numeric_limits<double>::quiet_NaN(); // s; NaN if not uniform/unknown
  double first_time = std::numeric_limits<double>::quiet_NaN();        // s, time of sample 0
  std::vector<double> time;   // s, one per value; empty means implicit: first_time + i * sampling_interval
  std::vector<double> values; // in `unit`; NaN where a sample is missing
  std::string filter_class;   // "CFC1000", "CFC600", "CFC180", "CFC60", ..., "none", or "unknown"
  std::string source;         // provenance text (ISO-MME "Data source", or the file and column)
  std::map<std::string, std::string> attributes; // format-specific header fields as read (e.g. the original unit)
  std::string text_encoding;  // what its file was read as (pipeline/measured/measured_text decode_text)
};

// One measured number.
struct MeasuredScalar {
  std::string name;
  double value = 0.0;
  std::string unit;                                           // project unit name
  double uncertainty = std::numeric_limits<double>::quiet_NaN(); // same unit; NaN if unknown
  std::string source;                                         // provenance text
};

// The channels of one test, with its test-level attributes (e.g. ISO-MME .mme fields).
struct MeasuredDataset {
  std::string test_name;
  std::map<std::string, std::string> attributes; // repeated keys are joined with '\n'
  std::string text_encoding;                     // of its test-level file (ISO-MME: the .mme)
  std::vector<MeasuredChannel> channels;
};

// The times of a channel's samples, s: its explicit time, else t_i = first_time + i * sampling_interval.
inline std::vector<double> sample_times(const MeasuredChannel& channel) {
  if (!channel.time.empty()) return channel.time;
  std::vector<double> times(channel.values.size());
  for (std::size_t i = 0; i < times.size(); ++i)
    times[i] = channel.first_time + static_cast<double>(i) * channel.sampling_interval;
  return times;
}

} // namespace cvs
