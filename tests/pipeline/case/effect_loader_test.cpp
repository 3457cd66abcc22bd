// The "effects" of a case: errors naming the file and JSON pointer, parameters in the case's
// units, the record of what was enabled, and effect_to_json's round trip.
#include "pipeline/case/effect_loader.hpp"

#include "core/effects/effect_library.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/units/units.hpp"
#include "tests/pipeline/case/case_loader_test_support.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace cvs {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr double inch_m = 0.0254;
constexpr double pound_n = 4.4482216152605;
constexpr double deg = std::numbers::pi / 180.0;

// In the report's units: a pendulum on a pin to the reference (PT) with a head on a ball joint
// (PB), a honeycomb contact, an accelerometer on the head and an energy output.
const char* const effects_case = R"json({
  "name": "effects",
  "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
  "segments": [
    {"name": "PEND", "weight": 180.37, "inertia": [389.55, 389.55, 10.0],
     "ellipsoids": [{"name": "sphere", "semi_axes": [3, 3, 3], "center": [0, 0, 5]}]},
    {"name": "HEAD", "weight": 10, "inertia": [1, 1, 1]}
  ],
  "joints": [
    {"name": "PT", "type": "pin", "parent": "reference", "child": "PEND",
     "location_in_parent": [0, 0, 0], "location_in_child": [0, 0, -62.6]},
    {"name": "PB", "type": "ball", "parent": "PEND", "child": "HEAD",
     "location_in_parent": [0, 0, 10], "location_in_child": [0, 0, -1]}
  ],
  "planes": [{"name": "wall", "corners": [[2.5, -5, 70.25], [2.5, 5, 70.25], [2.5, -5, 60.25]]}],
  "contacts": [
    {"name": "honeycomb", "type": "ellipsoid_plane", "plane": "wall", "segment": "PEND", "ellipsoid": "sphere",
     "force_deflection": {"table": [[0, 0], [1, 1000], [5, 1000]]}}
  ],
  "outputs": [
    {"name": "energy", "kind": "energy"},
    {"name": "head_acc", "kind": "accelerometer", "segment": "HEAD", "point": [0, 0, 0], "unit": "g"}
  ]
})json";

const std::string all_types =
    "contact_wall_friction, structural_mode, sensor_misalignment, asymmetric_joint, viscoelastic_joint, "
    "joint_hysteresis, pivot_friction, bag_fabric_stretch, bag_fabric_creep, chest_belt_compliance, "
    "belt_slip_friction, load_limiter_level, bag_liner_voids, panel_edge_droop";

class EffectLoader : public case_test::ScratchFolderTest {
 protected:
  EffectLoader() : ScratchFolderTest("cvs_effect_loader_") {}

  fs::path file() const { return directory_ / "case.json"; }
  fs::path write(json text, const json& effects) {
    if (!effects.is_null()) text["effects"] = effects;
    std::ofstream(file()) << text.dump(2);
    return file();
  }
  fs::path write_effects(const std::string& effects) { return write(json::parse(effects_case), json::parse(effects)); }
  LoadedCase load(const std::string& effects) { return load_case(write_effects(effects)); }

  // The CaseError message of the case with these effects, less the "<file>: " prefix; or "loaded".
  std::string error_of(const std::string& effects) {
    const fs::path path = write_effects(effects);
    try {
      load_case(path);
    } catch (const CaseError& error) {
      const std::string text = error.what();
      const std::string prefix = path.string() + ": ";
      EXPECT_EQ(text.rfind(prefix, 0), 0u) << text;
      EXPECT_EQ(error.file(), path);
      return text.substr(prefix.size());
    }
    return "loaded";
  }
};

