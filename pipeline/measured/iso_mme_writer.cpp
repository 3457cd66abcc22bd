// Writing an ISO-MME 1.6 test folder (pipeline/measured/iso_mme.hpp), whole or not at all.
#include "pipeline/measured/iso_mme.hpp"

#include "pipeline/measured/iso_mme_format.hpp"

#include "pipeline/files/atomic_file.hpp"

#include "pipeline/measured/measured_data_error.hpp"
#include "pipeline/measured/measured_text.hpp"
#include "pipeline/signal/signal.hpp"
#include "pipeline/units/measured_units.hpp"


#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace cvs {

namespace {

using namespace iso_mme_format;

// One "Key<padded>:value" line; multi-line values (repeated keys) become one line per part.
void append_field(std::string& text, const std::string& name, const std::string& value) {
  if (name.empty() || name.find_first_of(":\r\n") != std::string::npos)
    throw std::invalid_argument("ISO-MME key \"" + name + "\" is empty or holds ':' or a line break");
  std::size_t start = 0;
  while (true) {
    const std::size_t end = value.find('\n', start);
    std::string part = value.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part.find('\r') != std::string::npos)
      throw std::invalid_argument("ISO-MME value of \"" + name + "\" holds a carriage return");
    text += name;
    if (name.size() < key_width) text.append(key_width - name.size(), ' ');
    text += ":" + part + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

void require_single_line(const std::string& what, const std::string& value) {
  if (value.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument(what + " \"" + value + "\" holds a line break");
}

std::string number_or_no_value(double value) { return std::isnan(value) ? std::string(no_value) : format_decimal(value); }

// True if every times[i] is the declared t0 + i * dt to within a millionth of a step.
bool matches_declared_base(const std::vector<double>& times, double t0, double dt) {
  if (!std::isfinite(t0) || !std::isfinite(dt) || !(dt > 0.0)) return false;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (!(std::abs(times[i] - (t0 + static_cast<double>(i) * dt)) <= 1e-6 * dt)) return false;
  return true;
}

// True if two time vectors agree to within 1e-9 of their magnitude.
bool same_times(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  double scale = 0.0;
  for (double t : a) scale = std::max(scale, std::abs(t));
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::abs(a[i] - b[i]) <= 1e-9 * scale)) return false;
  return true;
}

MeasuredUnit unit_for_writing(const MeasuredChannel& channel) {
  const auto unit = measured_unit_named(channel.unit);
  if (!unit)
    throw std::invalid_argument("channel \"" + channel.name + "\": unknown unit \"" + channel.unit + "\" (" +
                                known_measured_units_text() + ")");
  return *unit;
}

// True if the channel's values, in its time unit, are its own times (a time channel).
bool is_time_channel(const MeasuredChannel& channel) {
  const auto unit = measured_unit_named(channel.unit);
  if (!unit || unit->dimension != Dimension::time || channel.time.size() != channel.values.size()) return false;
  std::vector<double> times;
  for (double value : channel.values) times.push_back(value * unit->si_per_unit);
  return !channel.time.empty() && same_times(times, channel.time);
}

// How one channel is written.
struct PlannedChannel {
  const MeasuredChannel* channel = nullptr;
  TimeBase base = TimeBase::implicit;
  double first_time = nan;
  double sampling_interval = nan;
  std::size_t reference = 0; // index into the plan, for explicit time
};

// The "Channel code" written for a channel: its ISO code, else the code it was read with, else NOVALUE.
std::string code_text(const MeasuredChannel& channel) {
  if (!channel.iso_code.empty()) return channel.iso_code;
  const auto code = channel.attributes.find(key::code);
  if (code != channel.attributes.end() && !is_no_value(code->second) && !trim_blanks(code->second).empty())
    return std::string(trim_blanks(code->second));
  return std::string(no_value);
}

// The label another channel uses to refer to `channel`: its code, else its name.
std::string reference_label(const MeasuredChannel& channel) {
  const std::string code = code_text(channel);
  return code != no_value ? code : channel.name;
}

// Decides each channel's time base; explicit channels without a matching time channel in the
// dataset get a generated one, kept alive in `generated`.
std::vector<PlannedChannel> plan_channels(const MeasuredDataset& dataset, std::deque<MeasuredChannel>& generated) {
  std::vector<PlannedChannel> plan;
  for (const auto& channel : dataset.channels) plan.push_back({&channel});
  const std::size_t given = plan.size();
  for (std::size_t i = 0; i < given; ++i) {
    PlannedChannel& entry = plan[i];
    const MeasuredChannel& channel = *entry.channel;
    if (!channel.time.empty() && channel.time.size() != channel.values.size())
      throw std::invalid_argument("channel \"" + channel.name + "\": " + std::to_string(channel.values.size()) + " values but " +
                                  std::to_string(channel.time.size()) + " times");
    if (channel.time.empty()) {
      if (!(channel.sampling_interval > 0.0) || !std::isfinite(channel.sampling_interval) || !std::isfinite(channel.first_time))
        throw std::invalid_argument("channel \"" + channel.name +
                                    "\": implicit time needs a finite first_time and a positive sampling_interval");
      entry.first_time = channel.first_time;
      entry.sampling_interval = channel.sampling_interval;
    } else if (matches_declared_base(channel.time, channel.first_time, channel.sampling_interval)) {
      entry.first_time = channel.first_time;
      entry.sampling_interval = channel.sampling_interval;
    } else if (is_time_channel(channel)) {
      entry.base = TimeBase::own_values;
    } else if (const auto interval = uniform_interval(channel.time)) {
      entry.first_time = channel.time.front();
      entry.sampling_interval = *interval;
    } else {
      entry.base = TimeBase::explicit_reference;
    }
  }
  for (std::size_t i = 0; i < given; ++i) {
    PlannedChannel& entry = plan[i];
    if (entry.base != TimeBase::explicit_reference) continue;
    const MeasuredChannel& channel = *entry.channel;
    // A time channel with the same times, preferring the one the channel already refers to.
    const auto named = channel.attributes.find(key::reference_name);
    std::optional<std::size_t> match;
    for (std::size_t j = 0; j < plan.size(); ++j) {
      if (plan[j].base != TimeBase::own_values || !same_times(plan[j].channel->time, channel.time)) continue;
      const bool preferred = named != channel.attributes.end() && reference_label(*plan[j].channel) == named->second;
      if (!match || preferred) match = j;
      if (preferred) break;
    }
    if (!match) {
      MeasuredChannel time_channel;
      time_channel.name = "Time reference " + std::to_string(generated.size() + 1);
      time_channel.unit = "s";
      time_channel.time = channel.time;
      time_channel.values = channel.time;
      time_channel.filter_class = "none";
      time_channel.source = "calculated";
      generated.push_back(std::move(time_channel));
      plan.push_back({&generated.back(), TimeBase::own_values});
      match = plan.size() - 1;
    }
    plan[i].reference = *match;
  }
  // The reader resolves a reference by code, then by name: each label must name one channel.
  for (const auto& entry : plan) {
    if (entry.base != TimeBase::explicit_reference) continue;
    const std::string label = reference_label(*plan[entry.reference].channel);
    std::size_t named = 0;
    for (const auto& other : plan)
      if (code_text(*other.channel) == label || other.channel->name == label) ++named;
    if (named != 1)
      throw std::invalid_argument("channel \"" + entry.channel->name + "\": its time channel \"" + label +
                                  "\" is not the only channel with that code or name");
  }
  return plan;
}

std::string channel_file_text(const std::vector<PlannedChannel>& plan, std::size_t index) {
  const PlannedChannel& entry = plan[index];
  const MeasuredChannel& channel = *entry.channel;
  const MeasuredUnit unit = unit_for_writing(channel);
  require_single_line("channel name", channel.name);
  require_single_line("channel \"" + channel.name + "\" source", channel.source);
  const std::vector<double> times = sample_times(channel);

  // The unit as read when it still means this unit, else the ISO-MME spelling.
  std::string unit_text = unit.iso_mme;
  const auto original_unit = channel.attributes.find(key::unit);
  if (original_unit != channel.attributes.end()) {
    const auto original = find_measured_unit(original_unit->second);
    if (original && original->name == unit.name) unit_text = std::string(trim_blanks(original_unit->second));
  }
  std::string frequency_class(no_value);
  if (channel.filter_class.rfind("CFC", 0) == 0 && parse_decimal(channel.filter_class.substr(3)))
    frequency_class = channel.filter_class.substr(3);

  // First global maximum and minimum, and their times.
  std::optional<std::size_t> maximum, minimum;
  for (std::size_t i = 0; i < channel.values.size(); ++i) {
    const double value = channel.values[i];
    if (std::isnan(value)) continue;
    if (!std::isfinite(value))
      throw std::invalid_argument("channel \"" + channel.name + "\": sample " + std::to_string(i) + " is not finite");
    if (!maximum || value > channel.values[*maximum]) maximum = i;
    if (!minimum || value < channel.values[*minimum]) minimum = i;
  }

  std::string text;
  append_field(text, key::code, code_text(channel));
  append_field(text, key::name, channel.name.empty() ? std::string(no_value) : channel.name);
  if (entry.base == TimeBase::implicit) {
    append_field(text, key::reference, "implicit");
    append_field(text, key::reference_name, std::string(no_value));
  } else if (entry.base == TimeBase::explicit_reference) {
    append_field(text, key::reference, "explicit");
    append_field(text, key::reference_name, reference_label(*plan[entry.reference].channel));
  }
  append_field(text, key::data_source, channel.source.empty() ? std::string(no_value) : channel.source);
  append_field(text, key::frequency_class, frequency_class);
  append_field(text, key::unit, unit_text);
  if (entry.base == TimeBase::implicit) append_field(text, key::sampling_interval, format_decimal(entry.sampling_interval));
  else if (entry.base == TimeBase::explicit_reference) append_field(text, key::sampling_interval, std::string(no_value));
  const double first_time = entry.base == TimeBase::implicit ? entry.first_time : (times.empty() ? nan : times.front());
  append_field(text, key::first_time, number_or_no_value(first_time));
  append_field(text, key::samples, std::to_string(channel.values.size()));
  append_field(text, key::maximum, maximum ? format_decimal(channel.values[*maximum]) : std::string(no_value));
  append_field(text, key::maximum_time, maximum ? number_or_no_value(times[*maximum]) : std::string(no_value));
  append_field(text, key::minimum, minimum ? format_decimal(channel.values[*minimum]) : std::string(no_value));
  append_field(text, key::minimum_time, minimum ? number_or_no_value(times[*minimum]) : std::string(no_value));
  const auto status = channel.attributes.find(key::data_status);
  append_field(text, key::data_status, status != channel.attributes.end() ? status->second : std::string(no_value));

  // Every other header field as read.
  static const std::set<std::string> regenerated{key::code,         key::name,         key::reference,       key::reference_name,
                                                 key::data_source,  key::frequency_class, key::unit,        key::sampling_interval,
                                                 key::first_time,   key::samples,      key::maximum,         key::maximum_time,
                                                 key::minimum,      key::minimum_time, key::data_status};
  for (const auto& [name, value] : channel.attributes)
    if (!regenerated.count(name)) append_field(text, name, value);

  for (double value : channel.values) text += number_or_no_value(value) + "\n";
  return text;
}

std::string mme_file_text(const MeasuredDataset& dataset) {
  std::string text;
  const auto edition = dataset.attributes.find(key::edition);
  append_field(text, key::edition, edition != dataset.attributes.end() ? edition->second : "1.6");
  for (const auto& [name, value] : dataset.attributes)
    if (name != key::edition && name != key::instrumentation) append_field(text, name, value);
  return text;
}

std::string chn_file_text(const MeasuredDataset& dataset, const std::vector<PlannedChannel>& plan) {
  std::string text;
  const auto standard = dataset.attributes.find(key::instrumentation);
  append_field(text, key::instrumentation, standard != dataset.attributes.end() ? standard->second : std::string(no_value));
  append_field(text, key::channel_count, std::to_string(plan.size()));
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const MeasuredChannel& channel = *plan[i].channel;
    append_field(text, key::channel_entry_prefix + three_digits(i + 1), code_text(channel) + " / " + channel.name);
  }
  return text;
}

