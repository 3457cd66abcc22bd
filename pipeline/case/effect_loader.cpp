#include "pipeline/case/effect_loader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/json/json_reader.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace cvs {

namespace {

// The units.hpp dimension of a descriptor's dimension name.
Dimension dimension_of(const std::string& name) {
  static const std::map<std::string, Dimension> dimensions{
      {"dimensionless", Dimension::dimensionless}, {"length", Dimension::length},
      {"force", Dimension::force},                 {"time", Dimension::time},
      {"angle", Dimension::angle},                 {"torque", Dimension::torque},
      {"viscous", Dimension::viscous},             {"angular_speed", Dimension::angular_speed},
      {"linear_speed", Dimension::linear_speed},   {"acceleration", Dimension::acceleration},
      {"frequency", Dimension::frequency},         {"volume_compliance", Dimension::volume_compliance},
      {"mass", Dimension::mass},                   {"moment_of_inertia", Dimension::moment_of_inertia},
      {"spring_linear", Dimension::spring_linear}, {"spring_quadratic", Dimension::spring_quadratic},
      {"spring_cubic", Dimension::spring_cubic},   {"linear_stiffness", Dimension::linear_stiffness}};
  const auto found = dimensions.find(name);
  if (found == dimensions.end()) throw std::logic_error("effect parameter of unknown dimension " + name);
  return found->second;
}

// A unit's name in a file's unit system, for messages: "lb", "in-lb", "deg/s", "Hz"...
std::string unit_name(const std::string& dimension, const UnitSystem& units) {
  if (dimension == "dimensionless") return "";
  if (dimension == "length") return units.length_name;
  if (dimension == "force") return units.force_name;
  if (dimension == "time") return units.time_name;
  if (dimension == "angle") return units.angle_name;
  if (dimension == "torque") return units.length_name + "-" + units.force_name;
  if (dimension == "viscous") return units.length_name + "-" + units.force_name + "-" + units.time_name + "/" + units.angle_name;
  if (dimension == "angular_speed") return units.angle_name + "/" + units.time_name;
  if (dimension == "linear_speed") return units.length_name + "/" + units.time_name;
  if (dimension == "acceleration") return units.length_name + "/" + units.time_name + "^2";
  if (dimension == "frequency") return units.time_name == "s" ? "Hz" : "1/" + units.time_name;
  if (dimension == "mass") return units.force_name + "-" + units.time_name + "^2/" + units.length_name;
  if (dimension == "moment_of_inertia") return units.force_name + "-" + units.length_name + "-" + units.time_name + "^2";
  if (dimension == "spring_linear") return units.length_name + "-" + units.force_name + "/" + units.angle_name;
  if (dimension == "spring_quadratic") return units.length_name + "-" + units.force_name + "/" + units.angle_name + "^2";
  if (dimension == "spring_cubic") return units.length_name + "-" + units.force_name + "/" + units.angle_name + "^3";
  if (dimension == "linear_stiffness") return units.force_name + "/" + units.length_name;
  if (dimension == "volume_compliance")
    return units.length_name + "^3/" + (units.length_name == "in" && units.force_name == "lb" ? std::string("psi")
                                        : "(" + units.force_name + "/" + units.length_name + "^2)");
  return dimension;
}

} // namespace

