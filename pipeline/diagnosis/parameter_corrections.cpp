#include "pipeline/diagnosis/parameter_corrections.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/case/effect_loader.hpp"
#include "pipeline/joined_names.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/json/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cvs {

namespace {

double rounded(double value) { return std::stod(number_text(value)); }

EffectParameter quantity_of(const std::string& dimension) {
  EffectParameter quantity;
  quantity.dimension = dimension;
  return quantity;
}

// {was, now, unit} of one value or one vector, converted by a dimension of effect_loader.
nlohmann::json change_of(double was, double now, const std::string& dimension, const UnitSystem& units) {
  const EffectParameter quantity = quantity_of(dimension);
  const double factor = effect_parameter_factor(quantity, units);
  return {{"was", rounded(was / factor)}, {"now", rounded(now / factor)}, {"unit", effect_parameter_unit(quantity, units)}};
}
nlohmann::json change_of(const Vec3& was, const Vec3& now, const std::string& dimension, const UnitSystem& units) {
  const EffectParameter quantity = quantity_of(dimension);
  const double factor = effect_parameter_factor(quantity, units);
  nlohmann::json before = nlohmann::json::array(), after = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    before.push_back(rounded(was[i] / factor));
    after.push_back(rounded(now[i] / factor));
  }
  return {{"was", before}, {"now", after}, {"unit", effect_parameter_unit(quantity, units)}};
}

// ---- a segment's weight and inertia (one factor on both: a heavier or lighter part) ----
std::string any_segment(const Model&, int) { return ""; }
void scale_segment(Model& model, int segment, double factor) {
  Segment& part = model.segments[segment];
  part.mass *= factor;
  part.principal_moments *= factor;
  part.inertia *= factor;
}
nlohmann::json segment_values(const Model& model, int segment, double factor, const UnitSystem& units) {
  const Segment& part = model.segments[segment];
  const double weight = part.mass * standard_gravity;
  return {{"weight", change_of(weight, factor * weight, "force", units)},
          {"inertia", change_of(part.principal_moments, factor * part.principal_moments, "moment_of_inertia", units)}};
}

// ---- a joint's spring stiffness (one factor on every spring coefficient of its axes) ----
const char* const spring_terms[] = {"linear", "quadratic", "cubic"};
std::string has_spring(const Model& model, int joint) {
  const Joint& link = model.joints[joint];
  for (int axis = 0; axis < spring_axis_count(link.type); ++axis) {
    const JointSpring& spring = link.axes[axis].spring;
    if (spring.linear != 0.0 || spring.quadratic != 0.0 || spring.cubic != 0.0) return "";
  }
  return "the joint has no spring";
}
void scale_spring(Model& model, int joint, double factor) {
  Joint& link = model.joints[joint];
  for (int axis = 0; axis < spring_axis_count(link.type); ++axis) {
    JointSpring& spring = link.axes[axis].spring;
    spring.linear *= factor;
    spring.quadratic *= factor;
    spring.cubic *= factor;
  }
}
std::string axis_name(JointType type, int axis) {
  static const char* const ball[] = {"flexure", "torsion"};
  static const char* const euler[] = {"precession", "nutation", "spin"};
  if (type == JointType::ball) return ball[axis];
  if (type == JointType::euler) return euler[axis];
  return "flexure";
}
nlohmann::json spring_values(const Model& model, int joint, double factor, const UnitSystem& units) {
  const Joint& link = model.joints[joint];
  nlohmann::json values = nlohmann::json::object();
  for (int axis = 0; axis < spring_axis_count(link.type); ++axis) {
    const JointSpring& spring = link.axes[axis].spring;
    const double coefficients[] = {spring.linear, spring.quadratic, spring.cubic};
    for (int power = 0; power < 3; ++power)
      if (coefficients[power] != 0.0)
        values[axis_name(link.type, axis) + "." + spring_terms[power]] =
            change_of(coefficients[power], factor * coefficients[power], std::string("spring_") + spring_terms[power], units);
  }
  return values;
}

