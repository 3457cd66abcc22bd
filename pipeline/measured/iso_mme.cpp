#include "pipeline/measured/iso_mme.hpp"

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

namespace fs = std::filesystem;

constexpr std::string_view no_value = "NOVALUE";
constexpr std::size_t key_width = 28; // keys are padded to this many characters before the ':'
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Header keys of a channel file that the reader interprets and the writer regenerates.
namespace key {
constexpr const char* code = "Channel code";
constexpr const char* name = "Name of the channel";
constexpr const char* unit = "Unit";
constexpr const char* sampling_interval = "Sampling interval";
constexpr const char* first_time = "Time of first sample";
constexpr const char* samples = "Number of samples";
constexpr const char* reference = "Reference channel";
constexpr const char* reference_name = "Reference channel name";
constexpr const char* frequency_class = "Channel frequency class";
constexpr const char* data_source = "Data source";
constexpr const char* data_status = "Data status";
constexpr const char* maximum = "First global maximum value";
constexpr const char* maximum_time = "Time of maximum value";
constexpr const char* minimum = "First global minimum value";
constexpr const char* minimum_time = "Time of minimum value";
constexpr const char* edition = "Data format edition number";
constexpr const char* instrumentation = "Instrumentation standard";
constexpr const char* channel_count = "Number of channels";
constexpr const char* channel_entry_prefix = "Name of channel ";
} // namespace key

bool is_no_value(std::string_view value) { return trim_blanks(value) == no_value; }

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// ---- reading ----------------------------------------------------------------------------------

// One "Key :value" line.
struct HeaderField {
  std::string key;
  std::string value;
  std::size_t line = 0;
};

// One value line after a channel's header.
struct SampleLine {
  std::string text;
  std::size_t line = 0;
};

// A parsed ISO-MME text file: its header fields in order (repeats kept) and, for a channel file,
// its value lines.
struct KeyFile {
  fs::path path;
  std::vector<HeaderField> fields;
  std::vector<SampleLine> samples;
  std::size_t header_end_line = 1; // the first line after the header

  const HeaderField* find(std::string_view name) const {
    for (const auto& field : fields)
      if (field.key == name) return &field;
    return nullptr;
  }
  // The field, or nullptr when it is absent or NOVALUE.
  const HeaderField* find_value(std::string_view name) const {
    const HeaderField* field = find(name);
    return field && !is_no_value(field->value) ? field : nullptr;
  }
  [[noreturn]] void fail(std::size_t line, const std::string& field, const std::string& message) const {
    throw MeasuredDataError(path, line, field, message);
  }
  const HeaderField& require(const std::string& name) const {
    const HeaderField* field = find(name);
    if (!field) fail(header_end_line, name, "missing mandatory key");
    return *field;
  }
  // The fields as attributes; repeated keys are joined with '\n'.
  std::map<std::string, std::string> attributes() const {
    std::map<std::string, std::string> map;
    for (const auto& field : fields) {
      auto [place, inserted] = map.emplace(field.key, field.value);
      if (!inserted) place->second += "\n" + field.value;
    }
    return map;
  }
};

// Parses header lines ("Key :value", split at the first ':', blanks trimmed; blank lines skipped)
// and, when `with_samples`, the value lines from the first line without a ':' on.
KeyFile parse_key_file(const fs::path& path, bool with_samples) {
  KeyFile file;
  file.path = path;
  const std::vector<std::string> lines = split_lines(read_text_as_utf8(path));
  std::size_t index = 0;
  for (; index < lines.size(); ++index) {
    const std::string& line = lines[index];
    if (trim_blanks(line).empty()) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      if (with_samples) break;
      file.fail(index + 1, std::string(trim_blanks(line)), "expected \"Key :value\"");
    }
    file.fields.push_back({std::string(trim_blanks(std::string_view(line).substr(0, colon))),
                           std::string(trim_blanks(std::string_view(line).substr(colon + 1))), index + 1});
  }
  file.header_end_line = index + 1;
  for (; index < lines.size(); ++index) file.samples.push_back({lines[index], index + 1});
  while (!file.samples.empty() && trim_blanks(file.samples.back().text).empty()) file.samples.pop_back();
  return file;
}

