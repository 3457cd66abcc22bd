// The descriptors of the registered effects, one function per effect file. To add an effect,
// write core/effects/<type>.cpp returning its descriptor, declare it here and list it in
// effect_library.cpp.
#pragma once

#include "core/effects/effect.hpp"

namespace cvs {

EffectDescriptor contact_wall_friction_effect();
EffectDescriptor structural_mode_effect();
EffectDescriptor sensor_misalignment_effect();
EffectDescriptor asymmetric_joint_effect();
EffectDescriptor viscoelastic_joint_effect();
EffectDescriptor joint_hysteresis_effect();
EffectDescriptor pivot_friction_effect();
EffectDescriptor bag_fabric_stretch_effect();
EffectDescriptor bag_fabric_creep_effect();
EffectDescriptor chest_belt_compliance_effect();
EffectDescriptor belt_slip_friction_effect();
EffectDescriptor load_limiter_level_effect();
EffectDescriptor bag_liner_voids_effect();
EffectDescriptor panel_edge_droop_effect();

} // namespace cvs
