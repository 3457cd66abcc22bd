// A laboratory's sensor model: how a test lab would have recorded a simulated channel. The curve
// is sampled on the lab's grid, white Gaussian noise and a constant offset are added (the
// transducer and its amplifier), and the lab's SAE J211 CFC filter is applied, in that order.
//
// The noise is deterministic and portable: std::mt19937_64 (whose output sequence the C++ standard
// fixes) feeds our own Box–Muller transform, so the same seed gives the same data with any
// standard library (std::normal_distribution is implementation-defined).
//
// In a truth (or lab) JSON file the model is written
//
//   "sensor": {"sampling_rate_hz": 10000, "seed": 7,
//              "channels": {"honeycomb.force": {"noise": 5.0, "offset": 1.0, "cfc": 60}, ...}}
//
// sampling_rate_hz (> 0, default 10000), seed (an integer >= 0, default 1) and "notes" are
// optional; "channels" is required and names at least one channel. In a channel, "noise" (>= 0),
// "offset" and "cfc" (0: no filter, else a class the sampling rate can carry) are optional, 0 by
// default, in the channel's own unit; "notes" is allowed.
#pragma once

#include "pipeline/signal/signal.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cvs {

struct ChannelSensor {
  double noise = 0;  // standard deviation of white noise before the filter, in the channel's unit
  double offset = 0; // in the channel's unit
  double cfc = 0;    // SAE J211 class applied by the lab, 0: none
};

struct LabSensorModel {
  double sampling_rate = 10000.0; // Hz
  std::uint64_t seed = 1;
  std::map<std::string, ChannelSensor> channels; // simulated channel name -> sensor
};

// The seed of one channel's noise: splitmix64(seed XOR fnv1a64(channel_name)). It depends only on
// the model's seed and the channel's name (FNV-1a, 64 bits, over the name's bytes), so channels get
// different noise, stable across runs and machines, whatever other channels are listed.
std::uint64_t channel_seed(std::uint64_t seed, const std::string& channel_name);

// `count` samples of white Gaussian noise of standard deviation `standard_deviation` from
// std::mt19937_64(seed): each pair of 64-bit outputs (x1, x2) gives u1 = (⌊x1/2^11⌋ + 1)·2^-53 in
// (0, 1] and u2 = ⌊x2/2^11⌋·2^-53 in [0, 1), then r = √(−2 ln u1), z = r cos 2πu2, r sin 2πu2.
std::vector<double> gaussian_white_noise(std::size_t count, double standard_deviation, std::uint64_t seed);

// What the lab records of `simulated`: the curve linearly interpolated (resample) onto
// t_k = t_first + k / sampling_rate over its time range, plus gaussian_white_noise(noise, seed)
// and the offset, then CFC-filtered (cfc_filter) when sensor.cfc > 0. No noise is drawn when
// sensor.noise is 0. Throws std::invalid_argument for a non-positive or non-finite sampling rate,
// a negative or non-finite noise, a non-finite offset, a negative CFC, a CFC too high for the
// sampling rate, or a signal resample rejects.
Signal measure_channel(const Signal& simulated, const ChannelSensor& sensor, double sampling_rate, std::uint64_t seed);

// Reads a sensor model (format above) from `sensor`, the JSON at `pointer` in `file`. Keys are
// checked strictly; errors are CaseErrors naming the file and the JSON pointer (RFC 6901), e.g.
// "truth.json: /sensor/channels/honeycomb.force/noise: expected a non-negative number".
LabSensorModel read_lab_sensor_model(const nlohmann::json& sensor, const std::filesystem::path& file,
                                     const std::string& pointer = "/sensor");

} // namespace cvs
