// Reading an ISO-MME 1.6 test folder (pipeline/measured/iso_mme.hpp).
#include "pipeline/measured/iso_mme.hpp"

#include "pipeline/measured/iso_mme_format.hpp"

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
  std::string encoding;            // what the file was read as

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
  DecodedText decoded = read_text_decoded(path);
  file.encoding = std::move(decoded.encoding);
  const std::vector<std::string> lines = split_lines(decoded.text);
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
  channel.text_encoding = file.encoding;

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
  constexpr const char* folder = "ISO-MME test folder";
  if (!fs::is_directory(directory, error)) throw MeasuredDataError(directory, 0, folder, "not a directory");
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(directory, error))
    if (entry.is_regular_file() && lowercase(entry.path().extension().string()) == ".mme") found.push_back(entry.path());
  if (found.empty()) throw MeasuredDataError(directory, 0, folder, "no <test>.mme file");
  if (found.size() > 1) {
    std::sort(found.begin(), found.end());
    throw MeasuredDataError(directory, 0, folder,
                            "more than one .mme file (" + found[0].filename().string() + ", " + found[1].filename().string() + ", ...)");
  }
  return found.front();
}

} // namespace

MeasuredDataset read_iso_mme(const std::filesystem::path& directory) {
  const fs::path mme_path = find_mme_file(directory);
  MeasuredDataset dataset;
  dataset.test_name = mme_path.stem().string();
  const KeyFile mme = parse_key_file(mme_path, false);
  dataset.attributes = mme.attributes();
  dataset.text_encoding = mme.encoding;

  // The Channel/ folder and its index <test>.chn, named when missing.
  const fs::path channel_directory = entry_in(directory, "Channel");
  std::error_code error;
  if (!fs::is_directory(channel_directory, error))
    throw MeasuredDataError(directory, 0, "ISO-MME test folder",
                            "no Channel/ folder (it holds the index " + dataset.test_name + ".chn and the channels' data files)");
  const fs::path chn_path = entry_in(channel_directory, dataset.test_name + ".chn");
  if (!fs::is_regular_file(chn_path, error))
    throw MeasuredDataError(directory, 0, "ISO-MME test folder",
                            "no Channel/" + dataset.test_name + ".chn (the index of the test's channels, named after its " +
                                mme_path.filename().string() + ")");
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
    if (!fs::is_regular_file(data_path, error))
      chn.fail(entry.field->line, entry.field->key, "data file " + data_path.string() + " not found");
    channels.push_back(read_channel_file(data_path, entry.code, is_no_value(entry.name) ? "" : entry.name));
  }
  resolve_explicit_times(channels);
  for (auto& entry : channels) dataset.channels.push_back(std::move(entry.channel));
  return dataset;
}

} // namespace cvs