// A header value as a number; NOVALUE and text are errors.
double number_field(const KeyFile& file, const HeaderField& field) {
  const auto value = parse_decimal(field.value);
  if (!value) file.fail(field.line, field.key, "expected a number, got \"" + field.value + "\"");
  return *value;
}

// "Number of samples": a whole number >= 0.
std::size_t count_field(const KeyFile& file, const HeaderField& field) {
  const auto value = parse_decimal(field.value);
  if (!value || *value < 0 || *value != std::floor(*value) || *value > 1e12)
    file.fail(field.line, field.key, "expected a whole number >= 0, got \"" + field.value + "\"");
  return static_cast<std::size_t>(*value);
}

// The project unit for the "Unit" field.
MeasuredUnit unit_field(const KeyFile& file, const HeaderField& field) {
  const auto unit = find_measured_unit(field.value);
  if (!unit) file.fail(field.line, field.key, "unknown unit \"" + field.value + "\" (" + known_measured_units_text() + ")");
  return *unit;
}

// The filter class from "Channel frequency class" (a number, or NOVALUE), else from the code's
// 16th character (0 unfiltered, A-D CFC1000/600/180/60, P prefiltered only), else "unknown".
std::string filter_class_of(const KeyFile& file, const std::string& iso_code) {
  if (const HeaderField* field = file.find_value(key::frequency_class)) {
    std::string text(trim_blanks(field->value));
    if (lowercase(text).rfind("cfc", 0) == 0) text = text.substr(3);
    const auto value = parse_decimal(text);
    if (!value || !(*value >= 0))
      file.fail(field->line, field->key, "expected a CFC number (e.g. 1000) or NOVALUE, got \"" + field->value + "\"");
    return *value == 0 ? "none" : "CFC" + format_decimal(*value);
  }
  if (iso_code.size() == 16) {
    switch (iso_code[15]) {
      case '0':
      case 'P': return "none";
      case 'A': return "CFC1000";
      case 'B': return "CFC600";
      case 'C': return "CFC180";
      case 'D': return "CFC60";
      default: break;
    }
  }
  return "unknown";
}

// How a channel file gives its time.
enum class TimeBase { implicit, explicit_reference, own_values };

// A channel file read, with its time still to be resolved when it is explicit.
struct ChannelFile {
  KeyFile file;
  MeasuredChannel channel;
  MeasuredUnit unit;
  TimeBase base = TimeBase::implicit;
  std::optional<HeaderField> reference; // "Reference channel name" of an explicit channel
};