TEST_F(EffectLoader, ErrorsNameTheFileThePointerAndTheChoices) {
  EXPECT_EQ(error_of(R"({"type": "pivot_friction"})"), "/effects: expected an array of effects");
  EXPECT_EQ(error_of(R"(["pivot_friction"])"), "/effects/0: expected an object with \"type\" and \"on\"");
  EXPECT_EQ(error_of(R"([{"type": "bearing", "on": "PT"}])"), "/effects/0/type: expected one of: " + all_types);
  EXPECT_EQ(error_of(R"([{"on": "PT"}])"), "/effects/0/type: expected one of: " + all_types);
  EXPECT_EQ(error_of(R"([{"type": 3, "on": "PT"}])"), "/effects/0/type: expected one of: " + all_types);
  EXPECT_EQ(error_of(R"([{"type": "pivot_friction", "on": "PT"}, {"type": "pivot_friction", "on": "PT", "torque": 3}])"),
            "/effects/1/torque: unknown key; pivot_friction takes: type, on, notes, coulomb, viscous, full_rate");
  EXPECT_EQ(error_of(R"([{"type": "contact_wall_friction", "on": "honeycomb", "force": "100 lb"}])"),
            "/effects/0/force: expected a number between 0 and 2000 lb");
  EXPECT_EQ(error_of(R"([{"type": "contact_wall_friction", "on": "honeycomb", "force": 2500}])"),
            "/effects/0/force: expected a number between 0 and 2000 lb");
  EXPECT_EQ(error_of(R"([{"type": "contact_wall_friction", "on": "honeycomb", "full_speed": 0.001}])"),
            "/effects/0/full_speed: expected a number between 0.01 and 100 in/s");
  EXPECT_EQ(error_of(R"([{"type": "pivot_friction", "on": "PT", "coulomb": -1}])"),
            "/effects/0/coulomb: expected a number between 0 and 2000 in-lb");
  EXPECT_EQ(error_of(R"([{"type": "pivot_friction", "on": "PT", "viscous": 101}])"),
            "/effects/0/viscous: expected a number between 0 and 100 in-lb-s/deg");
  EXPECT_EQ(error_of(R"([{"type": "joint_hysteresis", "on": "PB", "full_rate": 200}])"),
            "/effects/0/full_rate: expected a number between 0.1 and 100 deg/s");
  EXPECT_EQ(error_of(R"([{"type": "joint_hysteresis", "on": "PB", "loss": 0.95}])"),
            "/effects/0/loss: expected a number between 0 and 0.9");
  EXPECT_EQ(error_of(R"([{"type": "structural_mode", "on": "HEAD", "frequency": 10}])"),
            "/effects/0/frequency: expected a number between 20 and 1000 Hz");
  EXPECT_EQ(error_of(R"([{"type": "sensor_misalignment", "on": "head_acc", "pitch": null}])"),
            "/effects/0/pitch: expected a number between -20 and 20 deg");
  // "on": missing, unknown (the case's elements of that kind are listed), or the wrong element.
  EXPECT_EQ(error_of(R"([{"type": "pivot_friction"}])"), "/effects/0/on: expected the name of a joint: PT, PB");
  EXPECT_EQ(error_of(R"([{"type": "pivot_friction", "on": "PX"}])"), "/effects/0/on: no joint \"PX\"; the case has: PT, PB");
  EXPECT_EQ(error_of(R"([{"type": "pivot_friction", "on": "PB"}])"),
            "/effects/0/on: pivot_friction cannot attach to PB: not a pin joint to the reference");
  EXPECT_EQ(error_of(R"([{"type": "contact_wall_friction", "on": "wall"}])"),
            "/effects/0/on: no contact \"wall\"; the case has: honeycomb");
  EXPECT_EQ(error_of(R"([{"type": "sensor_misalignment", "on": "energy"}])"),
            "/effects/0/on: no accelerometer \"energy\"; the case has: head_acc");
  EXPECT_EQ(error_of(R"([{"type": "structural_mode", "on": "PEND"}])"),
            "/effects/0/on: structural_mode cannot attach to PEND: no accelerometer output on this segment sees the mode");
  EXPECT_EQ(error_of(R"([{"type": "structural_mode", "on": "HEAD", "notes": "arm bending"}])"), "loaded");
}

