#include "pipeline/run/curve_source.hpp"

#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/run/results_export.hpp"
#include "pipeline/run/results_file.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <system_error>

namespace cvs {

namespace {

namespace fs = std::filesystem;

CurveSource::Kind kind_of(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) return CurveSource::Kind::iso_mme;
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension == ".h5" || extension == ".hdf5" ? CurveSource::Kind::results : CurveSource::Kind::csv;
}

std::string lowercase_text(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// The channel `selector` names: its ISO code (any case), its name (exactly, else in any case), or its number.
const MeasuredChannel* selected_channel(const MeasuredDataset& dataset, const std::string& selector) {
  for (const auto& channel : dataset.channels)
    if (!channel.iso_code.empty() && lowercase_text(channel.iso_code) == lowercase_text(selector)) return &channel;
  for (const auto& channel : dataset.channels)
    if (channel.name == selector) return &channel;
  for (const auto& channel : dataset.channels)
    if (lowercase_text(channel.name) == lowercase_text(selector)) return &channel;
  if (!selector.empty() && std::all_of(selector.begin(), selector.end(), [](unsigned char c) { return std::isdigit(c); }) &&
      selector.size() <= 6) {
    const std::size_t number = std::stoul(selector);
    if (number >= 1 && number <= dataset.channels.size()) return &dataset.channels[number - 1];
  }
  return nullptr;
}

} // namespace

CurveSource parse_curve_source(const std::string& text) {
  std::error_code error;
  CurveSource source;
  if (fs::exists(text, error)) {
    source.path = text;
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0 || !fs::exists(text.substr(0, colon), error))
      throw std::runtime_error(text + ": no such file or folder (a curve is FILE.csv, an ISO-MME folder or FILE.h5, then :CHANNEL)");
    source.path = text.substr(0, colon);
    source.selector = text.substr(colon + 1);
    if (source.selector.empty()) throw std::runtime_error(text + ": nothing after the ':' (a channel's ISO code, name or number)");
  }
  source.kind = kind_of(source.path);
  return source;
}

MeasuredDataset read_curve_source(const std::string& text, const CsvReadOptions& options) {
  const CurveSource source = parse_curve_source(text);
  MeasuredDataset dataset = source.kind == CurveSource::Kind::iso_mme   ? read_iso_mme(source.path)
                            : source.kind == CurveSource::Kind::results ? results_as_dataset(read_results_file(source.path), source.path.string())
                                                                        : read_measured_csv(source.path, options);
  if (source.selector.empty()) return dataset;
  const MeasuredChannel* channel = selected_channel(dataset, source.selector);
  if (!channel) {
    std::string there;
    for (std::size_t k = 0; k < dataset.channels.size() && k < 12; ++k) {
      const MeasuredChannel& c = dataset.channels[k];
      there += (k ? ", " : "") + std::to_string(k + 1) + " " + (c.iso_code.empty() ? c.name : c.iso_code + " (" + c.name + ")");
    }
    if (dataset.channels.size() > 12) there += ", ...";
    throw std::runtime_error(text + ": no channel \"" + source.selector + "\" (its channels: " + (there.empty() ? "none" : there) + ")");
  }
  MeasuredChannel picked = *channel;
  dataset.channels = {std::move(picked)};
  return dataset;
}

} // namespace cvs