ChannelFile read_channel_file(const fs::path& path, const std::string& listed_code, const std::string& listed_name) {
  ChannelFile result;
  result.file = parse_key_file(path, true);
  const KeyFile& file = result.file;
  MeasuredChannel& channel = result.channel;
  channel.attributes = file.attributes();

  const HeaderField* code = file.find_value(key::code);
  const std::string code_text = code ? code->value : (is_no_value(listed_code) ? "" : listed_code);
  if (code_text.size() == 16) channel.iso_code = code_text;
  if (const HeaderField* name = file.find_value(key::name)) channel.name = name->value;
  else if (!listed_name.empty()) channel.name = listed_name;
  else channel.name = code_text;
  if (const HeaderField* source = file.find_value(key::data_source)) channel.source = source->value;
  channel.filter_class = filter_class_of(file, channel.iso_code);

  result.unit = unit_field(file, file.require(key::unit));
  channel.unit = result.unit.name;

  const HeaderField& samples = file.require(key::samples);
  const std::size_t count = count_field(file, samples);
  if (count != file.samples.size())
    file.fail(samples.line, samples.key,
              "header says " + std::to_string(count) + ", the file has " + std::to_string(file.samples.size()) + " values");
  channel.values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const SampleLine& sample = file.samples[i];
    if (is_no_value(sample.text)) {
      channel.values.push_back(nan);
      continue;
    }
    const auto value = parse_decimal(sample.text);
    if (!value)
      file.fail(sample.line, "sample " + std::to_string(i),
                "expected a number or NOVALUE, got \"" + std::string(trim_blanks(sample.text)) + "\"");
    channel.values.push_back(*value);
  }

  // Time base: "Reference channel" implicit/explicit; absent or NOVALUE means implicit, or a time
  // channel (own values) when there is no sampling interval and the unit is a time.
  const HeaderField* reference = file.find_value(key::reference);
  const std::string reference_kind = reference ? lowercase(reference->value) : "";
  if (reference && reference_kind != "implicit" && reference_kind != "explicit")
    file.fail(reference->line, reference->key, "expected implicit or explicit, got \"" + reference->value + "\"");
  if (reference_kind == "explicit") {
    result.base = TimeBase::explicit_reference;
    if (const HeaderField* name = file.find_value(key::reference_name)) result.reference = *name;
    if (!result.reference) {
      const HeaderField* absent = file.find(key::reference_name);
      file.fail(absent ? absent->line : file.header_end_line, key::reference_name,
                absent ? "expected the code or name of the time channel, got NOVALUE" : "missing mandatory key (explicit time)");
    }
  } else if (!reference && !file.find_value(key::sampling_interval) && result.unit.dimension == Dimension::time) {
    result.base = TimeBase::own_values;
  } else {
    result.base = TimeBase::implicit;
  }

  if (const HeaderField* interval = file.find_value(key::sampling_interval))
    channel.sampling_interval = number_field(file, *interval);
  if (const HeaderField* first = file.find_value(key::first_time)) channel.first_time = number_field(file, *first);

  if (result.base == TimeBase::implicit) {
    const HeaderField& interval = file.require(key::sampling_interval);
    const HeaderField& first = file.require(key::first_time);
    channel.sampling_interval = number_field(file, interval);
    channel.first_time = number_field(file, first);
    if (!(channel.sampling_interval > 0.0) || !std::isfinite(channel.sampling_interval))
      file.fail(interval.line, interval.key, "expected a positive number, got \"" + interval.value + "\"");
    if (!std::isfinite(channel.first_time))
      file.fail(first.line, first.key, "expected a finite number, got \"" + first.value + "\"");
    channel.time = sample_times(channel); // t_i = t0 + i * dt, i = 0 .. n-1
  } else if (result.base == TimeBase::own_values) {
    for (std::size_t i = 0; i < count; ++i) {
      if (std::isnan(channel.values[i]))
        file.fail(file.samples[i].line, "sample " + std::to_string(i), "a time channel cannot have missing values");
      channel.time.push_back(channel.values[i] * result.unit.si_per_unit);
    }
  }
  if (!channel.time.empty() && std::isnan(channel.first_time)) channel.first_time = channel.time.front();
  return result;
}

// Resolves explicit times through the named reference channel (by code first, then by name).
void resolve_explicit_times(std::vector<ChannelFile>& channels) {
  for (auto& entry : channels) {
    if (entry.base != TimeBase::explicit_reference) continue;
    const HeaderField& reference = *entry.reference;
    const ChannelFile* target = nullptr;
    for (const auto& other : channels) {
      const HeaderField* code = other.file.find_value(key::code);
      if (&other != &entry && code && code->value == reference.value) {
        target = &other;
        break;
      }
    }
    for (const auto& other : channels) {
      if (target) break;
      if (&other != &entry && other.channel.name == reference.value) target = &other;
    }
    if (!target) entry.file.fail(reference.line, reference.key, "no channel of this test has the code or name \"" + reference.value + "\"");
    if (target->unit.dimension != Dimension::time)
      entry.file.fail(reference.line, reference.key,
                      "the reference channel \"" + reference.value + "\" is not a time (its unit is " + target->unit.name + ")");
    if (target->channel.values.size() != entry.channel.values.size())
      entry.file.fail(reference.line, reference.key,
                      "the reference channel \"" + reference.value + "\" has " + std::to_string(target->channel.values.size()) +
                          " samples, this channel " + std::to_string(entry.channel.values.size()));
    MeasuredChannel& channel = entry.channel;
    channel.time.clear();
    for (double value : target->channel.values) {
      if (std::isnan(value))
        entry.file.fail(reference.line, reference.key, "the reference channel \"" + reference.value + "\" has missing values");
      channel.time.push_back(value * target->unit.si_per_unit);
    }
    if (!channel.time.empty() && !entry.file.find_value(key::first_time)) channel.first_time = channel.time.front();
  }
}

