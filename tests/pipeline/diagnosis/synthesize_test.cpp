#include "pipeline/diagnosis/synthesize.hpp"

#include "core/simulate.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/case/case_loader.hpp"
#include "core/effects/effect.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_channel.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cvs {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const fs::path compound_pendulum_file = test::committed_case_file("verification/compound_pendulum");

// The simulated compound pendulum, once for the whole suite (the cases do not change under a test).
const Results& pendulum_results() {
  static const Results results = simulate(load_case(compound_pendulum_file).model);
  return results;
}

std::string file_text(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

class Synthesize : public test::ScratchDirectoryTest {
 protected:
  fs::path write_truth(const json& truth, const std::string& name = "hidden_truth_marker.json") {
    return write_json(name, truth);
  }

  // The CaseError text of synthesizing the pendulum with `truth`, or "synthesized".
  std::string error_of(const json& truth) {
    const fs::path truth_file = write_truth(truth);
    try {
      synthesize(compound_pendulum_file, truth_file, directory_ / "out");
    } catch (const CaseError& error) {
      return error.what();
    }
    return "synthesized";
  }
};

// A noise-only truth: white noise on the pitch (no filter), filtered noise and an offset on the energy.
json noise_only_truth() {
  return json::parse(R"({
    "notes": "noise only",
    "effects": [],
    "sensor": {"sampling_rate_hz": 10000, "seed": 7,
               "channels": {"pendulum.pitch": {"noise": 0.05},
                            "energy.total": {"noise": 0.5, "offset": 2.0, "cfc": 60}}}})");
}

TEST_F(Synthesize, WritesAnIsoMmeFolderThatReadsBackAsTheSimulationPlusNoise) {
  const fs::path truth_file = write_truth(noise_only_truth());
  const fs::path out = directory_ / "test";
  const SynthesisResult result = synthesize(compound_pendulum_file, truth_file, out);
  EXPECT_EQ(result.directory, out);
  const Results& simulated = pendulum_results();
  ASSERT_NE(simulated.find_channel("energy.total"), nullptr) << "the case's energy channel is named otherwise";
  // In the case's output order.
  EXPECT_EQ(result.channels, (std::vector<std::string>{"pendulum.pitch", "energy.total"}));

  const MeasuredDataset dataset = read_iso_mme(out);
  EXPECT_EQ(dataset.test_name, "compound_pendulum");
  ASSERT_EQ(dataset.channels.size(), 2u);
  const MeasuredChannel& pitch = dataset.channels[0];
  const MeasuredChannel& energy = dataset.channels[1];
  EXPECT_EQ(pitch.name, "pendulum.pitch");
  EXPECT_EQ(energy.name, "energy.total");
  EXPECT_EQ(pitch.unit, simulated.find_channel("pendulum.pitch")->unit);
  EXPECT_EQ(pitch.unit, "deg");
  EXPECT_EQ(energy.unit, "J");
  // write_iso_mme writes an unfiltered channel's class as NOVALUE (no ISO code either), which
  // read_iso_mme reads as "unknown"; it must not read as any CFC.
  EXPECT_TRUE(pitch.filter_class == "none" || pitch.filter_class == "unknown") << pitch.filter_class;
  EXPECT_EQ(energy.filter_class, "CFC60");
  for (const MeasuredChannel* channel : {&pitch, &energy}) {
    EXPECT_NEAR(channel->sampling_interval, 1e-4, 1e-15);
    EXPECT_EQ(channel->first_time, simulated.time.front());
    ASSERT_EQ(channel->values.size(), 10001u); // 1 s at 10 kHz
    EXPECT_NE(channel->source.find("synthetic"), std::string::npos) << channel->source;
    EXPECT_NE(channel->source.find("compound_pendulum.json"), std::string::npos) << channel->source;
  }
  EXPECT_NE(dataset.attributes.at("Comments").find("synthetic data made by cvs synthesize"), std::string::npos);

  // The pitch is the simulated curve (output every 0.1 ms, as the lab samples) plus noise of 0.05 deg.
  const Channel& simulated_pitch = *simulated.find_channel("pendulum.pitch");
  ASSERT_EQ(simulated.time.size(), 10001u);
  double sum = 0.0, squares = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < pitch.values.size(); ++k) {
    const double residual = pitch.values[k] - simulated_pitch.values[k];
    sum += residual;
    squares += residual * residual;
    largest = std::max(largest, std::abs(residual));
  }
  const double n = static_cast<double>(pitch.values.size());
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(squares / n), 0.05, 0.05 * 0.05);
  EXPECT_LT(largest, 6.0 * 0.05);
  EXPECT_GT(largest, 2.0 * 0.05);

  // The energy (constant, the pendulum is conservative) carries the offset; CFC 60 leaves
  // 0.144 of the noise (lab_sensor_model_test), about 0.072 J.
  const Channel& simulated_energy = *simulated.find_channel("energy.total");
  double energy_sum = 0.0;
  for (std::size_t k = 0; k < energy.values.size(); ++k) {
    const double residual = energy.values[k] - simulated_energy.values[k] - 2.0;
    energy_sum += residual;
    EXPECT_LT(std::abs(residual), 6.0 * 0.072) << k;
  }
  EXPECT_NEAR(energy_sum / n, 0.0, 0.02);
}

