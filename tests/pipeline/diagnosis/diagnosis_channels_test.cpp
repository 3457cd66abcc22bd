// pipeline/diagnosis_channels: which measured curves `cvs diagnose` compares, in which unit, on
// which samples and with which filter class, and the simulated curve it sets against each.
#include "pipeline/diagnosis/diagnosis_channels.hpp"

#include "pipeline/case/case_loader.hpp"
#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_channel.hpp"
#include "pipeline/signal/signal.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double newtons_per_pound = 4.4482216152605;

// A run of 0 .. end s at `interval`, with the given channels (name, unit, value(t)).
struct ChannelRecipe {
  std::string name, unit;
  double (*value)(double);
};

Results results_of(const std::vector<ChannelRecipe>& recipes, double end = 0.3, double interval = 1e-4) {
  Results results;
  results.case_name = "fabricated";
  const int count = static_cast<int>(std::lround(end / interval)) + 1;
  for (int k = 0; k < count; ++k) results.time.push_back(k * interval);
  for (const ChannelRecipe& recipe : recipes) {
    Channel channel;
    channel.name = recipe.name;
    channel.unit = recipe.unit;
    for (double t : results.time) channel.values.push_back(recipe.value(t));
    results.channels.push_back(std::move(channel));
  }
  return results;
}

// A smooth pulse with a 900 Hz ripple that a CFC 180 filter removes.
double force_lb(double t) { return 1000.0 * std::sin(std::numbers::pi * t / 0.3) + 50.0 * std::sin(2.0 * std::numbers::pi * 900.0 * t); }
double pitch_deg(double t) { return -54.0 + 100.0 * t * t; }
double energy_j(double t) { return 10.0 + t; }

// A uniformly sampled measured channel.
MeasuredChannel measured_channel(const std::string& name, const std::string& unit, double first_time, double interval,
                                 int count, double (*value)(double), const std::string& filter_class = "none") {
  MeasuredChannel channel;
  channel.name = name;
  channel.unit = unit;
  channel.first_time = first_time;
  channel.sampling_interval = interval;
  for (int k = 0; k < count; ++k) channel.values.push_back(value(first_time + k * interval));
  channel.filter_class = filter_class;
  channel.source = "test lab";
  return channel;
}

class DiagnosisChannels : public test::ScratchDirectoryTest {
 protected:
  fs::path write_folder(const std::vector<MeasuredChannel>& channels, const std::string& folder = "test") {
    MeasuredDataset dataset;
    dataset.test_name = "lab_test";
    dataset.channels = channels;
    const fs::path path = directory_ / folder;
    write_iso_mme(dataset, path);
    return path;
  }
};

const DiagnosisChannel* find(const std::vector<DiagnosisChannel>& channels, const std::string& name) {
  for (const auto& channel : channels)
    if (channel.name == name) return &channel;
  return nullptr;
}

TEST_F(DiagnosisChannels, MeasuredFolderPairsEveryChannelNamedAsASimulatedOneAndIgnoresTheOthers) {
  const Results baseline = results_of({{"honeycomb.force", "lb", force_lb}, {"pendulum.pitch", "deg", pitch_deg}, {"energy", "J", energy_j}});
  const fs::path folder = write_folder({measured_channel("pendulum.pitch", "deg", 0.0, 1e-4, 3001, pitch_deg),
                                        measured_channel("head.accel.x", "g", 0.0, 1e-4, 3001, energy_j),
                                        measured_channel("honeycomb.force", "lb", 0.0, 1e-4, 3001, force_lb),
                                        measured_channel("rig.temperature", "1", 0.0, 1e-4, 3001, energy_j)});
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(LoadedCase{}, baseline, folder);
  ASSERT_EQ(channels.size(), 2u);
  // In the folder's order; "energy" is simulated but not measured, two measured ones are not simulated.
  EXPECT_EQ(channels[0].name, "pendulum.pitch");
  EXPECT_EQ(channels[1].name, "honeycomb.force");
  EXPECT_EQ(channels[0].measured_source, folder.string() + " : pendulum.pitch");
  EXPECT_EQ(channels[1].measured_source, folder.string() + " : honeycomb.force");
  for (const auto& channel : channels) {
    EXPECT_EQ(channel.weight, 1.0);
    EXPECT_EQ(channel.cfc, 0.0); // "none" recorded
    EXPECT_EQ(channel.measured.time.size(), 3001u);
  }
  EXPECT_EQ(channels[0].unit, "deg");
  EXPECT_NEAR(channels[0].scale, 54.0, 1e-9);
  EXPECT_NEAR(channels[0].measured.values.back(), pitch_deg(0.3), 1e-9);
}

