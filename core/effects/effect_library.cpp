#include "core/effects/effect_library.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cvs {

const std::vector<EffectDescriptor>& effect_library() {
  static const std::vector<EffectDescriptor> library{
      contact_wall_friction_effect(), structural_mode_effect(),  sensor_misalignment_effect(),
      asymmetric_joint_effect(),      viscoelastic_joint_effect(), joint_hysteresis_effect(),
      pivot_friction_effect(),        bag_fabric_stretch_effect(), bag_fabric_creep_effect(),
      chest_belt_compliance_effect(), belt_slip_friction_effect(), load_limiter_level_effect(),
      bag_liner_voids_effect(),       panel_edge_droop_effect(),
  };
  return library;
}

const EffectDescriptor* find_effect(std::string_view type) {
  for (const auto& descriptor : effect_library())
    if (descriptor.type == type) return &descriptor;
  return nullptr;
}

std::string target_name(EffectTarget target) {
  switch (target) {
    case EffectTarget::contact: return "contact";
    case EffectTarget::joint: return "joint";
    case EffectTarget::segment: return "segment";
    case EffectTarget::accelerometer: return "accelerometer";
    case EffectTarget::airbag: return "airbag";
    case EffectTarget::belt: return "belt";
    case EffectTarget::airbag_contact: return "airbag_contact";
  }
  return "";
}

AirbagContact& airbag_contact(Model& model, int element) {
  for (Airbag& bag : model.airbags) {
    if (element < static_cast<int>(bag.contacts.size())) return bag.contacts[element];
    element -= static_cast<int>(bag.contacts.size());
  }
  throw std::out_of_range("no air-bag contact of that index");
}

const AirbagContact& airbag_contact(const Model& model, int element) {
  return airbag_contact(const_cast<Model&>(model), element);
}

const HarnessBelt& harness_belt(const Model& model, int element) {
  for (const Harness& harness : model.harnesses) {
    if (element < static_cast<int>(harness.belts.size())) return harness.belts[element];
    element -= static_cast<int>(harness.belts.size());
  }
  throw std::out_of_range("no harness belt of that index");
}

HarnessBelt& harness_belt(Model& model, int element) {
  return const_cast<HarnessBelt&>(harness_belt(static_cast<const Model&>(model), element));
}

std::vector<std::string> element_names(const Model& model, EffectTarget target) {
  std::vector<std::string> names;
  switch (target) {
    case EffectTarget::contact:
      for (const auto& contact : model.contacts) names.push_back(contact.name);
      break;
    case EffectTarget::joint:
      for (const auto& joint : model.joints) names.push_back(joint.name);
      break;
    case EffectTarget::segment:
      for (const auto& segment : model.segments) names.push_back(segment.name);
      break;
    case EffectTarget::accelerometer:
      for (const auto& output : model.outputs)
        names.push_back(output.kind == OutputRequest::Kind::accelerometer ? output.name : std::string());
      break;
    case EffectTarget::airbag:
      for (const auto& bag : model.airbags) names.push_back(bag.name);
      break;
    case EffectTarget::belt:
      for (const auto& harness : model.harnesses)
        for (const auto& belt : harness.belts) names.push_back(belt.name);
      break;
    case EffectTarget::airbag_contact:
      for (const auto& bag : model.airbags)
        for (const auto& contact : bag.contacts) names.push_back(bag.name + "." + contact.name);
      break;
  }
  return names;
}

int find_element(const Model& model, EffectTarget target, const std::string& on) {
  const std::vector<std::string> names = element_names(model, target);
  const auto found = std::find(names.begin(), names.end(), on);
  return found == names.end() || on.empty() ? -1 : static_cast<int>(found - names.begin());
}

std::string attaches_to_any(const Model&, int) { return ""; }

void enable_effect(Model& model, const EnabledEffect& effect) {
  const EffectDescriptor* descriptor = find_effect(effect.type);
  if (!descriptor) throw std::invalid_argument("no effect \"" + effect.type + "\" in the library");
  const int element = find_element(model, descriptor->target, effect.on);
  if (element < 0)
    throw std::invalid_argument("effect " + effect.type + ": no " + target_name(descriptor->target) + " \"" +
                                effect.on + "\" in the model");
  if (const std::string why = descriptor->check(model, element); !why.empty())
    throw std::invalid_argument("effect " + effect.type + " cannot attach to " + effect.on + ": " + why);
  for (std::size_t k = 0; k < descriptor->parameters.size(); ++k) {
    const EffectParameter& parameter = descriptor->parameters[k];
    const double value = effect.parameters[k];
    // A relative slack so that values printed with few digits at a bound still pass.
    const double slack = 1e-9 * std::max(std::abs(parameter.lower), std::abs(parameter.upper));
    if (!std::isfinite(value) || value < parameter.lower - slack || value > parameter.upper + slack)
      throw std::invalid_argument("effect " + effect.type + ": " + parameter.name + " is outside its bounds");
  }
  descriptor->enable(model, element, effect.parameters);
}

double parabolic_ramp(double speed, double full_speed) {
  const double x = std::min(1.0, std::abs(speed) / std::max(full_speed, 1e-12));
  return std::copysign(x * (2.0 - x), speed);
}

} // namespace cvs
