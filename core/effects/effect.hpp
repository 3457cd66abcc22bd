// The effect library: optional physical mechanisms a case may enable ("effects" in its JSON) and
// `cvs diagnose` fits when the baseline model misses the measurements. Each effect is one file
// in this folder that returns its descriptor; effect_library.cpp registers them, and
// joint_effect_support and bag_effect_support hold what the joint and the bag effects share.
//
// An effect attaches to one model element (a contact, a joint, a segment, an accelerometer, an
// air bag, a harness belt) and works through the Model's hooks (core/model.hpp: joint torque terms,
// contact force terms, sensor terms, air bag volume terms, belt compliance terms) or sets a value of
// its element (a belt's friction or limiter level), so the engine's pipeline stages know nothing of any particular effect.
#pragma once

#include "core/model.hpp"
#include "core/rotation.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cvs {

// airbag_contact: a bag's contact, named "<bag>.<contact>".
enum class EffectTarget { contact, joint, segment, accelerometer, airbag, belt, airbag_contact };

// Conversion constants of the descriptors' defaults and bounds (CVS units to SI).
inline constexpr double inch_in_meters = 0.0254;            // m
inline constexpr double pound_in_newtons = 4.4482216152605; // N
inline constexpr double pound_per_inch = pound_in_newtons / inch_in_meters; // N/m
inline constexpr double cubic_inch_per_psi = inch_in_meters * inch_in_meters * inch_in_meters /
                                             (pound_in_newtons / (inch_in_meters * inch_in_meters)); // m^3/Pa

struct EffectParameter {
  std::string name;      // the JSON key
  std::string dimension; // units.hpp dimension name: force, torque, angle, angular_speed, ...
  std::string meaning;
  double default_value = 0.0; // SI
  double lower = 0.0, upper = 0.0; // SI bounds (the diagnosis fits within them)
  bool fitted = true;    // false: the diagnosis keeps the default
  bool logarithmic = false; // fitted on a logarithmic scale (bounds span decades)
};

struct EffectDescriptor {
  std::string type;      // e.g. "contact_wall_friction"
  std::string meaning;   // one paragraph: what it represents physically
  std::string source;    // where its formula and the evidence for it come from
  EffectTarget target = EffectTarget::contact;
  std::vector<EffectParameter> parameters;
  // Why the effect cannot attach to `element` (an index of the target's kind), "" if it can.
  std::string (*check)(const Model& model, int element) = nullptr;
  // Enables it on `element` with `parameters` (SI, in the order of `parameters`).
  void (*enable)(Model& model, int element, const EffectParameters& parameters) = nullptr;
  // It only adds sensor terms to the recorded channels (the run itself is unchanged, so the
  // diagnosis applies it to a run it has); false for every effect on the model's physics.
  bool sensor_only = false;
};

// An effect as a case enables it.
struct EnabledEffect {
  std::string type;
  std::string on;                 // name of the element
  EffectParameters parameters{};  // SI, in the descriptor's order
};

// Every registered effect, in a stable order.
const std::vector<EffectDescriptor>& effect_library();
// The descriptor of `type`, or nullptr.
const EffectDescriptor* find_effect(std::string_view type);
// "contact", "joint", "segment", "accelerometer", "airbag" or "belt".
std::string target_name(EffectTarget target);
// The harness belt of index `element` (belts numbered through the harnesses in order, as
// element_names lists them).
HarnessBelt& harness_belt(Model& model, int element);
const HarnessBelt& harness_belt(const Model& model, int element);
// The air-bag contact of index `element` (contacts numbered through the bags in order).
AirbagContact& airbag_contact(Model& model, int element);
const AirbagContact& airbag_contact(const Model& model, int element);
// Names of the model's elements of a target kind, in index order (accelerometers: output names).
std::vector<std::string> element_names(const Model& model, EffectTarget target);
// Index of the element named `on`, or -1.
int find_element(const Model& model, EffectTarget target, const std::string& on);
// The check of an effect that attaches to every element of its kind (always "").
std::string attaches_to_any(const Model& model, int element);
// Enables `effect` in `model`; throws std::invalid_argument naming the problem (unknown type or
// element, an element it cannot attach to, a parameter outside its bounds).
void enable_effect(Model& model, const EnabledEffect& effect);

// The parabolic low-speed ramp the CVS friction laws use: sign(v) x (2 - x), x = min(1, |v|/V).
double parabolic_ramp(double speed, double full_speed);

} // namespace cvs