void write_plain_file(const fs::path& file, const std::string& text) {
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  stream << text;
  stream.flush();
  if (!stream) throw std::runtime_error(file.string() + ": cannot write file");
}

} // namespace

void write_iso_mme(const MeasuredDataset& dataset, const std::filesystem::path& directory) {
  const std::string& test = dataset.test_name;
  if (test.empty() || test == "." || test == ".." || test.find_first_of("/\\:\r\n") != std::string::npos)
    throw std::invalid_argument("ISO-MME test name \"" + test + "\" is empty or not a file name");
  std::deque<MeasuredChannel> generated;
  const std::vector<PlannedChannel> plan = plan_channels(dataset, generated);
  if (plan.size() > 999) throw std::invalid_argument("ISO-MME holds at most 999 channels, the dataset has " + std::to_string(plan.size()));

  // Compose every file first, so that an unwritable dataset leaves the disk untouched.
  const std::string mme_text = mme_file_text(dataset);
  const std::string chn_text = chn_file_text(dataset, plan);
  std::vector<std::string> channel_texts;
  for (std::size_t i = 0; i < plan.size(); ++i) channel_texts.push_back(channel_file_text(plan, i));

  replace_directory_atomically(directory, [&](const fs::path& temporary) {
    fs::create_directories(temporary / "Channel");
    write_plain_file(temporary / (test + ".mme"), mme_text);
    write_plain_file(temporary / "Channel" / (test + ".chn"), chn_text);
    for (std::size_t i = 0; i < plan.size(); ++i)
      write_plain_file(temporary / "Channel" / (test + "." + three_digits(i + 1)), channel_texts[i]);
  });
}

} // namespace cvs