TEST_F(DiagnosisChannels, MeasuredValuesAreConvertedToTheSimulatedChannelsUnit) {
  const Results baseline = results_of({{"honeycomb.force", "lb", force_lb}, {"pendulum.pitch", "deg", pitch_deg}});
  // The lab recorded newtons and radians.
  const fs::path folder = write_folder(
      {measured_channel("honeycomb.force", "N", 0.0, 1e-4, 3001, [](double t) { return newtons_per_pound * force_lb(t); }),
       measured_channel("pendulum.pitch", "rad", 0.0, 1e-4, 3001, [](double t) { return pitch_deg(t) * std::numbers::pi / 180.0; })});
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(LoadedCase{}, baseline, folder);
  ASSERT_EQ(channels.size(), 2u);
  const DiagnosisChannel* force = find(channels, "honeycomb.force");
  const DiagnosisChannel* pitch = find(channels, "pendulum.pitch");
  ASSERT_TRUE(force && pitch);
  EXPECT_EQ(force->unit, "lb");
  EXPECT_EQ(pitch->unit, "deg");
  const MeasuredDataset raw = read_iso_mme(folder);
  const std::vector<double>& newtons = raw.channels[0].values;
  ASSERT_EQ(force->measured.values.size(), newtons.size());
  double largest = 0.0;
  for (std::size_t k = 0; k < newtons.size(); ++k) {
    EXPECT_NEAR(force->measured.values[k], newtons[k] / newtons_per_pound, 1e-9 * std::max(1.0, std::abs(newtons[k]))) << k;
    EXPECT_NEAR(pitch->measured.values[k], pitch_deg(pitch->measured.time[k]), 1e-9) << k;
    largest = std::max(largest, std::abs(force->measured.values[k]));
  }
  // The normaliser is the largest |value| in the simulated unit, not in newtons.
  EXPECT_NEAR(force->scale, largest, 1e-9);
  EXPECT_LT(force->scale, 1100.0);
}