// ---- a contact's force level (one factor on its force-deflection function) ----
std::string any_contact(const Model&, int) { return ""; }
void scale_force(Model& model, int contact, double factor) {
  for (FunctionPart& part : model.contacts[contact].force_deflection.parts) {
    part.value *= factor;
    for (double& coefficient : part.coefficients) coefficient *= factor;
    for (double& y : part.y) y *= factor;
  }
}
nlohmann::json force_values(const Model& model, int contact, double factor, const UnitSystem& units) {
  // The function's largest force (tables: the largest point; else its value at the part's end).
  double largest = 0.0;
  for (const FunctionPart& part : model.contacts[contact].force_deflection.parts) {
    for (double y : part.y) largest = std::max(largest, std::abs(y));
    if (part.kind != FunctionPart::Kind::table && std::isfinite(part.end))
      largest = std::max(largest, std::abs(evaluate(model.contacts[contact].force_deflection, part.end)));
    if (part.kind == FunctionPart::Kind::constant) largest = std::max(largest, std::abs(part.value));
  }
  return {{"force_deflection", {{"multiply_forces_by", rounded(factor)}}},
          {"largest_force", change_of(largest, factor * largest, "force", units)}};
}

// ---- the initial velocity of a joint (one factor on its initial rates: the impact speed) ----
std::string is_moving(const Model& model, int joint) {
  const JointInitialState& start = model.initial_state[joint];
  if (start.rates.norm() > 0.0 || start.linear_velocity.norm() > 0.0 || start.angular_velocity.norm() > 0.0) return "";
  return "the joint starts at rest";
}
void scale_velocity(Model& model, int joint, double factor) {
  JointInitialState& start = model.initial_state[joint];
  start.rates *= factor;
  start.linear_velocity *= factor;
  start.angular_velocity *= factor;
}
nlohmann::json velocity_values(const Model& model, int joint, double factor, const UnitSystem& units) {
  const JointInitialState& start = model.initial_state[joint];
  const Joint& link = model.joints[joint];
  nlohmann::json values = nlohmann::json::object();
  if (link.type == JointType::free) {
    values["linear_velocity"] = change_of(start.linear_velocity, factor * start.linear_velocity, "linear_speed", units);
    values["angular_velocity"] = change_of(start.angular_velocity, factor * start.angular_velocity, "angular_speed", units);
  } else {
    values["angular_velocity"] = change_of(start.rates, factor * start.rates, "angular_speed", units);
  }
  return values;
}

// ---- the measured record's time origin (a trigger delay) ----
std::string the_record(const Model&, int) { return ""; }
nlohmann::json record_values(const Model&, int, double offset, const UnitSystem& units) {
  return {{"measured_time_origin", {{"shift", rounded(-offset / units.time)}, {"unit", units.time_name}}}};
}

EffectParameter factor_parameter(const std::string& meaning, double lower, double upper) {
  return {"factor", "dimensionless", meaning, 1.0, lower, upper, true, true};
}

} // namespace

