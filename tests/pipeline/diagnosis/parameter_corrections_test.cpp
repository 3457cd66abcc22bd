// pipeline/diagnosis/parameter_corrections: each correction changes exactly the model values it
// names by its factor (or delays the record), the fix states them in the case's units, and a bad
// correction entry is an error naming the file and the JSON path.
#include "pipeline/diagnosis/parameter_corrections.hpp"

#include "core/force_function.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/json/case_error.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace cvs {
namespace {

using json = nlohmann::json;

// The head/neck pendulum at 0 deg (test 8): three segments, the neck's two ball joints with
// springs, the honeycomb contact, the arm swinging in at the measured speed.
class ParameterCorrections : public testing::Test {
 protected:
  static void SetUpTestSuite() { loaded_ = new LoadedCase(load_case(test::committed_case_file("head_neck_pendulum/head_0deg_test8"))); }
  static void TearDownTestSuite() {
    delete loaded_;
    loaded_ = nullptr;
  }
  static const Model& model() { return loaded_->model; }
  static const UnitSystem& units() { return loaded_->units; }
  static int segment(const std::string& name) { return find_element(model(), EffectTarget::segment, name); }
  static int joint(const std::string& name) { return find_element(model(), EffectTarget::joint, name); }
  static EnabledEffect correction(const std::string& type, const std::string& on, double value) {
    EnabledEffect adjustment{type, on, {}};
    adjustment.parameters[0] = value;
    return adjustment;
  }

  static LoadedCase* loaded_;
};

LoadedCase* ParameterCorrections::loaded_ = nullptr;

TEST_F(ParameterCorrections, SegmentWeightScaleMultipliesTheSegmentsMassAndInertiaOnly) {
  Model changed = model();
  EXPECT_EQ(apply_adjustments(changed, {correction("segment_weight_scale", "HEAD", 1.15)}), 0.0);
  const int head = segment("HEAD");
  for (int s = 0; s < static_cast<int>(model().segments.size()); ++s) {
    const double factor = s == head ? 1.15 : 1.0;
    EXPECT_DOUBLE_EQ(changed.segments[s].mass, factor * model().segments[s].mass);
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(changed.segments[s].principal_moments[i], factor * model().segments[s].principal_moments[i]);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(changed.segments[s].inertia(i, j), factor * model().segments[s].inertia(i, j), 1e-15);
    }
  }
}

TEST_F(ParameterCorrections, JointStiffnessScaleMultipliesEverySpringCoefficientOfTheJoint) {
  Model changed = model();
  apply_adjustments(changed, {correction("joint_stiffness_scale", "NP", 0.7)});
  const int neck = joint("NP");
  for (int j = 0; j < static_cast<int>(model().joints.size()); ++j)
    for (int axis = 0; axis < 3; ++axis) {
      const double factor = j == neck ? 0.7 : 1.0;
      const JointSpring& was = model().joints[j].axes[axis].spring;
      const JointSpring& now = changed.joints[j].axes[axis].spring;
      EXPECT_DOUBLE_EQ(now.linear, factor * was.linear);
      EXPECT_DOUBLE_EQ(now.quadratic, factor * was.quadratic);
      EXPECT_DOUBLE_EQ(now.cubic, factor * was.cubic);
      EXPECT_EQ(now.stop, was.stop) << "the stop angle is not a stiffness";
    }
  EXPECT_GT(model().joints[neck].axes[0].spring.linear, 0.0);
}

TEST_F(ParameterCorrections, ContactForceScaleMultipliesTheForceAtEveryDeflection) {
  Model changed = model();
  apply_adjustments(changed, {correction("contact_force_scale", "honeycomb", 1.2)});
  for (double deflection : {0.001, 0.01, 0.03, 0.06, 0.2}) {
    const double was = evaluate(model().contacts[0].force_deflection, deflection);
    EXPECT_NEAR(evaluate(changed.contacts[0].force_deflection, deflection), 1.2 * was, 1e-9 * std::abs(was)) << deflection;
  }
  // The R and G factors are ratios: unchanged.
  EXPECT_EQ(evaluate(changed.contacts[0].energy_absorption, 0.03), evaluate(model().contacts[0].energy_absorption, 0.03));
}

TEST_F(ParameterCorrections, InitialVelocityScaleMultipliesTheMovingJointsRatesAndNeedsOne) {
  const int pivot = joint("PT");
  ASSERT_GT(model().initial_state[pivot].rates.norm(), 0.0);
  Model changed = model();
  apply_adjustments(changed, {correction("initial_velocity_scale", "PT", 1.1)});
  EXPECT_NEAR((changed.initial_state[pivot].rates - 1.1 * model().initial_state[pivot].rates).norm(), 0.0, 1e-12);
  // A joint at rest has no velocity to scale.
  const ParameterCorrection* scale = find_correction("initial_velocity_scale");
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->check(model(), pivot), "");
  EXPECT_NE(scale->check(model(), joint("NP")), "");
}