TEST_F(EffectLoader, ParametersAreReadInTheCaseUnitsAndDefaultsFillTheRest) {
  const LoadedCase loaded = load(R"([
    {"type": "contact_wall_friction", "on": "honeycomb", "force": 100},
    {"type": "pivot_friction", "on": "PT", "coulomb": 25, "viscous": 0.5, "full_rate": 2},
    {"type": "structural_mode", "on": "HEAD", "frequency": 120, "damping_ratio": 0.1},
    {"type": "sensor_misalignment", "on": "head_acc", "pitch": -6},
    {"type": "joint_hysteresis", "on": "PB", "loss": 0.25}
  ])");
  ASSERT_EQ(loaded.effects.size(), 5u);
  // 100 lb = 444.822 N; full_speed keeps its default of 2 in/s.
  EXPECT_EQ(loaded.effects[0].type, "contact_wall_friction");
  EXPECT_EQ(loaded.effects[0].on, "honeycomb");
  EXPECT_NEAR(loaded.effects[0].parameters[0], 444.822, 1e-3);
  EXPECT_NEAR(loaded.effects[0].parameters[1], 2 * inch_m, 1e-15);
  ASSERT_EQ(loaded.model.contacts[0].force_terms.size(), 1u);
  EXPECT_EQ(loaded.model.contacts[0].force_terms[0].parameters, loaded.effects[0].parameters);
  // in-lb, in-lb-s/deg, deg/s.
  EXPECT_NEAR(loaded.effects[1].parameters[0], 25 * inch_m * pound_n, 1e-12);
  EXPECT_NEAR(loaded.effects[1].parameters[1], 0.5 * inch_m * pound_n / deg, 1e-12);
  EXPECT_NEAR(loaded.effects[1].parameters[2], 2 * deg, 1e-15);
  ASSERT_EQ(loaded.model.joints[0].torque_terms.size(), 1u);
  // Hz and dimensionless; the participation keeps its default.
  EXPECT_NEAR(loaded.effects[2].parameters[0], 120.0, 1e-12);
  EXPECT_NEAR(loaded.effects[2].parameters[1], 0.1, 1e-15);
  EXPECT_NEAR(loaded.effects[2].parameters[2], find_effect("structural_mode")->parameters[2].default_value, 0.0);
  EXPECT_EQ(loaded.model.outputs[1].sensor_terms.size(), 1u);
  // deg: the head accelerometer's axes pitched -6 deg.
  EXPECT_NEAR(loaded.effects[3].parameters[1], -6 * deg, 1e-15);
  EXPECT_LT((loaded.model.outputs[1].sensor_axes - ypr_matrix(0, -6 * deg, 0)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(loaded.effects[4].parameters[0], 0.25, 1e-15);
  EXPECT_NEAR(loaded.effects[4].parameters[1], 5 * deg, 1e-15);
  EXPECT_EQ(loaded.model.joints[1].torque_terms.size(), 2u); // a ball joint: flexure and torsion
  EXPECT_EQ(loaded.units.length_name, "in");
}

TEST_F(EffectLoader, MillisecondCasesGiveRatesAndFrequenciesPerMillisecond) {
  json text = json::parse(effects_case);
  text["units"] = json::parse(R"({"length": "mm", "force": "N", "time": "ms", "angle": "rad"})");
  // The masses and inertias are now in N ms^2/mm; the values do not matter for the effects.
  const fs::path path = write(text, json::parse(R"([{"type": "structural_mode", "on": "HEAD", "frequency": 0.1},
                                                     {"type": "pivot_friction", "on": "PT", "full_rate": 0.001}])"));
  const LoadedCase loaded = load_case(path);
  EXPECT_NEAR(loaded.effects[0].parameters[0], 100.0, 1e-9);          // 0.1 per ms = 100 Hz
  EXPECT_NEAR(loaded.effects[1].parameters[2], 1.0, 1e-12);            // 0.001 rad/ms = 1 rad/s
  try {
    load_case(write(text, json::parse(R"([{"type": "structural_mode", "on": "HEAD", "frequency": 2}])")));
    ADD_FAILURE() << "loaded";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.message(), "expected a number between 0.02 and 1 1/ms");
    EXPECT_EQ(error.pointer(), "/effects/0/frequency");
  }
}

