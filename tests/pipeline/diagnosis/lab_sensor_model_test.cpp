#include "pipeline/diagnosis/lab_sensor_model.hpp"

#include "pipeline/json/case_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvs {
namespace {

using nlohmann::json;

// A constant curve over [0, duration] given by its two end points.
Signal constant_curve(double value, double duration) { return Signal{{0.0, duration}, {value, value}}; }

struct Moments {
  double mean = 0.0, standard_deviation = 0.0;
};

// Mean and standard deviation of values[begin, end) minus `reference`.
Moments moments(const std::vector<double>& values, double reference, std::size_t begin = 0, std::size_t end = 0) {
  if (end == 0) end = values.size();
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += values[i] - reference;
  const double n = static_cast<double>(end - begin);
  const double mean = sum / n;
  double squares = 0.0;
  for (std::size_t i = begin; i < end; ++i) squares += (values[i] - reference - mean) * (values[i] - reference - mean);
  return {mean, std::sqrt(squares / (n - 1.0))};
}

// The error text of reading `sensor` from "truth.json" at "/sensor".
std::string read_error(const json& sensor) {
  try {
    read_lab_sensor_model(sensor, "truth.json");
  } catch (const CaseError& error) {
    return error.what();
  }
  return "(no error)";
}

// 200 001 samples: the standard deviation of the sample standard deviation is σ/√(2N) = 0.16 %.
TEST(LabSensorModel, NoiseHasTheRequestedStandardDeviationBeforeTheFilter) {
  const double sigma = 2.5;
  const Signal measured = measure_channel(constant_curve(3.0, 20.0), {sigma, 0.0, 0.0}, 10000.0, 11);
  ASSERT_EQ(measured.values.size(), 200001u);
  const Moments m = moments(measured.values, 3.0);
  EXPECT_NEAR(m.standard_deviation, sigma, 0.02 * sigma);
  EXPECT_NEAR(m.mean, 0.0, 4.0 * sigma / std::sqrt(200001.0));
  // Gaussian, not merely of the right spread: 68.27 % within one σ, 95.45 % within two.
  std::size_t within_one = 0, within_two = 0;
  for (double value : measured.values) {
    within_one += std::abs(value - 3.0) < sigma;
    within_two += std::abs(value - 3.0) < 2.0 * sigma;
  }
  EXPECT_NEAR(static_cast<double>(within_one) / 200001.0, 0.6827, 0.005);
  EXPECT_NEAR(static_cast<double>(within_two) / 200001.0, 0.9545, 0.003);
}

TEST(LabSensorModel, OffsetShiftsTheMeanByIt) {
  const Moments noisy = moments(measure_channel(constant_curve(-1.0, 10.0), {1.0, 7.5, 0.0}, 10000.0, 5).values, -1.0);
  EXPECT_NEAR(noisy.mean, 7.5, 4.0 / std::sqrt(100001.0));
  // Without noise the offset is added exactly, and survives the filter (unit gain at DC).
  const Signal ramp{{0.0, 1.0}, {0.0, 10.0}};
  const Signal shifted = measure_channel(ramp, {0.0, -2.25, 0.0}, 1000.0, 5);
  ASSERT_EQ(shifted.values.size(), 1001u);
  for (std::size_t k = 0; k < shifted.values.size(); ++k)
    EXPECT_NEAR(shifted.values[k], 10.0 * shifted.time[k] - 2.25, 1e-12) << k;
  const Signal filtered = measure_channel(constant_curve(4.0, 1.0), {0.0, 1.5, 60.0}, 10000.0, 5);
  for (double value : filtered.values) EXPECT_NEAR(value, 5.5, 1e-9);
}

// The lab's grid starts at the curve's first time and steps by 1/rate; values are interpolated.
TEST(LabSensorModel, ResamplesOntoTheLabGridByLinearInterpolation) {
  Signal simulated;
  for (int i = 0; i <= 250; ++i) {
    const double t = 0.1 + 0.001 * i;
    simulated.time.push_back(t);
    simulated.values.push_back(i % 2 == 0 ? 1.0 : -1.0); // a zigzag: interpolation is visible
  }
  const Signal measured = measure_channel(simulated, {}, 10000.0, 1);
  ASSERT_EQ(measured.values.size(), 2501u);
  for (std::size_t k = 0; k < measured.values.size(); ++k) {
    EXPECT_NEAR(measured.time[k], 0.1 + 1e-4 * static_cast<double>(k), 1e-12);
    const std::size_t i = k / 10, j = k % 10;
    const double left = i % 2 == 0 ? 1.0 : -1.0;
    const double expected = j == 0 ? left : left + (-2.0 * left) * static_cast<double>(j) / 10.0;
    EXPECT_NEAR(measured.values[k], expected, 1e-9) << k;
  }
}

// Two passes of a two-pole Butterworth low pass with its corner at fc = 2.0775·CFC: power gain
// |H|⁴ = 1/(1 + (f/fc)⁴)², whose integral over f ≥ 0 is fc·3π/(8√2) (the noise bandwidth B). White
// noise of σ at fs (one-sided density 2σ²/fs) comes out with σ·√(2B/fs). CFC 180 at 10 kHz:
// 0.2496σ; over 400 000 samples the statistical error is about 0.5 %.
TEST(LabSensorModel, CfcFilterReducesTheNoiseAsItsNoiseBandwidthSays) {
  const double sigma = 4.0, rate = 10000.0;
  const double raw_deviation = moments(measure_channel(constant_curve(0.0, 40.0), {sigma, 0.0, 0.0}, rate, 21).values, 0.0)
                                   .standard_deviation;
  for (const double cfc : {180.0, 60.0}) {
    const Signal filtered = measure_channel(constant_curve(0.0, 40.0), {sigma, 0.0, cfc}, rate, 21);
    const double bandwidth = 2.0775 * cfc * 3.0 * std::numbers::pi / (8.0 * std::sqrt(2.0));
    const double expected = sigma * std::sqrt(2.0 * bandwidth / rate);
    // Away from the padded ends.
    const std::size_t n = filtered.values.size();
    const Moments m = moments(filtered.values, 0.0, 2000, n - 2000);
    EXPECT_NEAR(m.standard_deviation, expected, 0.03 * expected) << "CFC " << cfc;
    EXPECT_LT(m.standard_deviation, 0.3 * raw_deviation) << "CFC " << cfc;
  }
}

TEST(LabSensorModel, SameSeedGivesIdenticalDataAndAnotherSeedOtherData) {
  const Signal curve = constant_curve(1.0, 0.5);
  const ChannelSensor sensor{0.3, 0.1, 180.0};
  const Signal first = measure_channel(curve, sensor, 10000.0, 42);
  const Signal again = measure_channel(curve, sensor, 10000.0, 42);
  const Signal other = measure_channel(curve, sensor, 10000.0, 43);
  EXPECT_EQ(first.values, again.values);
  EXPECT_EQ(first.time, again.time);
  ASSERT_EQ(other.values.size(), first.values.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < first.values.size(); ++k) differing += first.values[k] != other.values[k];
  EXPECT_EQ(differing, first.values.size());
}

// The noise is ours (mt19937_64, fixed by the standard, and our Box–Muller), so its values are
// the same everywhere; a change here changes every synthetic data set made before.
TEST(LabSensorModel, NoiseSequenceIsPinned) {
  std::mt19937_64 generator(7);
  const double u1 = static_cast<double>((generator() >> 11) + 1) / 9007199254740992.0;
  const double u2 = static_cast<double>(generator() >> 11) / 9007199254740992.0;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const std::vector<double> noise = gaussian_white_noise(3, 2.0, 7);
  ASSERT_EQ(noise.size(), 3u);
  EXPECT_DOUBLE_EQ(noise[0], 2.0 * r * std::cos(2.0 * std::numbers::pi * u2));
  EXPECT_DOUBLE_EQ(noise[1], 2.0 * r * std::sin(2.0 * std::numbers::pi * u2));
  EXPECT_DOUBLE_EQ(noise[0], 1.4260596677751618);
  EXPECT_DOUBLE_EQ(noise[1], -0.47028719757095727);
  EXPECT_DOUBLE_EQ(noise[2], 3.2211126282804967);
  // A longer draw starts with the same values.
  const std::vector<double> longer = gaussian_white_noise(1000, 2.0, 7);
  EXPECT_EQ(std::vector<double>(longer.begin(), longer.begin() + 3), noise);
}

TEST(LabSensorModel, ChannelSeedsDependOnTheSeedAndTheNameOnly) {
  EXPECT_EQ(channel_seed(7, "honeycomb.force"), channel_seed(7, "honeycomb.force"));
  EXPECT_NE(channel_seed(7, "honeycomb.force"), channel_seed(7, "honeycomb.deflection"));
  EXPECT_NE(channel_seed(7, "honeycomb.force"), channel_seed(8, "honeycomb.force"));
  EXPECT_NE(channel_seed(0, ""), 0u);
  EXPECT_EQ(channel_seed(7, "honeycomb.force"), 15851427424836482015ull);
}

TEST(LabSensorModel, MeasureChannelRejectsWhatItCannotDo) {
  const Signal curve = constant_curve(0.0, 1.0);
  EXPECT_THROW(measure_channel(curve, {-1.0, 0.0, 0.0}, 10000.0, 1), std::invalid_argument);
  EXPECT_THROW(measure_channel(curve, {0.0, 0.0, -60.0}, 10000.0, 1), std::invalid_argument);
  EXPECT_THROW(measure_channel(curve, {0.0, 0.0, 3000.0}, 10000.0, 1), std::invalid_argument); // above Nyquist
  EXPECT_THROW(measure_channel(curve, {}, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(measure_channel(curve, {}, NAN, 1), std::invalid_argument);
  EXPECT_THROW(measure_channel(Signal{}, {}, 10000.0, 1), std::invalid_argument);
}

TEST(LabSensorModel, ReadsTheSensorJson) {
  const LabSensorModel model = read_lab_sensor_model(
      json::parse(R"({"notes": ["lab A"], "sampling_rate_hz": 20000, "seed": 18446744073709551615,
                     "channels": {"honeycomb.force": {"noise": 5.0, "offset": 1.0, "cfc": 60, "notes": "load cell"},
                                  "head.accel.r": {"cfc": 1000}, "sled.x": {}}})"),
      "truth.json");
  EXPECT_EQ(model.sampling_rate, 20000.0);
  EXPECT_EQ(model.seed, 18446744073709551615ull);
  ASSERT_EQ(model.channels.size(), 3u);
  const ChannelSensor& force = model.channels.at("honeycomb.force");
  EXPECT_EQ(force.noise, 5.0);
  EXPECT_EQ(force.offset, 1.0);
  EXPECT_EQ(force.cfc, 60.0);
  EXPECT_EQ(model.channels.at("head.accel.r").cfc, 1000.0);
  EXPECT_EQ(model.channels.at("head.accel.r").noise, 0.0);
  EXPECT_EQ(model.channels.at("sled.x").offset, 0.0);
  // Defaults: 10 kHz, seed 1.
  const LabSensorModel defaults = read_lab_sensor_model(json::parse(R"({"channels": {"x": {"noise": 0}}})"), "t.json");
  EXPECT_EQ(defaults.sampling_rate, 10000.0);
  EXPECT_EQ(defaults.seed, 1u);
}

TEST(LabSensorModel, BadSensorJsonNamesTheFileAndThePointer) {
  struct Case {
    const char* sensor;
    const char* error;
  };
  const Case cases[] = {
      {R"({"channels": {"honeycomb.force": {"noise": -5}}})",
       "truth.json: /sensor/channels/honeycomb.force/noise: expected a non-negative number"},
      {R"({"channels": {"honeycomb.force": {"noise": "5"}}})",
       "truth.json: /sensor/channels/honeycomb.force/noise: expected a non-negative number"},
      {R"({"channels": {"x": {"offset": true}}})", "truth.json: /sensor/channels/x/offset: expected a number"},
      {R"({"channels": {"x": {"cfc": -60}}})", "truth.json: /sensor/channels/x/cfc: expected a non-negative number (0: no filter)"},
      {R"({"channels": {"x": {"cfc": 3000}}})",
       "truth.json: /sensor/channels/x/cfc: CFC 3000 needs a sampling rate above 12465 Hz; the sensor samples at 10000 Hz"},
      {R"({"sampling_rate_hz": 2000, "channels": {"x": {"cfc": 1000}}})",
       "truth.json: /sensor/channels/x/cfc: CFC 1000 needs a sampling rate above 4155 Hz; the sensor samples at 2000 Hz"},
      {R"({"channels": {"a/b~c": {"gain": 2}}})",
       "truth.json: /sensor/channels/a~1b~0c/gain: unknown key; allowed here: notes, noise, offset, cfc"},
      {R"({"rate": 10000, "channels": {"x": {}}})",
       "truth.json: /sensor/rate: unknown key; allowed here: notes, sampling_rate_hz, seed, channels"},
      {R"({"sampling_rate_hz": 0, "channels": {"x": {}}})", "truth.json: /sensor/sampling_rate_hz: expected a positive number"},
      {R"({"seed": -1, "channels": {"x": {}}})", "truth.json: /sensor/seed: expected a non-negative integer"},
      {R"({"seed": 1.5, "channels": {"x": {}}})", "truth.json: /sensor/seed: expected a non-negative integer"},
      {R"({"seed": 7})", "truth.json: /sensor: missing required field \"channels\""},
      {R"({"channels": {}})", "truth.json: /sensor/channels: expected at least one channel"},
      {R"({"channels": []})", "truth.json: /sensor/channels: expected an object"},
      {R"({"channels": {"x": 5}})", "truth.json: /sensor/channels/x: expected an object"},
      {R"({"notes": 3, "channels": {"x": {}}})", "truth.json: /sensor/notes: expected a string or an array of strings"},
      {R"([])", "truth.json: /sensor: expected an object"},
  };
  for (const Case& c : cases) EXPECT_EQ(read_error(json::parse(c.sensor)), c.error) << c.sensor;
  // The pointer is the caller's.
  try {
    read_lab_sensor_model(json::parse(R"({"channels": {"x": {"noise": -1}}})"), "labs/a.json", "/labs/0/sensor");
    FAIL() << "no error";
  } catch (const CaseError& error) {
    EXPECT_STREQ(error.what(), "labs/a.json: /labs/0/sensor/channels/x/noise: expected a non-negative number");
    EXPECT_EQ(error.pointer(), "/labs/0/sensor/channels/x/noise");
  }
}

} // namespace
} // namespace cvs