TEST_F(ParameterCorrections, RecordTimeOffsetLeavesTheModelAndDelaysEveryChannelByIt) {
  Model changed = model();
  EXPECT_DOUBLE_EQ(apply_adjustments(changed, {correction("record_time_offset", "record", 0.002)}), 0.002);
  EXPECT_EQ(changed.segments[0].mass, model().segments[0].mass);
  // A ramp v = 5 + 3 t on a 1 ms grid delayed 2.5 ms: v(t - 2.5 ms) inside, the first value before.
  Results results;
  Channel ramp;
  ramp.name = "ramp";
  for (int k = 0; k <= 20; ++k) {
    results.time.push_back(1e-3 * k);
    ramp.values.push_back(5.0 + 3.0 * results.time.back());
  }
  results.channels.push_back(ramp);
  delay_channels(results, 0.0025);
  const std::vector<double>& delayed = results.channels[0].values;
  for (int k = 0; k <= 20; ++k) {
    const double t = 1e-3 * k;
    EXPECT_NEAR(delayed[k], t < 0.0025 ? 5.0 : 5.0 + 3.0 * (t - 0.0025), 1e-12) << t;
  }
}

TEST_F(ParameterCorrections, TheFixStatesTheCorrectedValuesInTheCasesUnits) {
  const json entry = correction_to_json(model(), correction("segment_weight_scale", "HEAD", 1.15), 0.01, units());
  EXPECT_EQ(entry["correction"], "segment_weight_scale");
  EXPECT_EQ(entry["on"], "HEAD");
  EXPECT_DOUBLE_EQ(entry["factor"].get<double>(), 1.15);
  EXPECT_DOUBLE_EQ(entry["uncertainty"].get<double>(), 0.01);
  // The model's head weighs 9.67 lb (report Table 3-1): 11.1205 lb after; inertia in lb-in-s^2.
  EXPECT_NEAR(entry["corrected"]["weight"]["was"].get<double>(), 9.67, 1e-4);
  EXPECT_NEAR(entry["corrected"]["weight"]["now"].get<double>(), 1.15 * 9.67, 1e-4);
  EXPECT_EQ(entry["corrected"]["weight"]["unit"], "lb");
  EXPECT_EQ(entry["corrected"]["inertia"]["unit"], "lb-in-s^2");
  EXPECT_NEAR(entry["corrected"]["inertia"]["now"][0].get<double>(), 1.15 * entry["corrected"]["inertia"]["was"][0].get<double>(), 1e-5);
  // A time offset in the case's time unit, the record's origin shifted back by it.
  const json offset = correction_to_json(model(), correction("record_time_offset", "record", 0.0015), 0.0, units());
  EXPECT_DOUBLE_EQ(offset["offset"].get<double>(), 0.0015);
  EXPECT_EQ(offset["unit"], "s");
  EXPECT_DOUBLE_EQ(offset["corrected"]["measured_time_origin"]["shift"].get<double>(), -0.0015);
}

TEST_F(ParameterCorrections, ReadingCorrectionsChecksEachEntryAndNamesItsPath) {
  const std::vector<EnabledEffect> read = read_corrections(
      model(), json::array({{{"correction", "segment_weight_scale"}, {"on", "HEAD"}, {"factor", 1.15}}}), "truth.json", "/parameters", units());
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].type, "segment_weight_scale");
  EXPECT_DOUBLE_EQ(read[0].parameters[0], 1.15);
  const auto message = [&](const json& list) {
    try {
      read_corrections(model(), list, "truth.json", "/parameters", units());
    } catch (const CaseError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(json::array({{{"correction", "head_scale"}, {"on", "HEAD"}, {"factor", 1.1}}})).rfind("truth.json: /parameters/0/correction: expected one of: segment_weight_scale", 0), 0u);
  EXPECT_NE(message(json::array({{{"correction", "segment_weight_scale"}, {"on", "TORSO"}, {"factor", 1.1}}})).find("/parameters/0/on: expected one of: PEND, NECK, HEAD"), std::string::npos);
  EXPECT_NE(message(json::array({{{"correction", "segment_weight_scale"}, {"on", "HEAD"}, {"factor", 5.0}}})).find("/parameters/0/factor: expected a number between 0.5 and 2"), std::string::npos);
  EXPECT_NE(message(json::array({{{"correction", "segment_weight_scale"}, {"on", "HEAD"}, {"factor", 1.1}, {"mass", 2}}})).find("/parameters/0/mass: unknown key"), std::string::npos);
  EXPECT_NE(message(json::array({{{"correction", "initial_velocity_scale"}, {"on", "NP"}, {"factor", 1.1}}})).find("/parameters/0/on: initial_velocity_scale cannot apply to NP: the joint starts at rest"), std::string::npos);
  EXPECT_NE(message(json::object()).find("truth.json: /parameters: expected an array"), std::string::npos);
}

TEST_F(ParameterCorrections, EveryCorrectionHasOneFittedParameterWithBoundsAroundNoChange) {
  for (const ParameterCorrection& correction : parameter_corrections()) {
    const std::vector<EffectParameter>& parameters = adjustment_parameters(correction.type);
    ASSERT_EQ(parameters.size(), 1u) << correction.type;
    EXPECT_TRUE(parameters[0].fitted);
    // The default changes nothing: a factor of 1 or an offset of 0, inside the bounds.
    EXPECT_EQ(parameters[0].default_value, correction.target == CorrectionTarget::record ? 0.0 : 1.0) << correction.type;
    EXPECT_LT(parameters[0].lower, parameters[0].default_value);
    EXPECT_GT(parameters[0].upper, parameters[0].default_value);
    EXPECT_FALSE(correction.meaning.empty());
    EXPECT_EQ(find_effect(correction.type), nullptr) << "a correction is not an effect of the library";
  }
  EXPECT_THROW(adjustment_parameters("no_such_thing"), std::invalid_argument);
}

} // namespace
} // namespace cvs