TEST_F(DiagnosisChannels, RecordedCfc180FiltersTheSimulatedCurveAtThatClass) {
  const Results baseline = results_of({{"honeycomb.force", "lb", force_lb}, {"pendulum.pitch", "deg", pitch_deg}});
  // Measured at 5 kHz, samples between the run's: the simulated curve must be interpolated.
  const fs::path folder = write_folder({measured_channel("honeycomb.force", "lb", 0.00005, 2e-4, 1400, force_lb, "CFC180"),
                                        measured_channel("pendulum.pitch", "deg", 0.00005, 2e-4, 1400, pitch_deg, "none")});
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(LoadedCase{}, baseline, folder);
  const DiagnosisChannel* force = find(channels, "honeycomb.force");
  const DiagnosisChannel* pitch = find(channels, "pendulum.pitch");
  ASSERT_TRUE(force && pitch);
  EXPECT_EQ(force->cfc, 180.0);
  EXPECT_EQ(pitch->cfc, 0.0);

  // The reference: the run linearly interpolated onto the measured samples, then CFC 180.
  Signal run{baseline.time, baseline.find_channel("honeycomb.force")->values};
  const Signal interpolated = resample(run, force->measured.time.front(), force->measured.time.back(), 2e-4);
  ASSERT_EQ(interpolated.time.size(), force->measured.time.size());
  const Signal expected = cfc_filter(interpolated, 180.0);
  const Signal simulated = simulated_on_measured_samples(*force, baseline);
  ASSERT_EQ(simulated.values.size(), expected.values.size());
  double filtered_away = 0.0;
  for (std::size_t k = 0; k < expected.values.size(); ++k) {
    EXPECT_DOUBLE_EQ(simulated.time[k], force->measured.time[k]);
    EXPECT_NEAR(simulated.values[k], expected.values[k], 1e-9 * 1000.0) << k;
    filtered_away = std::max(filtered_away, std::abs(interpolated.values[k] - expected.values[k]));
  }
  // The 900 Hz ripple (50 lb) is gone: the comparison above tells filtered from unfiltered.
  EXPECT_GT(filtered_away, 30.0);

  // Unfiltered ("none"): the interpolated curve itself.
  Signal pitch_run{baseline.time, baseline.find_channel("pendulum.pitch")->values};
  const Signal pitch_expected = resample(pitch_run, pitch->measured.time.front(), pitch->measured.time.back(), 2e-4);
  const Signal pitch_simulated = simulated_on_measured_samples(*pitch, baseline);
  ASSERT_EQ(pitch_simulated.values.size(), pitch_expected.values.size());
  for (std::size_t k = 0; k < pitch_expected.values.size(); ++k)
    EXPECT_NEAR(pitch_simulated.values[k], pitch_expected.values[k], 1e-9) << k;
}

TEST_F(DiagnosisChannels, AMeasuredWindowBeyondTheRunIsTrimmedToIt) {
  const Results baseline = results_of({{"honeycomb.force", "lb", force_lb}}, 0.3);
  // Recorded from -20 ms to 0.5 s; the run covers 0 .. 0.3 s.
  const fs::path folder = write_folder({measured_channel("honeycomb.force", "lb", -0.02, 1e-4, 5201,
                                                         [](double t) { return 1.0 + t; })});
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(LoadedCase{}, baseline, folder);
  ASSERT_EQ(channels.size(), 1u);
  const Signal& measured = channels[0].measured;
  ASSERT_EQ(measured.time.size(), measured.values.size());
  EXPECT_EQ(measured.time.size(), 3001u);
  EXPECT_NEAR(measured.time.front(), 0.0, 1e-9);
  EXPECT_NEAR(measured.time.back(), 0.3, 1e-9);
  EXPECT_GE(measured.time.front(), baseline.time.front() - 1e-9);
  EXPECT_LE(measured.time.back(), baseline.time.back() + 1e-9);
  EXPECT_NEAR(channels[0].scale, 1.3, 1e-9); // the largest value within the window, not 1.5
  EXPECT_NO_THROW(simulated_on_measured_samples(channels[0], baseline));
  // A run that stops short of the window is refused.
  const Results shorter = results_of({{"honeycomb.force", "lb", force_lb}}, 0.2);
  EXPECT_THROW(simulated_on_measured_samples(channels[0], shorter), std::runtime_error);
}

TEST_F(DiagnosisChannels, NoMatchingChannelNamesTheFolder) {
  const Results baseline = results_of({{"honeycomb.force", "lb", force_lb}});
  const fs::path folder = write_folder({measured_channel("head.accel.x", "g", 0.0, 1e-4, 3001, energy_j),
                                        measured_channel("head.accel.z", "g", 0.0, 1e-4, 3001, energy_j)},
                                       "unmatched_test");
  try {
    diagnosis_channels(LoadedCase{}, baseline, folder);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(folder.string()), std::string::npos) << error.what();
  }
  // A channel named as a simulated one but with fewer than 16 samples in the run is not compared either.
  const fs::path short_folder = write_folder({measured_channel("honeycomb.force", "lb", 0.295, 1e-3, 20, energy_j)}, "short_test");
  EXPECT_THROW(diagnosis_channels(LoadedCase{}, baseline, short_folder), std::runtime_error);
}

