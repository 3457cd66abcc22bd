// The effect library's registry: complete descriptors, lookup by type and element, and the
// checks enable_effect makes before it touches a model.
#include "core/effects/effect_library.hpp"

#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace cvs {
namespace {

// A pendulum on a pin to the reference with a head on a ball joint and an elbow pin, a loose
// body on a free joint over a floor; an energy output and an accelerometer on the head.
Model library_model() {
  Model model;
  model.name = "library";
  model.segments.push_back(test::make_segment("pendulum", 10.0, Vec3(1.0, 1.0, 0.1)));
  model.segments.push_back(test::make_segment("head", 4.0, Vec3(0.02, 0.02, 0.01)));
  model.segments.push_back(test::make_segment("hand", 1.0, Vec3(0.01, 0.01, 0.01)));
  Segment loose = test::make_segment("loose", 2.0, Vec3(0.002, 0.002, 0.002));
  Ellipsoid sphere;
  sphere.name = "sphere";
  sphere.semi_axes = Vec3::Constant(0.05);
  loose.ellipsoids.push_back(sphere);
  model.segments.push_back(loose);
  model.joints.push_back(test::make_joint("pivot", JointType::pin, reference_frame, 0, Vec3::Zero(), Vec3(0, 0, -1)));
  model.joints.push_back(test::make_joint("neck", JointType::ball, 0, 1, Vec3(0, 0, 0.5), Vec3(0, 0, 0.1)));
  model.joints.push_back(test::make_joint("elbow", JointType::pin, 0, 2, Vec3(0, 0, 0.2), Vec3(0, 0, -0.1)));
  model.joints.push_back(test::make_joint("float", JointType::free, reference_frame, 3, Vec3::Zero(), Vec3::Zero()));
  model.initial_state.resize(4);
  model.initial_state[3].position = Vec3(0, 0, -1);
  model.planes.push_back({"floor", Vec3(-10, -10, 0), Vec3(-10, 10, 0), Vec3(10, -10, 0)});
  Contact contact;
  contact.name = "floor_contact";
  contact.segment = 3;
  contact.force_deflection = constant_function(1.0);
  model.contacts.push_back(contact);
  model.outputs = {test::output_request("energy", OutputRequest::Kind::energy, -1, {"total"}),
                   test::output_request("head_acc", OutputRequest::Kind::accelerometer, 1, {"x", "y", "z"})};
  finalize_model(model);
  return model;
}

// The message enable_effect throws, or "enabled".
std::string error_of(Model& model, const EnabledEffect& effect) {
  try {
    enable_effect(model, effect);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "enabled";
}

// The descriptor's defaults as an EffectParameters array.
EffectParameters defaults_of(const EffectDescriptor& descriptor) { return test::default_parameters(descriptor); }

TEST(EffectLibrary, EveryDescriptorIsCompleteAndItsDefaultsLieWithinTheBounds) {
  // What the diagnosis and the loader rely on: a meaning and a source for the report, one to
  // six parameters (EffectParameters holds six) with distinct names, lower < upper, the default
  // inside, logarithmic parameters strictly positive, and both functions set.
  ASSERT_EQ(effect_library().size(), 14u);
  for (const EffectDescriptor& descriptor : effect_library()) {
    SCOPED_TRACE(descriptor.type);
    EXPECT_FALSE(descriptor.type.empty());
    EXPECT_GT(descriptor.meaning.size(), 40u);
    EXPECT_GT(descriptor.source.size(), 10u);
    EXPECT_NE(descriptor.check, nullptr);
    EXPECT_NE(descriptor.enable, nullptr);
    ASSERT_GE(descriptor.parameters.size(), 1u);
    ASSERT_LE(descriptor.parameters.size(), std::tuple_size_v<EffectParameters>);
    std::set<std::string> names;
    for (const EffectParameter& parameter : descriptor.parameters) {
      SCOPED_TRACE(parameter.name);
      EXPECT_TRUE(names.insert(parameter.name).second) << "parameter name given twice";
      EXPECT_NE(parameter.name, "type");
      EXPECT_NE(parameter.name, "on");
      EXPECT_NE(parameter.name, "notes");
      EXPECT_FALSE(parameter.meaning.empty());
      EXPECT_FALSE(parameter.dimension.empty());
      EXPECT_LT(parameter.lower, parameter.upper);
      EXPECT_GE(parameter.default_value, parameter.lower);
      EXPECT_LE(parameter.default_value, parameter.upper);
      if (parameter.logarithmic) {
        EXPECT_GT(parameter.lower, 0.0);
      }
    }
  }
}

TEST(EffectLibrary, TypesAreUniqueAndEachFindsItsOwnDescriptor) {
  std::set<std::string> types;
  for (const EffectDescriptor& descriptor : effect_library()) {
    EXPECT_TRUE(types.insert(descriptor.type).second) << descriptor.type;
    EXPECT_EQ(find_effect(descriptor.type), &descriptor);
  }
  // One file per effect, named after the type (core/effects/<type>.cpp).
  EXPECT_EQ(types, (std::set<std::string>{"contact_wall_friction", "structural_mode", "sensor_misalignment",
                                          "asymmetric_joint", "viscoelastic_joint", "joint_hysteresis",
                                          "pivot_friction", "bag_fabric_stretch", "bag_fabric_creep",
                                          "chest_belt_compliance", "belt_slip_friction", "load_limiter_level",
                                          "bag_liner_voids", "panel_edge_droop"}));
  EXPECT_EQ(find_effect("no_such_effect"), nullptr);
  EXPECT_EQ(find_effect(""), nullptr);
  EXPECT_EQ(find_effect("Pivot_Friction"), nullptr); // case-sensitive, as JSON keys are
}

TEST(EffectLibrary, TargetsAndElementNames) {
  EXPECT_EQ(target_name(EffectTarget::contact), "contact");
  EXPECT_EQ(target_name(EffectTarget::joint), "joint");
  EXPECT_EQ(target_name(EffectTarget::segment), "segment");
  EXPECT_EQ(target_name(EffectTarget::accelerometer), "accelerometer");
  EXPECT_EQ(target_name(EffectTarget::airbag), "airbag");
  EXPECT_EQ(target_name(EffectTarget::belt), "belt");
  EXPECT_EQ(target_name(EffectTarget::airbag_contact), "airbag_contact");
  EXPECT_EQ(find_effect("panel_edge_droop")->target, EffectTarget::airbag_contact);
  for (const char* type : {"chest_belt_compliance", "belt_slip_friction", "load_limiter_level"})
    EXPECT_EQ(find_effect(type)->target, EffectTarget::belt) << type;
  EXPECT_EQ(find_effect("contact_wall_friction")->target, EffectTarget::contact);
  EXPECT_EQ(find_effect("structural_mode")->target, EffectTarget::segment);
  EXPECT_EQ(find_effect("sensor_misalignment")->target, EffectTarget::accelerometer);
  for (const char* type : {"asymmetric_joint", "viscoelastic_joint", "joint_hysteresis", "pivot_friction"})
    EXPECT_EQ(find_effect(type)->target, EffectTarget::joint) << type;
  for (const char* type : {"bag_fabric_stretch", "bag_fabric_creep", "bag_liner_voids"})
    EXPECT_EQ(find_effect(type)->target, EffectTarget::airbag) << type;

  const Model model = library_model();
  EXPECT_EQ(element_names(model, EffectTarget::joint), (std::vector<std::string>{"pivot", "neck", "elbow", "float"}));
  EXPECT_EQ(element_names(model, EffectTarget::segment),
            (std::vector<std::string>{"pendulum", "head", "hand", "loose"}));
  EXPECT_EQ(element_names(model, EffectTarget::contact), std::vector<std::string>{"floor_contact"});
  // Accelerometers are indexed as outputs: other outputs hold an empty name.
  EXPECT_EQ(element_names(model, EffectTarget::accelerometer), (std::vector<std::string>{"", "head_acc"}));
  EXPECT_EQ(find_element(model, EffectTarget::accelerometer, "head_acc"), 1);
  EXPECT_EQ(find_element(model, EffectTarget::accelerometer, "energy"), -1); // not an accelerometer
  EXPECT_EQ(find_element(model, EffectTarget::accelerometer, ""), -1);       // the empty placeholder
  EXPECT_EQ(find_element(model, EffectTarget::joint, "elbow"), 2);
  EXPECT_EQ(find_element(model, EffectTarget::joint, "head"), -1); // a segment, not a joint
  EXPECT_EQ(find_element(model, EffectTarget::segment, "head"), 1);
}

TEST(EffectLibrary, EnableEffectRejectsWhatCannotAttach) {
  Model model = library_model();
  const EffectParameters pivot = defaults_of(*find_effect("pivot_friction"));
  EXPECT_EQ(error_of(model, {"bearing_friction", "pivot", pivot}), "no effect \"bearing_friction\" in the library");
  EXPECT_EQ(error_of(model, {"pivot_friction", "hinge", pivot}), "effect pivot_friction: no joint \"hinge\" in the model");
  EXPECT_EQ(error_of(model, {"pivot_friction", "neck", pivot}),
            "effect pivot_friction cannot attach to neck: not a pin joint to the reference");
  EXPECT_EQ(error_of(model, {"pivot_friction", "elbow", pivot}),
            "effect pivot_friction cannot attach to elbow: not a pin joint to the reference");
  EXPECT_EQ(error_of(model, {"joint_hysteresis", "float", defaults_of(*find_effect("joint_hysteresis"))}),
            "effect joint_hysteresis cannot attach to float: a free joint has no spring");
  EXPECT_EQ(error_of(model, {"viscoelastic_joint", "float", defaults_of(*find_effect("viscoelastic_joint"))}),
            "effect viscoelastic_joint cannot attach to float: a free joint has no spring");
  EXPECT_EQ(error_of(model, {"asymmetric_joint", "float", defaults_of(*find_effect("asymmetric_joint"))}),
            "effect asymmetric_joint cannot attach to float: only pin and ball joints have a flexure side");
  EXPECT_EQ(error_of(model, {"structural_mode", "pendulum", defaults_of(*find_effect("structural_mode"))}),
            "effect structural_mode cannot attach to pendulum: no accelerometer output on this segment sees the mode");
  EXPECT_EQ(error_of(model, {"sensor_misalignment", "energy", defaults_of(*find_effect("sensor_misalignment"))}),
            "effect sensor_misalignment: no accelerometer \"energy\" in the model");
  EXPECT_EQ(error_of(model, {"contact_wall_friction", "floor", defaults_of(*find_effect("contact_wall_friction"))}),
            "effect contact_wall_friction: no contact \"floor\" in the model"); // the plane, not the contact

  // Out of bounds, NaN and infinity: named by the parameter, and the model is left untouched.
  EffectParameters misaligned{};
  misaligned[1] = 21.0 * degree; // pitch beyond +-20 deg
  EXPECT_EQ(error_of(model, {"sensor_misalignment", "head_acc", misaligned}),
            "effect sensor_misalignment: pitch is outside its bounds");
  misaligned[1] = 0.0;
  misaligned[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(model, {"sensor_misalignment", "head_acc", misaligned}),
            "effect sensor_misalignment: roll is outside its bounds");
  EffectParameters negative = pivot;
  negative[0] = -1.0; // a negative Coulomb torque would drive the swing
  EXPECT_EQ(error_of(model, {"pivot_friction", "pivot", negative}), "effect pivot_friction: coulomb is outside its bounds");
  EffectParameters infinite = defaults_of(*find_effect("structural_mode"));
  infinite[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of(model, {"structural_mode", "head", infinite}), "effect structural_mode: frequency is outside its bounds");
  EXPECT_TRUE(model.joints[0].torque_terms.empty());
  EXPECT_TRUE(model.outputs[1].sensor_terms.empty());
  EXPECT_EQ(model.outputs[1].sensor_axes, Mat3::Identity());
}

TEST(EffectLibrary, EnableEffectAddsTheHooksOfEachEffect) {
  // Joint effects add one term per spring axis (pin 1, ball 2) or one on the pin's axis; the
  // contact effect one force term; the mode one sensor term per accelerometer on the segment.
  Model model = library_model();
  const auto enable_defaults = [&model](const char* type, const char* on) {
    enable_effect(model, {type, on, defaults_of(*find_effect(type))});
  };
  enable_defaults("pivot_friction", "pivot");
  enable_defaults("joint_hysteresis", "neck");
  enable_defaults("viscoelastic_joint", "elbow");
  enable_defaults("asymmetric_joint", "neck");
  enable_defaults("contact_wall_friction", "floor_contact");
  enable_defaults("structural_mode", "head");
  ASSERT_EQ(model.joints[0].torque_terms.size(), 1u);
  EXPECT_EQ(model.joints[0].torque_terms[0].axis, 0);
  ASSERT_EQ(model.joints[1].torque_terms.size(), 3u); // hysteresis on flexure and torsion, asymmetry on flexure
  EXPECT_EQ(model.joints[1].torque_terms[0].axis, 0);
  EXPECT_EQ(model.joints[1].torque_terms[1].axis, 1);
  EXPECT_EQ(model.joints[1].torque_terms[2].axis, 0);
  EXPECT_EQ(model.joints[2].torque_terms.size(), 1u);
  EXPECT_EQ(model.contacts[0].force_terms.size(), 1u);
  EXPECT_EQ(model.outputs[1].sensor_terms.size(), 1u);
  EXPECT_TRUE(model.outputs[0].sensor_terms.empty());
  // The parameters travel with the hook, in the descriptor's order.
  EXPECT_EQ(model.joints[0].torque_terms[0].parameters, defaults_of(*find_effect("pivot_friction")));

  // A value at a bound passes (with the relative slack for printed values).
  EffectParameters at_bound{};
  at_bound[1] = 20.0 * degree * (1.0 + 1e-12);
  EXPECT_EQ(error_of(model, {"sensor_misalignment", "head_acc", at_bound}), "enabled");
}

TEST(EffectLibrary, ParabolicRampIsOddAndReachesOneAtTheFullSpeed) {
  // sign(v) x (2 - x), x = min(1, |v| / V): 0 at rest, 3/4 at half speed, 1 from V on, slope 2/V at 0.
  const double full = 0.2;
  EXPECT_EQ(parabolic_ramp(0.0, full), 0.0);
  EXPECT_NEAR(parabolic_ramp(0.1, full), 0.75, 1e-15);
  EXPECT_NEAR(parabolic_ramp(-0.1, full), -0.75, 1e-15);
  EXPECT_NEAR(parabolic_ramp(0.2, full), 1.0, 1e-15);
  EXPECT_EQ(parabolic_ramp(5.0, full), 1.0);
  EXPECT_EQ(parabolic_ramp(-5.0, full), -1.0);
  EXPECT_NEAR(parabolic_ramp(1e-9, full) / 1e-9, 2.0 / full, 1e-6);
  // Continuous at V and monotonic below it.
  EXPECT_NEAR(parabolic_ramp(full * (1 - 1e-9), full), 1.0, 1e-12);
  for (double v = 0.0; v < full; v += full / 50) EXPECT_LT(parabolic_ramp(v, full), parabolic_ramp(v + full / 50, full));
}

} // namespace
} // namespace cvs
