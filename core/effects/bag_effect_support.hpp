// What the effects on an air bag's fabric share: the fabric's volume compliance as a parameter.
#pragma once

#include "core/effects/effect.hpp"

#include <string>

namespace cvs {

// The "compliance" parameter (free volume gained per unit gauge pressure) with the bounds every
// fabric effect fits it within; `meaning` says which volume it gives (at once, or in the long term).
EffectParameter fabric_compliance_parameter(const std::string& meaning);

// The check of the fabric effects: a bag of the quasi-static analysis ("" if so).
std::string quasi_static_bag_only(const Model& model, int airbag);

// A descriptor's `enable` that adds a fabric volume term (its volume, and how its state advances
// over an accepted step; nullptr for a term without state) to the bag.
template <AirbagVolumeFunction volume, AirbagStateFunction advance>
void enable_volume_term(Model& model, int airbag, const EffectParameters& parameters) {
  model.airbags[airbag].volume_terms.push_back({volume, advance, parameters});
}

} // namespace cvs
