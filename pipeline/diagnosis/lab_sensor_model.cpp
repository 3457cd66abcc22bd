#include "pipeline/diagnosis/lab_sensor_model.hpp"

#include "pipeline/json/case_error.hpp"
#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/json/json_reader.hpp"
#include "pipeline/measured/measured_text.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

namespace cvs {

namespace {

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// True if the CFC filter can run at this sampling interval (cfc_coefficients accepts it).
bool cfc_fits(double sampling_interval, double cfc) {
  try {
    cfc_coefficients(sampling_interval, cfc);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// The sampling rate a CFC needs, Hz, as text: above 2 · 2.0775 · CFC (the filter's corner must stay
// below the Nyquist frequency).
std::string minimum_rate_for(double cfc) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", 2.0 * 2.0775 * cfc);
  return text;
}

// A finite number that satisfies `accept`, else `message` at the value.
double checked_number(const JsonValue& value, bool (*accept)(double), const std::string& message) {
  if (!value.raw().is_number()) value.fail(message);
  const double number = value.raw().get<double>();
  if (!std::isfinite(number) || !accept(number)) value.fail(message);
  return number;
}

} // namespace

std::uint64_t channel_seed(std::uint64_t seed, const std::string& channel_name) {
  return splitmix64(seed ^ fnv1a64(channel_name));
}

std::vector<double> gaussian_white_noise(std::size_t count, double standard_deviation, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  constexpr double two_to_minus_53 = 1.0 / 9007199254740992.0;
  std::vector<double> noise;
  noise.reserve(count + 1);
  while (noise.size() < count) {
    const double u1 = static_cast<double>((generator() >> 11) + 1) * two_to_minus_53; // (0, 1]
    const double u2 = static_cast<double>(generator() >> 11) * two_to_minus_53;       // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    noise.push_back(standard_deviation * r * std::cos(angle));
    noise.push_back(standard_deviation * r * std::sin(angle));
  }
  noise.resize(count);
  return noise;
}

Signal measure_channel(const Signal& simulated, const ChannelSensor& sensor, double sampling_rate, std::uint64_t seed) {
  if (!(sampling_rate > 0.0) || !std::isfinite(sampling_rate))
    throw std::invalid_argument("sampling rate " + format_decimal(sampling_rate) + " Hz: expected a positive number");
  if (!(sensor.noise >= 0.0) || !std::isfinite(sensor.noise))
    throw std::invalid_argument("noise " + format_decimal(sensor.noise) + ": expected a non-negative number");
  if (!std::isfinite(sensor.offset)) throw std::invalid_argument("offset: expected a finite number");
  if (!(sensor.cfc >= 0.0) || !std::isfinite(sensor.cfc))
    throw std::invalid_argument("CFC " + format_decimal(sensor.cfc) + ": expected a non-negative number");
  if (simulated.time.empty()) throw std::invalid_argument("cannot measure an empty signal");
  const double interval = 1.0 / sampling_rate;
  Signal measured = resample(simulated, simulated.time.front(), simulated.time.back(), interval);
  if (sensor.noise > 0.0) {
    const std::vector<double> noise = gaussian_white_noise(measured.values.size(), sensor.noise, seed);
    for (std::size_t i = 0; i < noise.size(); ++i) measured.values[i] += noise[i];
  }
  for (double& value : measured.values) value += sensor.offset;
  if (sensor.cfc > 0.0) measured.values = cfc_filter(measured.values, interval, sensor.cfc);
  return measured;
}

LabSensorModel read_lab_sensor_model(const nlohmann::json& sensor, const std::filesystem::path& file,
                                     const std::string& pointer) {
  auto owner = std::make_shared<JsonFile>();
  owner->path = file;
  owner->document = sensor;
  const JsonValue root({JsonLayer{&owner->document, owner, pointer, false}});
  const JsonObject object = root.object();
  object.allow_only({"notes", "sampling_rate_hz", "seed", "channels"});
  if (const auto notes = object.find("notes")) notes->check_notes();

  LabSensorModel model;
  if (const auto rate = object.find("sampling_rate_hz"))
    model.sampling_rate = checked_number(*rate, [](double x) { return x > 0.0; }, "expected a positive number");
  if (const auto seed = object.find("seed")) {
    const json& raw = seed->raw();
    if (raw.is_number_unsigned()) model.seed = raw.get<std::uint64_t>();
    else if (raw.is_number_integer() && raw.get<std::int64_t>() >= 0) model.seed = static_cast<std::uint64_t>(raw.get<std::int64_t>());
    else seed->fail("expected a non-negative integer");
  }

  const JsonObject channels = object.at("channels").object();
  const std::vector<std::string> names = channels.keys();
  if (names.empty()) channels.fail("expected at least one channel");
  for (const auto& name : names) {
    const JsonObject entry = channels.at(name).object();
    entry.allow_only({"notes", "noise", "offset", "cfc"});
    if (const auto notes = entry.find("notes")) notes->check_notes();
    ChannelSensor channel;
    if (const auto noise = entry.find("noise"))
      channel.noise = checked_number(*noise, [](double x) { return x >= 0.0; }, "expected a non-negative number");
    if (const auto offset = entry.find("offset"))
      channel.offset = checked_number(*offset, [](double) { return true; }, "expected a number");
    if (const auto cfc = entry.find("cfc")) {
      channel.cfc = checked_number(*cfc, [](double x) { return x >= 0.0; }, "expected a non-negative number (0: no filter)");
      if (channel.cfc > 0.0 && !cfc_fits(1.0 / model.sampling_rate, channel.cfc))
        cfc->fail("CFC " + format_decimal(channel.cfc) + " needs a sampling rate above " +
                  minimum_rate_for(channel.cfc) + " Hz; the sensor samples at " +
                  format_decimal(model.sampling_rate) + " Hz");
    }
    model.channels.emplace(name, channel);
  }
  return model;
}

} // namespace cvs