// `name` in `directory`, matched case-insensitively when the exact spelling is absent.
fs::path entry_in(const fs::path& directory, const std::string& name) {
  fs::path exact = directory / name;
  std::error_code error;
  if (fs::exists(exact, error)) return exact;
  const std::string wanted = lowercase(name);
  for (const auto& entry : fs::directory_iterator(directory, error))
    if (lowercase(entry.path().filename().string()) == wanted) return entry.path();
  return exact;
}

// The single <test>.mme of a test folder.
fs::path find_mme_file(const fs::path& directory) {
  std::error_code error;
  if (!fs::is_directory(directory, error)) throw std::runtime_error(directory.string() + ": not a directory (an ISO-MME test folder)");
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(directory, error))
    if (entry.is_regular_file() && lowercase(entry.path().extension().string()) == ".mme") found.push_back(entry.path());
  if (found.empty()) throw std::runtime_error(directory.string() + ": no <test>.mme file (an ISO-MME test folder)");
  if (found.size() > 1) {
    std::sort(found.begin(), found.end());
    throw std::runtime_error(directory.string() + ": more than one .mme file (" + found[0].filename().string() + ", " +
                             found[1].filename().string() + ", ...)");
  }
  return found.front();
}

std::string three_digits(std::size_t number) {
  std::string text = std::to_string(number);
  return std::string(text.size() < 3 ? 3 - text.size() : 0, '0') + text;
}

// ---- writing ----------------------------------------------------------------------------------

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

MeasuredDataset read_iso_mme(const std::filesystem::path& directory) {
  const fs::path mme_path = find_mme_file(directory);
  MeasuredDataset dataset;
  dataset.test_name = mme_path.stem().string();
  const KeyFile mme = parse_key_file(mme_path, false);
  dataset.attributes = mme.attributes();

  const fs::path channel_directory = entry_in(directory, "Channel");
  const fs::path chn_path = entry_in(channel_directory, dataset.test_name + ".chn");
  const KeyFile chn = parse_key_file(chn_path, false);
  const HeaderField& count_entry = chn.require(key::channel_count);
  const std::size_t count = count_field(chn, count_entry);

  // "Name of channel 001 :<code> / <name>" entries; every other .chn field joins the test's attributes.
  struct ListedChannel {
    std::size_t number;
    std::string code, name;
    const HeaderField* field;
  };
  std::vector<ListedChannel> listed;
  for (const auto& field : chn.fields) {
    if (field.key.rfind(key::channel_entry_prefix, 0) != 0) {
      if (field.key != key::channel_count) {
        auto [place, inserted] = dataset.attributes.emplace(field.key, field.value);
        if (!inserted) place->second += "\n" + field.value;
      }
      continue;
    }
    const auto number = parse_decimal(field.key.substr(std::string_view(key::channel_entry_prefix).size()));
    if (!number || *number < 1 || *number != std::floor(*number) || *number > 999)
      chn.fail(field.line, field.key, "expected a channel number from 001 to 999");
    const auto slash = field.value.find('/');
    ListedChannel entry{static_cast<std::size_t>(*number), "", "", &field};
    if (slash == std::string::npos) {
      entry.name = field.value;
    } else {
      entry.code = std::string(trim_blanks(std::string_view(field.value).substr(0, slash)));
      entry.name = std::string(trim_blanks(std::string_view(field.value).substr(slash + 1)));
    }
    for (const auto& other : listed)
      if (other.number == entry.number) chn.fail(field.line, field.key, "channel listed twice");
    listed.push_back(std::move(entry));
  }
  if (listed.size() != count)
    chn.fail(count_entry.line, count_entry.key,
             "says " + std::to_string(count) + ", the file lists " + std::to_string(listed.size()) + " channels");
  std::sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) { return a.number < b.number; });

  std::vector<ChannelFile> channels;
  for (const auto& entry : listed) {
    const fs::path data_path = entry_in(channel_directory, dataset.test_name + "." + three_digits(entry.number));
    std::error_code error;
    if (!fs::is_regular_file(data_path, error))
      chn.fail(entry.field->line, entry.field->key, "data file " + data_path.string() + " not found");
    channels.push_back(read_channel_file(data_path, entry.code, is_no_value(entry.name) ? "" : entry.name));
  }
  resolve_explicit_times(channels);
  for (auto& entry : channels) dataset.channels.push_back(std::move(entry.channel));
  return dataset;
}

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