// The truth's effects are enabled, with their numbers in the case file's units (here in-lb): the
// data are those of the case run with the effect, and differ from the baseline run.
TEST_F(Synthesize, EnablesTheTruthsEffectsInTheCaseUnits) {
  json truth = json::parse(R"({"effects": [{"type": "pivot_friction", "on": "PT", "coulomb": 300}],
                               "sensor": {"channels": {"pendulum.pitch": {}}}})");
  const fs::path out = directory_ / "test";
  synthesize(compound_pendulum_file, write_truth(truth), out);
  const MeasuredDataset dataset = read_iso_mme(out);
  ASSERT_EQ(dataset.channels.size(), 1u);
  const std::vector<double>& measured = dataset.channels[0].values;

  LoadedCase with_friction = load_case(compound_pendulum_file);
  constexpr double inch_pound = 0.0254 * 4.4482216152605;
  const EffectDescriptor* friction = find_effect("pivot_friction");
  ASSERT_NE(friction, nullptr);
  EnabledEffect effect{"pivot_friction", "PT", test::default_parameters(*friction)};
  effect.parameters[0] = 300.0 * inch_pound;
  enable_effect(with_friction.model, effect);
  const Results expected = simulate(with_friction.model);
  const std::vector<double>& expected_pitch = expected.find_channel("pendulum.pitch")->values;
  const std::vector<double>& baseline_pitch = pendulum_results().find_channel("pendulum.pitch")->values;
  ASSERT_EQ(measured.size(), expected_pitch.size());
  double largest_difference = 0.0, largest_change = 0.0;
  for (std::size_t k = 0; k < measured.size(); ++k) {
    largest_difference = std::max(largest_difference, std::abs(measured[k] - expected_pitch[k]));
    largest_change = std::max(largest_change, std::abs(measured[k] - baseline_pitch[k]));
  }
  EXPECT_LT(largest_difference, 1e-9);
  EXPECT_GT(largest_change, 0.5); // deg: the friction slows the swing visibly

  // An effect the library lacks is an error at its pointer in the truth file.
  truth["effects"][0]["type"] = "no_such_effect";
  const std::string text = error_of(truth);
  const std::string prefix = (directory_ / "hidden_truth_marker.json").string() + ": /effects/0/type: expected one of: ";
  EXPECT_EQ(text.substr(0, prefix.size()), prefix) << text;
}

// Nothing written names the truth file or its sensor parameters (the diagnosis must find them).
TEST_F(Synthesize, WrittenDataDoesNotRevealTheTruth) {
  json truth = noise_only_truth();
  truth["notes"] = "secret_note_marker";
  const fs::path truth_file = write_truth(truth);
  const fs::path out = directory_ / "test";
  synthesize(compound_pendulum_file, truth_file, out);
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const std::string text = file_text(entry.path());
    for (const char* secret : {"hidden_truth_marker", "secret_note_marker", "noise", "offset", "seed", "effect"})
      EXPECT_EQ(text.find(secret), std::string::npos) << entry.path() << " contains " << secret;
  }
  EXPECT_EQ(files, 4u); // .mme, .chn, .001, .002
}

