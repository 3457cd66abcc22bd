#include "pipeline/run/results_export.hpp"

#include "pipeline/json/case_error.hpp"
#include "pipeline/signal/signal.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <limits>

namespace cvs {

ChannelCodes read_channel_codes(const std::filesystem::path& file) {
  std::ifstream stream(file);
  if (!stream) throw CaseError(file, "", "cannot read file");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(stream);
  } catch (const nlohmann::json::parse_error& error) {
    throw CaseError(file, "", std::string("not JSON: ") + error.what());
  }
  if (!document.is_object() || !document.contains("codes") || !document["codes"].is_object())
    throw CaseError(file, "/codes", "expected an object of channel name -> ISO/TS 13499 code");
  ChannelCodes codes;
  for (const auto& [name, code] : document["codes"].items()) {
    // RFC 6901: "~" and "/" in a name escaped.
    std::string pointer = "/codes/";
    for (const char c : name) pointer += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    const std::string text = code.is_string() ? code.get<std::string>() : std::string();
    const bool valid = text.size() == 16 && std::all_of(text.begin(), text.end(), [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); });
    if (!valid) throw CaseError(file, pointer, "expected a 16-character code of upper-case letters and digits");
    codes[name] = text;
  }
  return codes;
}

MeasuredDataset results_as_dataset(const Results& results, const std::string& source, const ChannelCodes& codes) {
  MeasuredDataset dataset;
  dataset.test_name = results.case_name;
  dataset.attributes["Title"] = "Simulation of " + results.case_name + " (cvs-validate)";
  dataset.attributes["Data source"] = "calculated";
  const double interval = uniform_interval(results.time).value_or(std::numeric_limits<double>::quiet_NaN());
  for (const Channel& result : results.channels) {
    MeasuredChannel channel;
    channel.name = result.name;
    if (const auto code = codes.find(result.name); code != codes.end()) channel.iso_code = code->second;
    channel.unit = result.unit;
    channel.time = results.time;
    channel.first_time = results.time.empty() ? channel.first_time : results.time.front();
    channel.sampling_interval = interval;
    channel.values = result.values;
    channel.filter_class = "none";
    channel.source = source + " " + result.name;
    dataset.channels.push_back(std::move(channel));
  }
  return dataset;
}

} // namespace cvs
