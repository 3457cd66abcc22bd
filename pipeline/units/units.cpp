#include "pipeline/units/units.hpp"

#include "core/rotation.hpp"
#include "pipeline/joined_names.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace cvs {

namespace {

struct NamedFactor {
  const char* name;
  double si_per_unit;
};

// Base units a case may declare.
const std::vector<NamedFactor>& base_units(Dimension dimension) {
  static const std::vector<NamedFactor> length{
      {"in", meters_per_inch}, {"ft", 12 * meters_per_inch}, {"mm", 1e-3}, {"cm", 1e-2}, {"m", 1.0}};
  static const std::vector<NamedFactor> force{{"lb", newtons_per_pound}, {"N", 1.0}, {"kN", 1e3}};
  static const std::vector<NamedFactor> time{{"s", 1.0}, {"ms", 1e-3}};
  static const std::vector<NamedFactor> angle{{"deg", degree}, {"rad", 1.0}};
  switch (dimension) {
    case Dimension::length: return length;
    case Dimension::force: return force;
    case Dimension::time: return time;
    case Dimension::angle: return angle;
    default: throw std::invalid_argument("not a base dimension of a case's units");
  }
}

const char* base_dimension_name(Dimension dimension) {
  switch (dimension) {
    case Dimension::length: return "length";
    case Dimension::force: return "force";
    case Dimension::time: return "time";
    case Dimension::angle: return "angle";
    default: return "derived";
  }
}

// Units a result channel may be written in, SI first.
const std::vector<NamedFactor>& output_units(Dimension dimension) {
  static const std::vector<NamedFactor> length{{"m", 1.0}, {"in", meters_per_inch}, {"mm", 1e-3}, {"ft", 0.3048}};
  static const std::vector<NamedFactor> linear_speed{
      {"m/s", 1.0}, {"in/s", meters_per_inch}, {"ft/s", 0.3048}};
  static const std::vector<NamedFactor> acceleration{
      {"m/s^2", 1.0}, {"in/s^2", meters_per_inch}, {"g", standard_gravity}};
  static const std::vector<NamedFactor> force{{"N", 1.0}, {"lb", newtons_per_pound}};
  static const std::vector<NamedFactor> torque{{"N-m", 1.0}, {"in-lb", meters_per_inch * newtons_per_pound}};
  static const std::vector<NamedFactor> energy{{"J", 1.0}, {"in-lb", meters_per_inch * newtons_per_pound}};
  static const std::vector<NamedFactor> angle{{"rad", 1.0}, {"deg", degree}};
  static const std::vector<NamedFactor> angular_speed{{"rad/s", 1.0}, {"deg/s", degree}};
  static const std::vector<NamedFactor> angular_acceleration{{"rad/s^2", 1.0}, {"deg/s^2", degree}};
  static const std::vector<NamedFactor> dimensionless{{"1", 1.0}};
  static const std::vector<NamedFactor> pressure{{"Pa", 1.0}, {"kPa", 1e3}, {"psi", newtons_per_pound / (meters_per_inch * meters_per_inch)}};
  static const std::vector<NamedFactor> area{{"m^2", 1.0}, {"in^2", meters_per_inch * meters_per_inch}, {"cm^2", 1e-4}};
  static const std::vector<NamedFactor> volume{
      {"m^3", 1.0}, {"in^3", meters_per_inch * meters_per_inch * meters_per_inch}, {"L", 1e-3}};
  switch (dimension) {
    case Dimension::pressure: return pressure;
    case Dimension::area: return area;
    case Dimension::volume: return volume;
    case Dimension::length: return length;
    case Dimension::linear_speed: return linear_speed;
    case Dimension::acceleration: return acceleration;
    case Dimension::force: return force;
    case Dimension::torque: return torque;
    case Dimension::energy: return energy;
    case Dimension::angle: return angle;
    case Dimension::angular_speed: return angular_speed;
    case Dimension::angular_acceleration: return angular_acceleration;
    default: return dimensionless;
  }
}

} // namespace

double UnitSystem::factor(Dimension dimension) const {
  switch (dimension) {
    case Dimension::dimensionless: return 1.0;
    case Dimension::length: return length;
    case Dimension::force: return force;
    case Dimension::time: return time;
    case Dimension::angle: return angle;
    case Dimension::mass: return force * time * time / length;
    case Dimension::moment_of_inertia: return force * length * time * time;
    case Dimension::torque:
    case Dimension::energy: return force * length;
    case Dimension::spring_linear: return spring_coefficient(1);
    case Dimension::spring_quadratic: return spring_coefficient(2);
    case Dimension::spring_cubic: return spring_coefficient(3);
    case Dimension::viscous: return force * length * time / angle;
    case Dimension::angular_speed: return angle / time;
    case Dimension::angular_acceleration: return angle / (time * time);
    case Dimension::linear_speed: return length / time;
    case Dimension::acceleration: return length / (time * time);
    case Dimension::frequency: return 1.0 / time;
    case Dimension::pressure: return force / (length * length);
    case Dimension::area: return length * length;
    case Dimension::volume: return length * length * length;
    case Dimension::volume_compliance: return std::pow(length, 5) / force;
    case Dimension::linear_stiffness: return force / length;
  }
  return 1.0;
}