TEST_F(Synthesize, SameTruthGivesTheSameDataAndReplacesTheFolder) {
  const fs::path truth_file = write_truth(noise_only_truth());
  const fs::path out = directory_ / "test";
  synthesize(compound_pendulum_file, truth_file, out);
  const std::string first = file_text(out / "Channel" / "compound_pendulum.001");
  std::ofstream(out / "stray.txt") << "left from before";
  synthesize(compound_pendulum_file, truth_file, out);
  EXPECT_EQ(file_text(out / "Channel" / "compound_pendulum.001"), first);
  EXPECT_FALSE(fs::exists(out / "stray.txt"));
  // Another seed, other noise.
  json reseeded = noise_only_truth();
  reseeded["sensor"]["seed"] = 8;
  synthesize(compound_pendulum_file, write_truth(reseeded, "other.json"), out);
  EXPECT_NE(file_text(out / "Channel" / "compound_pendulum.001"), first);
}

TEST_F(Synthesize, AChannelTheCaseLacksIsAnErrorNamingTheFileAndPointer) {
  json truth = noise_only_truth();
  truth["sensor"]["channels"]["pendulum/yaw"] = {{"noise", 1.0}};
  const std::string truth_file = (directory_ / "hidden_truth_marker.json").string();
  EXPECT_EQ(error_of(truth), truth_file + ": /sensor/channels/pendulum~1yaw: the case " + compound_pendulum_file.string() +
                                 " has no channel \"pendulum/yaw\"");
  EXPECT_FALSE(fs::exists(directory_ / "out"));
}

TEST_F(Synthesize, BadTruthFilesAreRejectedNamingTheFileAndPointer) {
  const std::string file = (directory_ / "hidden_truth_marker.json").string();
  json truth = noise_only_truth();
  truth["effect"] = json::array();
  EXPECT_EQ(error_of(truth), file + ": /effect: unknown key; allowed here: notes, effects, parameters, sensor");
  truth = noise_only_truth();
  truth["effects"] = json::object();
  EXPECT_EQ(error_of(truth), file + ": /effects: expected an array");
  truth = noise_only_truth();
  truth["parameters"] = {{{"correction", "segment_weight_scale"}, {"on", "PEND"}, {"factor", 9.0}}};
  EXPECT_EQ(error_of(truth), file + ": /parameters/0/factor: expected a number between 0.5 and 2");
  truth = noise_only_truth();
  truth.erase("sensor");
  EXPECT_EQ(error_of(truth), file + ": missing required field \"sensor\"");
  truth = noise_only_truth();
  truth["sensor"]["channels"]["pendulum.pitch"]["noise"] = -1;
  EXPECT_EQ(error_of(truth), file + ": /sensor/channels/pendulum.pitch/noise: expected a non-negative number");
  truth = noise_only_truth();
  truth["notes"] = 5;
  EXPECT_EQ(error_of(truth), file + ": /notes: expected a string or an array of strings");
  EXPECT_EQ(error_of(json::array()), file + ": expected an object");
  // Not JSON, and no file at all.
  const fs::path broken = directory_ / "broken.json";
  std::ofstream(broken) << "{\"sensor\": ";
  EXPECT_THROW(synthesize(compound_pendulum_file, broken, directory_ / "out"), CaseError);
  try {
    synthesize(compound_pendulum_file, directory_ / "missing.json", directory_ / "out");
    FAIL() << "no error";
  } catch (const CaseError& error) {
    EXPECT_EQ(std::string(error.what()), (directory_ / "missing.json").string() + ": cannot read file");
  }
  EXPECT_FALSE(fs::exists(directory_ / "out"));
}

} // namespace
} // namespace cvs