// The simulated channels and units of the hidden-effects torso cases, over their 0.3 s.
Results torso_baseline() {
  return results_of({{"honeycomb.force", "lb", force_lb}, {"pendulum.accel.x", "g", energy_j}, {"chest.accel.x", "g", energy_j},
                     {"pendulum.pitch", "deg", pitch_deg}});
}

TEST_F(DiagnosisChannels, WithoutAMeasuredFolderTheCasesComparisonsAreUsed) {
  const fs::path case_file = test::committed_case_file("hidden_effects/torso_rubber_spine_wall_friction");
  const LoadedCase loaded = load_case(case_file);
  ASSERT_EQ(loaded.comparisons.size(), 3u);
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(loaded, torso_baseline(), std::nullopt);
  ASSERT_EQ(channels.size(), 3u);
  const std::vector<std::string> expected{"honeycomb.force", "pendulum.accel.x", "chest.accel.x"};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(channels[k].name, expected[k]);
    EXPECT_EQ(channels[k].cfc, 180.0);
    EXPECT_NE(channels[k].measured_source.find("torso_rubber_spine_wall_friction"), std::string::npos)
        << channels[k].measured_source;
    EXPECT_EQ(channels[k].measured.time.size(), 3001u);
  }
  EXPECT_EQ(channels[0].unit, "lb");
  // The committed honeycomb force peaks near 1216 lbf.
  EXPECT_NEAR(channels[0].scale, 1216.43, 0.1);
}

TEST_F(DiagnosisChannels, TheComparisonsCfcWindowAndWeightOverrideTheRecordedOnes) {
  json text = test::committed_case_with_absolute_paths("hidden_effects/torso_rubber_spine_wall_friction");
  text["comparisons"][0]["cfc"] = 60;        // honeycomb.force: recorded CFC 180
  text["comparisons"][1].erase("cfc");       // pendulum.accel.x: the recorded class
  text["comparisons"][2]["from"] = 0.05;     // chest.accel.x: a window and a weight
  text["comparisons"][2]["to"] = 0.15;
  text["comparisons"][2]["weight"] = 2.5;
  const fs::path case_file = write_json("override.json", text);

  const Results baseline = torso_baseline();
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(load_case(case_file), baseline, std::nullopt);
  ASSERT_EQ(channels.size(), 3u);
  EXPECT_EQ(channels[0].name, "honeycomb.force");
  EXPECT_EQ(channels[0].cfc, 60.0);
  EXPECT_EQ(channels[1].name, "pendulum.accel.x");
  EXPECT_EQ(channels[1].cfc, 180.0);
  EXPECT_EQ(channels[2].name, "chest.accel.x");
  EXPECT_EQ(channels[2].weight, 2.5);
  EXPECT_NEAR(channels[2].measured.time.front(), 0.05, 1e-9);
  EXPECT_NEAR(channels[2].measured.time.back(), 0.15, 1e-9);
  EXPECT_EQ(channels[2].measured.time.size(), 1001u);

  // The overriding class is the one the simulated curve is filtered with.
  Signal run{baseline.time, baseline.find_channel("honeycomb.force")->values};
  const Signal expected = cfc_filter(resample(run, channels[0].measured.time.front(), channels[0].measured.time.back(), 1e-4), 60.0);
  const Signal simulated = simulated_on_measured_samples(channels[0], baseline);
  ASSERT_EQ(simulated.values.size(), expected.values.size());
  for (std::size_t k = 0; k < expected.values.size(); k += 10) EXPECT_NEAR(simulated.values[k], expected.values[k], 1e-6) << k;
}

} // namespace
} // namespace cvs