void enable_effects(LoadedCase& loaded, const nlohmann::json& effects, const std::filesystem::path& source_file,
                    const UnitSystem& units, const std::string& pointer) {
  if (!effects.is_array()) throw CaseError(source_file, pointer, "expected an array of effects");
  std::vector<std::string> types;
  for (const auto& descriptor : effect_library()) types.push_back(descriptor.type);
  for (std::size_t i = 0; i < effects.size(); ++i) {
    const nlohmann::json& entry = effects[i];
    const std::string at = child_pointer(pointer, std::to_string(i));
    auto fail = [&](const std::string& where, const std::string& message) -> void {
      throw CaseError(source_file, where, message);
    };
    if (!entry.is_object()) fail(at, "expected an object with \"type\" and \"on\"");
    if (!entry.contains("type") || !entry["type"].is_string())
      fail(child_pointer(at, "type"), "expected one of: " + joined(types));
    const EffectDescriptor* descriptor = find_effect(entry["type"].get<std::string>());
    if (!descriptor) fail(child_pointer(at, "type"), "expected one of: " + joined(types));
    std::vector<std::string> allowed{"type", "on", "notes"};
    for (const auto& parameter : descriptor->parameters) allowed.push_back(parameter.name);
    for (const auto& [key, value] : entry.items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(child_pointer(at, key), "unknown key; " + descriptor->type + " takes: " + joined(allowed));
    EnabledEffect effect;
    effect.type = descriptor->type;
    const std::vector<std::string> names = element_names(loaded.model, descriptor->target);
    std::vector<std::string> candidates;
    for (const auto& name : names)
      if (!name.empty()) candidates.push_back(name);
    if (!entry.contains("on") || !entry["on"].is_string())
      fail(child_pointer(at, "on"), "expected the name of a " + target_name(descriptor->target) + ": " + joined(candidates));
    effect.on = entry["on"].get<std::string>();
    const int element = find_element(loaded.model, descriptor->target, effect.on);
    if (element < 0)
      fail(child_pointer(at, "on"), "no " + target_name(descriptor->target) + " \"" + effect.on + "\"; the case has: " + joined(candidates));
    if (const std::string why = descriptor->check(loaded.model, element); !why.empty())
      fail(child_pointer(at, "on"), descriptor->type + " cannot attach to " + effect.on + ": " + why);
    for (std::size_t k = 0; k < descriptor->parameters.size(); ++k) {
      const EffectParameter& parameter = descriptor->parameters[k];
      effect.parameters[k] = parameter.default_value;
      if (!entry.contains(parameter.name)) continue;
      const double factor = units.factor(dimension_of(parameter.dimension));
      const std::string unit = unit_name(parameter.dimension, units);
      const std::string bounds = "between " + number_text(parameter.lower / factor) + " and " +
                                 number_text(parameter.upper / factor) + (unit.empty() ? "" : " " + unit);
      const nlohmann::json& value = entry[parameter.name];
      if (!value.is_number()) fail(child_pointer(at, parameter.name), "expected a number " + bounds);
      const double si = value.get<double>() * factor;
      const double slack = 1e-5 * std::max(std::abs(parameter.lower), std::abs(parameter.upper)); // effect_to_json rounds to 6 digits (<= 5e-6)
      if (!std::isfinite(si) || si < parameter.lower - slack || si > parameter.upper + slack)
        fail(child_pointer(at, parameter.name), "expected a number " + bounds);
      effect.parameters[k] = std::clamp(si, parameter.lower, parameter.upper);
    }
    try {
      enable_effect(loaded.model, effect);
    } catch (const std::invalid_argument& error) {
      fail(at, error.what());
    }
    loaded.effects.push_back(effect);
  }
}

nlohmann::json effect_to_json(const EnabledEffect& effect, const UnitSystem& units) {
  nlohmann::json entry{{"type", effect.type}, {"on", effect.on}};
  const EffectDescriptor* descriptor = find_effect(effect.type);
  if (!descriptor) throw std::invalid_argument("no effect \"" + effect.type + "\" in the library");
  for (std::size_t k = 0; k < descriptor->parameters.size(); ++k) {
    const EffectParameter& parameter = descriptor->parameters[k];
    const double value = effect.parameters[k] / units.factor(dimension_of(parameter.dimension));
    // Six significant digits, as a person would write it.
    entry[parameter.name] = std::stod(number_text(value));
  }
  return entry;
}

std::string effect_parameter_unit(const EffectParameter& parameter, const UnitSystem& units) {
  return unit_name(parameter.dimension, units);
}

double effect_parameter_factor(const EffectParameter& parameter, const UnitSystem& units) {
  return units.factor(dimension_of(parameter.dimension));
}

} // namespace cvs