TEST_F(EffectLoader, EffectToJsonRoundTripsInTheCaseUnits) {
  const LoadedCase loaded = load(R"([
    {"type": "contact_wall_friction", "on": "honeycomb", "force": 123.456, "full_speed": 3},
    {"type": "pivot_friction", "on": "PT", "coulomb": 25, "viscous": 0.5, "full_rate": 2},
    {"type": "sensor_misalignment", "on": "head_acc", "yaw": 1.5, "pitch": -6, "roll": 2}
  ])");
  const UnitSystem& units = loaded.units;
  const json written = effect_to_json(loaded.effects[0], units);
  EXPECT_EQ(written, json::parse(R"({"type": "contact_wall_friction", "on": "honeycomb", "force": 123.456, "full_speed": 3})"));
  json all = json::array();
  for (const EnabledEffect& effect : loaded.effects) all.push_back(effect_to_json(effect, units));
  EXPECT_EQ(all[1], json::parse(R"({"type": "pivot_friction", "on": "PT", "coulomb": 25, "viscous": 0.5, "full_rate": 2})"));
  const LoadedCase again = load_case(write(json::parse(effects_case), all));
  ASSERT_EQ(again.effects.size(), loaded.effects.size());
  for (std::size_t e = 0; e < loaded.effects.size(); ++e) {
    EXPECT_EQ(again.effects[e].type, loaded.effects[e].type);
    EXPECT_EQ(again.effects[e].on, loaded.effects[e].on);
    for (std::size_t k = 0; k < 6; ++k)
      EXPECT_NEAR(again.effects[e].parameters[k], loaded.effects[e].parameters[k], 1e-14 * (1 + std::abs(loaded.effects[e].parameters[k])));
  }
  // Six significant digits, as a person writes them.
  EnabledEffect fitted = loaded.effects[1];
  fitted.parameters[0] = 1.0 / 3.0 * inch_m * pound_n;
  EXPECT_EQ(effect_to_json(fitted, units)["coulomb"].get<double>(), 0.333333);
  EXPECT_THROW(effect_to_json({"no_such_effect", "PT", {}}, units), std::invalid_argument);
}