const std::vector<ParameterCorrection>& parameter_corrections() {
  static const std::vector<ParameterCorrection> corrections{
      {"segment_weight_scale",
       "The segment's weight and moments of inertia are off by one factor (a heavier or lighter part than the "
       "model's: the commonest error of a component's measured mass properties).",
       CorrectionTarget::segment, factor_parameter("factor on the weight and the principal moments", 0.5, 2.0),
       any_segment, scale_segment, segment_values},
      {"joint_stiffness_scale",
       "The joint's springs are stiffer or softer than the model's by one factor on every coefficient (report "
       "Table 3-6 fits; a worn or a new part).",
       CorrectionTarget::joint, factor_parameter("factor on the linear, quadratic and cubic spring coefficients", 0.25, 4.0),
       has_spring, scale_spring, spring_values},
      {"contact_force_scale",
       "The contact's force-deflection function is higher or lower than the model's by one factor (a stiffer or "
       "softer padding or honeycomb batch).",
       CorrectionTarget::contact, factor_parameter("factor on the force-deflection function's forces", 0.5, 2.0),
       any_contact, scale_force, force_values},
      {"initial_velocity_scale",
       "The joint's initial velocity (the impact speed) is off by a factor: a speed trap or a release angle "
       "measured wrongly.",
       CorrectionTarget::joint, factor_parameter("factor on the joint's initial rates and velocities", 0.8, 1.25),
       is_moving, scale_velocity, velocity_values},
      {"record_time_offset",
       "The measured record's time zero is not the simulation's: the recorder triggered early or late (a "
       "trigger delay, common in labs). The model is not changed; its curves are compared delayed.",
       CorrectionTarget::record,
       {"offset", "time", "delay of the measured events after the simulated ones", 0.0, -0.01, 0.01, true, false},
       the_record, nullptr, record_values},
  };
  return corrections;
}

const ParameterCorrection* find_correction(std::string_view type) {
  for (const auto& correction : parameter_corrections())
    if (correction.type == type) return &correction;
  return nullptr;
}

std::string correction_target_name(CorrectionTarget target) {
  switch (target) {
    case CorrectionTarget::segment: return "segment";
    case CorrectionTarget::joint: return "joint";
    case CorrectionTarget::contact: return "contact";
    case CorrectionTarget::record: return "record";
  }
  return "";
}

std::vector<std::string> correction_element_names(const Model& model, CorrectionTarget target) {
  switch (target) {
    case CorrectionTarget::segment: return element_names(model, EffectTarget::segment);
    case CorrectionTarget::joint: return element_names(model, EffectTarget::joint);
    case CorrectionTarget::contact: return element_names(model, EffectTarget::contact);
    case CorrectionTarget::record: return {"record"};
  }
  return {};
}

const std::vector<EffectParameter>& adjustment_parameters(std::string_view type) {
  if (const EffectDescriptor* descriptor = find_effect(type)) return descriptor->parameters;
  if (const ParameterCorrection* correction = find_correction(type)) {
    // One parameter per correction, kept beside the library as a one-element list.
    static const std::vector<std::vector<EffectParameter>> lists = [] {
      std::vector<std::vector<EffectParameter>> all;
      for (const auto& entry : parameter_corrections()) all.push_back({entry.parameter});
      return all;
    }();
    return lists[static_cast<std::size_t>(correction - parameter_corrections().data())];
  }
  throw std::invalid_argument("no effect or parameter correction \"" + std::string(type) + "\"");
}

namespace {

int correction_element(const Model& model, const ParameterCorrection& correction, const std::string& on) {
  const std::vector<std::string> names = correction_element_names(model, correction.target);
  const auto found = std::find(names.begin(), names.end(), on);
  if (found == names.end()) throw std::invalid_argument(correction.type + ": no element \"" + on + "\"");
  return static_cast<int>(found - names.begin());
}

} // namespace

double apply_adjustments(Model& model, const std::vector<EnabledEffect>& adjustments) {
  double offset = 0.0;
  for (const EnabledEffect& adjustment : adjustments) {
    const ParameterCorrection* correction = find_correction(adjustment.type);
    if (!correction) {
      enable_effect(model, adjustment);
      continue;
    }
    const int element = correction_element(model, *correction, adjustment.on);
    if (correction->apply)
      correction->apply(model, element, adjustment.parameters[0]);
    else
      offset += adjustment.parameters[0];
  }
  return offset;
}

