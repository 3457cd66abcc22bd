#include "pipeline/diagnosis/synthesize.hpp"

#include "pipeline/diagnosis/parameter_corrections.hpp"

#include "core/simulate.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/case/effect_loader.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/json/json_reader.hpp"
#include "pipeline/diagnosis/lab_sensor_model.hpp"
#include "pipeline/measured/measured_channel.hpp"
#include "pipeline/measured/measured_text.hpp"
#include "pipeline/units/measured_units.hpp"
#include "pipeline/version.hpp"

#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>

namespace cvs {

namespace {

json read_json_file(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw CaseError(file, "", "cannot read file");
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad()) throw CaseError(file, "", "cannot read file");
  return parse_json_text(text.str(), file);
}

// The truth file's parts, checked.
struct Truth {
  json effects = json::array();
  json parameters = json::array(); // parameter corrections (pipeline/diagnosis/parameter_corrections)
  LabSensorModel sensor;
};

Truth read_truth(const std::filesystem::path& file) {
  auto owner = std::make_shared<JsonFile>();
  owner->path = file;
  owner->document = read_json_file(file);
  const JsonValue root({JsonLayer{&owner->document, owner, "", false}});
  const JsonObject top = root.object();
  top.allow_only({"notes", "effects", "parameters", "sensor"});
  if (const auto notes = top.find("notes")) notes->check_notes();
  Truth truth;
  if (const auto effects = top.find("effects")) {
    if (!effects->raw().is_array()) effects->fail("expected an array");
    truth.effects = effects->raw();
  }
  if (const auto parameters = top.find("parameters")) truth.parameters = parameters->raw();
  truth.sensor = read_lab_sensor_model(top.at("sensor").raw(), file, "/sensor");
  return truth;
}

std::string filter_class_text(double cfc) { return cfc > 0.0 ? "CFC" + format_decimal(cfc) : "none"; }

} // namespace

SynthesisResult synthesize(const std::filesystem::path& case_file, const std::filesystem::path& truth_file,
                           const std::filesystem::path& out_directory) {
  const Truth truth = read_truth(truth_file);
  LoadedCase loaded = load_case(case_file);
  enable_effects(loaded, truth.effects, truth_file, loaded.units, "/effects");
  // A model value off, or the recorder's trigger delayed.
  const double delay =
      apply_adjustments(loaded.model, read_corrections(loaded.model, truth.parameters, truth_file, "/parameters", loaded.units));

  Results results = simulate(loaded.model);
  delay_channels(results, delay);
  SynthesisResult synthesis;
  synthesis.directory = out_directory;
  synthesis.warnings = loaded.warnings;
  synthesis.warnings.insert(synthesis.warnings.end(), results.messages.begin(), results.messages.end());

  // Every channel the sensor names must be simulated.
  for (const auto& [name, sensor] : truth.sensor.channels)
    if (!results.find_channel(name))
      throw CaseError(truth_file, child_pointer("/sensor/channels", name),
                      "the case " + case_file.string() + " has no channel \"" + name + "\"");

  const std::string source = "synthetic (cvs synthesize of " + case_file.generic_string() + ")";
  MeasuredDataset dataset;
  dataset.test_name = loaded.name;
  dataset.attributes["Title"] = "synthetic data made by cvs synthesize";
  dataset.attributes["Comments"] =
      "synthetic data made by cvs synthesize from the case " + case_file.generic_string() + ", code " + code_version();
  dataset.attributes["Laboratory name"] = "synthetic";

  Signal simulated;
  simulated.time = results.time;
  for (const auto& channel : results.channels) {
    const auto found = truth.sensor.channels.find(channel.name);
    if (found == truth.sensor.channels.end()) continue;
    const ChannelSensor& sensor = found->second;
    const std::string pointer = child_pointer("/sensor/channels", channel.name);
    const auto unit = find_measured_unit(channel.unit);
    if (!unit)
      throw CaseError(truth_file, pointer,
                      "the channel's unit \"" + channel.unit + "\" cannot be written to ISO-MME (" +
                          known_measured_units_text() + ")");
    simulated.values = channel.values;
    Signal measured;
    try {
      measured = measure_channel(simulated, sensor, truth.sensor.sampling_rate,
                                 channel_seed(truth.sensor.seed, channel.name));
    } catch (const std::invalid_argument& error) {
      throw CaseError(truth_file, pointer, std::string("cannot measure the channel: ") + error.what());
    }
    MeasuredChannel written;
    written.name = channel.name;
    written.unit = unit->name;
    written.sampling_interval = 1.0 / truth.sensor.sampling_rate;
    written.first_time = measured.time.front();
    written.values = std::move(measured.values);
    written.filter_class = filter_class_text(sensor.cfc);
    written.source = source;
    dataset.channels.push_back(std::move(written));
    synthesis.channels.push_back(channel.name);
  }

  try {
    write_iso_mme(dataset, out_directory);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(out_directory.string() + ": cannot write the ISO-MME folder: " + error.what());
  }
  return synthesis;
}

} // namespace cvs