TEST_F(EffectLoader, EffectsAtTheirBoundsRoundTripInEveryUnitSystem) {
  // The diagnosis fits within the bounds and writes what it found with effect_to_json; a value
  // at a bound, printed with six digits in a unit system where the bound is not round (20 deg
  // is 0.349066 rad, above 0.3490659 rad), must load again.
  for (const auto& unit_names : {std::array<const char*, 4>{"in", "lb", "s", "deg"},
                                 std::array<const char*, 4>{"m", "N", "s", "rad"},
                                 std::array<const char*, 4>{"mm", "kN", "ms", "rad"}}) {
    SCOPED_TRACE(unit_names[0]);
    json text = json::parse(effects_case);
    text["units"] = {{"length", unit_names[0]}, {"force", unit_names[1]}, {"time", unit_names[2]}, {"angle", unit_names[3]}};
    const fs::path path = write(text, json());
    LoadedCase loaded = load_case(path);
    const UnitSystem units = loaded.units;
    json effects = json::array();
    const auto at_bound = [&](const char* type, const char* on, bool upper) {
      const EffectDescriptor& descriptor = *find_effect(type);
      EnabledEffect effect{type, on, {}};
      for (std::size_t k = 0; k < descriptor.parameters.size(); ++k)
        effect.parameters[k] = upper ? descriptor.parameters[k].upper : descriptor.parameters[k].lower;
      effects.push_back(effect_to_json(effect, units));
    };
    for (bool upper : {false, true}) {
      at_bound("contact_wall_friction", "honeycomb", upper);
      at_bound("structural_mode", "HEAD", upper);
      at_bound("sensor_misalignment", "head_acc", upper);
      at_bound("asymmetric_joint", "PB", upper);
      at_bound("viscoelastic_joint", "PB", upper);
      at_bound("joint_hysteresis", "PB", upper);
      at_bound("pivot_friction", "PT", upper);
    }
    try {
      const LoadedCase again = load_case(write(text, effects));
      EXPECT_EQ(again.effects.size(), 14u);
      // Clamped into the bounds.
      for (const EnabledEffect& effect : again.effects) {
        const EffectDescriptor& descriptor = *find_effect(effect.type);
        for (std::size_t k = 0; k < descriptor.parameters.size(); ++k) {
          EXPECT_GE(effect.parameters[k], descriptor.parameters[k].lower);
          EXPECT_LE(effect.parameters[k], descriptor.parameters[k].upper);
        }
      }
    } catch (const CaseError& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

TEST_F(EffectLoader, EveryParameterHasAUnitInTheReportsUnits) {
  const UnitSystem report = make_unit_system("in", "lb", "s", "deg");
  std::map<std::string, std::string> units;
  for (const EffectDescriptor& descriptor : effect_library())
    for (const EffectParameter& parameter : descriptor.parameters) {
      EXPECT_NO_THROW(effect_parameter_factor(parameter, report)) << descriptor.type << "." << parameter.name;
      units[descriptor.type + "." + parameter.name] = effect_parameter_unit(parameter, report);
    }
  EXPECT_EQ(units.at("contact_wall_friction.force"), "lb");
  EXPECT_EQ(units.at("contact_wall_friction.full_speed"), "in/s");
  EXPECT_EQ(units.at("structural_mode.frequency"), "Hz");
  EXPECT_EQ(units.at("structural_mode.damping_ratio"), "");
  EXPECT_EQ(units.at("sensor_misalignment.pitch"), "deg");
  EXPECT_EQ(units.at("pivot_friction.coulomb"), "in-lb");
  EXPECT_EQ(units.at("pivot_friction.viscous"), "in-lb-s/deg");
  EXPECT_EQ(units.at("joint_hysteresis.full_rate"), "deg/s");
  EXPECT_EQ(units.at("viscoelastic_joint.doubling_rate"), "deg/s");
  const EffectParameter& force = find_effect("contact_wall_friction")->parameters[0];
  EXPECT_NEAR(effect_parameter_factor(force, report), pound_n, 1e-15);
  const EffectParameter& viscous = find_effect("pivot_friction")->parameters[1];
  EXPECT_NEAR(effect_parameter_factor(viscous, report), inch_m * pound_n / deg, 1e-15);
}

TEST_F(EffectLoader, TheVerificationCaseTakesEffectsWithoutChangingItsModelOtherwise) {
  // cases/verification/compound_pendulum.json, copied with its measured comparison dropped.
  json text = test::committed_case_copy("verification/compound_pendulum");
  const LoadedCase plain = load_case(write(text, json()));
  EXPECT_TRUE(plain.effects.empty());
  EXPECT_TRUE(plain.model.joints[0].torque_terms.empty());
  const LoadedCase with = load_case(write(text, json::parse(R"([{"type": "pivot_friction", "on": "PT"}])")));
  ASSERT_EQ(with.effects.size(), 1u);
  EXPECT_EQ(with.effects[0].parameters[0], find_effect("pivot_friction")->parameters[0].default_value);
  EXPECT_EQ(with.model.joints[0].torque_terms.size(), 1u);
  EXPECT_EQ(with.model.segments[0].mass, plain.model.segments[0].mass);
  EXPECT_EQ(with.model.solver.end_time, plain.model.solver.end_time);
}

} // namespace
} // namespace cvs