void delay_channels(Results& results, double offset) {
  if (offset == 0.0 || results.time.size() < 2) return;
  const std::vector<double>& time = results.time;
  const std::size_t n = time.size();
  std::vector<double> shifted(n);
  for (Channel& channel : results.channels) {
    if (channel.values.size() != n) continue;
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = time[i] - offset;
      if (t <= time.front()) {
        shifted[i] = channel.values.front();
        continue;
      }
      if (t >= time.back()) {
        shifted[i] = channel.values.back();
        continue;
      }
      while (k + 1 < n && time[k + 1] < t) ++k;
      while (k > 0 && time[k] > t) --k;
      const double fraction = (t - time[k]) / (time[k + 1] - time[k]);
      shifted[i] = channel.values[k] + fraction * (channel.values[k + 1] - channel.values[k]);
    }
    channel.values.swap(shifted);
  }
}

nlohmann::json correction_to_json(const Model& model, const EnabledEffect& correction, double uncertainty,
                                  const UnitSystem& units) {
  const ParameterCorrection* found = find_correction(correction.type);
  if (!found) throw std::invalid_argument("no parameter correction \"" + correction.type + "\"");
  const int element = correction_element(model, *found, correction.on);
  const double factor = effect_parameter_factor(found->parameter, units);
  nlohmann::json entry{{"correction", correction.type}, {"on", correction.on},
                       {found->parameter.name, rounded(correction.parameters[0] / factor)}};
  if (uncertainty > 0.0) entry["uncertainty"] = rounded(uncertainty / factor);
  if (const std::string unit = effect_parameter_unit(found->parameter, units); !unit.empty()) entry["unit"] = unit;
  entry["corrected"] = found->corrected_values(model, element, correction.parameters[0], units);
  return entry;
}

std::vector<EnabledEffect> read_corrections(const Model& model, const nlohmann::json& list, const std::filesystem::path& file,
                                            const std::string& pointer, const UnitSystem& units) {
  if (!list.is_array()) throw CaseError(file, pointer, "expected an array of corrections");
  std::vector<std::string> types;
  for (const auto& correction : parameter_corrections()) types.push_back(correction.type);
  std::vector<EnabledEffect> corrections;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& entry = list[i];
    const std::string at = child_pointer(pointer, std::to_string(i));
    if (!entry.is_object()) throw CaseError(file, at, "expected an object with \"correction\" and \"on\"");
    const ParameterCorrection* correction =
        entry.contains("correction") && entry["correction"].is_string() ? find_correction(entry["correction"].get<std::string>()) : nullptr;
    if (!correction) throw CaseError(file, child_pointer(at, "correction"), "expected one of: " + joined(types));
    const EffectParameter& parameter = correction->parameter;
    for (const auto& [key, value] : entry.items())
      if (key != "correction" && key != "on" && key != "notes" && key != parameter.name)
        throw CaseError(file, child_pointer(at, key), "unknown key; " + correction->type + " takes: on, " + parameter.name);
    const std::vector<std::string> names = correction_element_names(model, correction->target);
    if (!entry.contains("on") || !entry["on"].is_string() ||
        std::find(names.begin(), names.end(), entry["on"].get<std::string>()) == names.end())
      throw CaseError(file, child_pointer(at, "on"), "expected one of: " + joined(names));
    const std::string on = entry["on"].get<std::string>();
    const auto element = static_cast<int>(std::find(names.begin(), names.end(), on) - names.begin());
    if (const std::string why = correction->check(model, element); !why.empty())
      throw CaseError(file, child_pointer(at, "on"), correction->type + " cannot apply to " + on + ": " + why);
    const double factor = effect_parameter_factor(parameter, units);
    const std::string bounds = "a number between " + number_text(parameter.lower / factor) + " and " + number_text(parameter.upper / factor);
    if (!entry.contains(parameter.name) || !entry[parameter.name].is_number())
      throw CaseError(file, child_pointer(at, parameter.name), "expected " + bounds);
    const double value = entry[parameter.name].get<double>() * factor;
    if (!(value >= parameter.lower && value <= parameter.upper)) throw CaseError(file, child_pointer(at, parameter.name), "expected " + bounds);
    EnabledEffect adjustment{correction->type, on, {}};
    adjustment.parameters[0] = value;
    corrections.push_back(adjustment);
  }
  return corrections;
}

} // namespace cvs