double UnitSystem::spring_coefficient(int power) const { return force * length / std::pow(angle, power); }

double UnitSystem::standard_gravity_in_case_units() const {
  return standard_gravity / factor(Dimension::acceleration);
}

double UnitSystem::mass_of_weight(double weight) const { return weight * force / standard_gravity; }

double base_unit_factor(Dimension dimension, const std::string& name) {
  for (const auto& unit : base_units(dimension))
    if (name == unit.name) return unit.si_per_unit;
  throw std::invalid_argument("unknown " + std::string(base_dimension_name(dimension)) + " unit \"" + name +
                              "\" (expected one of: " + joined(base_unit_names(dimension)) + ")");
}

std::vector<std::string> base_unit_names(Dimension dimension) {
  std::vector<std::string> names;
  for (const auto& unit : base_units(dimension)) names.emplace_back(unit.name);
  return names;
}

UnitSystem make_unit_system(const std::string& length, const std::string& force, const std::string& time,
                            const std::string& angle) {
  UnitSystem units;
  units.length = base_unit_factor(Dimension::length, length);
  units.force = base_unit_factor(Dimension::force, force);
  units.time = base_unit_factor(Dimension::time, time);
  units.angle = base_unit_factor(Dimension::angle, angle);
  units.length_name = length;
  units.force_name = force;
  units.time_name = time;
  units.angle_name = angle;
  return units;
}

Dimension output_dimension(OutputRequest::Kind kind, const std::string& component) {
  // Every component of a kind has the kind's dimension (r is a magnitude of x, y, z), except a
  // contact's deflection among its forces and the potentiometers' radius among their angles.
  using Kind = OutputRequest::Kind;
  switch (kind) {
    case Kind::segment_position: return Dimension::length;
    case Kind::segment_velocity: return Dimension::linear_speed;
    case Kind::segment_acceleration:
    case Kind::accelerometer: return Dimension::acceleration;
    case Kind::segment_orientation:
    case Kind::joint_angle: return component.ends_with("_rate") ? Dimension::angular_speed : Dimension::angle;
    case Kind::segment_angular_velocity: return Dimension::angular_speed;
    case Kind::segment_angular_acceleration: return Dimension::angular_acceleration;
    case Kind::joint_force: return Dimension::force;
    case Kind::joint_torque: return Dimension::torque;
    case Kind::energy: return Dimension::energy;
    case Kind::contact: return component == "deflection" ? Dimension::length : Dimension::force;
    case Kind::relative_orientation: return Dimension::angle;
    case Kind::potentiometers: return component == "radius" ? Dimension::length : Dimension::angle;
    case Kind::airbag:
      if (component == "pressure" || component == "absolute_pressure") return Dimension::pressure;
      if (component == "relative_volume_change" || component == "scale" || component == "full") return Dimension::dimensionless;
      if (component == "mass_in" || component == "mass_out") return Dimension::mass;
      if (component == "travel") return Dimension::length;
      return Dimension::volume;
    case Kind::airbag_contact:
      if (component == "area") return Dimension::area;
      if (component == "depth") return Dimension::length;
      if (component == "volume") return Dimension::volume;
      return Dimension::force;
    case Kind::prescribed_motion: return Dimension::length;
    case Kind::belt:
      if (component == "strain" || component == "points_in_play") return Dimension::dimensionless;
      if (component == "slip" || component == "slip_travel" || component == "stroke") return Dimension::length;
      return Dimension::force;
    case Kind::tie_point: return Dimension::length;
    case Kind::standard_belt:
      if (component == "strain") return Dimension::dimensionless;
      if (component == "length") return Dimension::length;
      if (component == "wrap_margin") return Dimension::angle;
      return Dimension::force;
    case Kind::plane_forces: return Dimension::force;
  }
  return Dimension::dimensionless;
}

std::vector<std::string> output_unit_names(Dimension dimension) {
  std::vector<std::string> names;
  for (const auto& unit : output_units(dimension)) names.emplace_back(unit.name);
  return names;
}

OutputUnit output_unit(OutputRequest::Kind kind, const std::string& component, const std::string& unit_name) {
  const auto& units = output_units(output_dimension(kind, component));
  if (unit_name == "SI") return {units.front().name, 1.0};
  for (const auto& unit : units)
    if (unit_name == unit.name) return {unit.name, 1.0 / unit.si_per_unit};
  throw std::invalid_argument("unit \"" + unit_name + "\" does not fit this output (expected one of: SI, " +
                              joined(output_unit_names(output_dimension(kind, component))) + ")");
}

} // namespace cvs
