#include "pipeline/units/measured_units.hpp"

#include "core/model.hpp"
#include "core/rotation.hpp"

#include <algorithm>

namespace cvs {

namespace {

// One project unit and every spelling that means it; the first spelling is the ISO-MME one.
struct UnitEntry {
  const char* name;
  Dimension dimension;
  double si_per_unit;
  std::vector<std::string_view> spellings;
};

constexpr double meters_per_foot = 12 * meters_per_inch;
constexpr double meters_per_micrometer = 1e-6;

// The table. "µ" appears both as U+00B5 (micro sign) and U+03BC (Greek mu), "°" as U+00B0.
const std::vector<UnitEntry>& unit_table() {
  static const std::vector<UnitEntry> table{
      // acceleration
      {"m/s^2", Dimension::acceleration, 1.0, {"m/(s*s)", "m/s^2", "m/s2", "m/s**2", "m/(s^2)", "m/s/s", "m/s\xc2\xb2"}},
      {"g", Dimension::acceleration, standard_gravity, {"g", "G"}},
      {"in/s^2", Dimension::acceleration, meters_per_inch, {"in/(s*s)", "in/s^2", "in/s2"}},
      // speed
      {"m/s", Dimension::linear_speed, 1.0, {"m/s"}},
      {"km/h", Dimension::linear_speed, 1.0 / 3.6, {"km/h", "kph"}},
      {"in/s", Dimension::linear_speed, meters_per_inch, {"in/s"}},
      {"ft/s", Dimension::linear_speed, meters_per_foot, {"ft/s"}},
      // length
      {"m", Dimension::length, 1.0, {"m"}},
      {"cm", Dimension::length, 1e-2, {"cm"}},
      {"mm", Dimension::length, 1e-3, {"mm"}},
      {"um", Dimension::length, meters_per_micrometer, {"\xc2\xb5m", "\xce\xbcm", "um"}},
      {"in", Dimension::length, meters_per_inch, {"in", "inch"}},
      {"ft", Dimension::length, meters_per_foot, {"ft"}},
      // force
      {"N", Dimension::force, 1.0, {"N"}},
      {"kN", Dimension::force, 1e3, {"kN"}},
      {"lb", Dimension::force, newtons_per_pound, {"lbf", "lb"}},
      // moment
      {"N-m", Dimension::torque, 1.0, {"Nm", "N*m", "N.m", "N-m", "N m"}},
      {"in-lb", Dimension::torque, meters_per_inch * newtons_per_pound, {"in*lbf", "in-lb", "in*lb", "lbf*in", "in-lbf"}},
      // energy
      {"J", Dimension::energy, 1.0, {"J"}},
      // angle
      {"deg", Dimension::angle, degree, {"deg", "\xc2\xb0", "degree", "degrees"}},
      {"rad", Dimension::angle, 1.0, {"rad"}},
      // angular speed and acceleration
      {"deg/s", Dimension::angular_speed, degree, {"deg/s", "\xc2\xb0/s"}},
      {"rad/s", Dimension::angular_speed, 1.0, {"rad/s"}},
      {"deg/s^2", Dimension::angular_acceleration, degree,
       {"deg/(s*s)", "deg/s^2", "deg/s2", "\xc2\xb0/(s*s)", "\xc2\xb0/s^2"}},
      {"rad/s^2", Dimension::angular_acceleration, 1.0, {"rad/(s*s)", "rad/s^2", "rad/s2"}},
      // time
      {"s", Dimension::time, 1.0, {"s", "sec"}},
      {"ms", Dimension::time, 1e-3, {"ms", "msec"}},
      {"Hz", Dimension::frequency, 1.0, {"Hz", "1/s"}},
      // mass
      {"kg", Dimension::mass, 1.0, {"kg"}},
      // pressure, area, volume (air bags)
      {"Pa", Dimension::pressure, 1.0, {"Pa"}},
      {"kPa", Dimension::pressure, 1e3, {"kPa"}},
      {"psi", Dimension::pressure, newtons_per_pound / (meters_per_inch * meters_per_inch), {"psi", "lbf/in^2", "lb/in^2"}},
      {"m^2", Dimension::area, 1.0, {"m^2", "m2", "m*m"}},
      {"in^2", Dimension::area, meters_per_inch * meters_per_inch, {"in^2", "in2", "in*in"}},
      {"m^3", Dimension::volume, 1.0, {"m^3", "m3"}},
      {"in^3", Dimension::volume, meters_per_inch * meters_per_inch * meters_per_inch, {"in^3", "in3"}},
      {"L", Dimension::volume, 1e-3, {"L", "l"}},
      // dimensionless
      {"1", Dimension::dimensionless, 1.0, {"1", "-", "none"}},
      {"%", Dimension::dimensionless, 1e-2, {"%"}},
  };
  return table;
}

MeasuredUnit unit_of(const UnitEntry& entry) {
  return {entry.name, entry.dimension, entry.si_per_unit, std::string(entry.spellings.front())};
}

std::string_view trimmed(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

} // namespace

std::optional<MeasuredUnit> find_measured_unit(std::string_view spelling) {
  spelling = trimmed(spelling);
  for (const auto& entry : unit_table())
    if (std::find(entry.spellings.begin(), entry.spellings.end(), spelling) != entry.spellings.end())
      return unit_of(entry);
  return std::nullopt;
}

double si_per_unit_or_one(std::string_view spelling) {
  const auto found = find_measured_unit(spelling);
  return found ? found->si_per_unit : 1.0;
}

std::optional<MeasuredUnit> measured_unit_named(std::string_view name) {
  for (const auto& entry : unit_table())
    if (name == entry.name) return unit_of(entry);
  return std::nullopt;
}

std::vector<std::string> measured_unit_names() {
  std::vector<std::string> names;
  for (const auto& entry : unit_table()) names.emplace_back(entry.name);
  return names;
}

std::string known_measured_units_text() {
  std::string text = "known units: ";
  bool first = true;
  for (const auto& name : measured_unit_names()) {
    text += (first ? "" : ", ") + name;
    first = false;
  }
  return text;
}

} // namespace cvs
