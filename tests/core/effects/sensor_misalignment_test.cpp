// sensor_misalignment: the accelerometer's axes become D(yaw, pitch, roll) times the nominal ones.
// With D = passive_y(theta) for a pitch (core/rotation.hpp: rows [c 0 -s; 0 1 0; s 0 c]) the
// reading is D times the nominal reading: x' = cos theta x - sin theta z, y' = y,
// z' = sin theta x + cos theta z.
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace cvs {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

EffectParameters angles(double yaw, double pitch, double roll) { return test::effect_parameters({yaw, pitch, roll}); }

Model pendulum_with_accelerometer(const Mat3& nominal_axes) {
  Model model = test::pin_pendulum(3.0, 0.2, 0.4, 0.5, 0.0);
  OutputRequest sensor = test::output_request("sensor", OutputRequest::Kind::accelerometer, 0, {"x", "y", "z"});
  sensor.sensor_axes = nominal_axes;
  model.outputs = {sensor};
  return model;
}

class SensorMisalignment : public test::ScratchDirectoryTest {
 protected:
  // The verification compound pendulum (cases/verification/compound_pendulum.json, in/lb/deg)
  // with an accelerometer off its CG and the given effects, for 0.3 s.
  fs::path compound_pendulum(const std::string& name, const json& effects) {
    json text = test::committed_case_copy("verification/compound_pendulum");
    text["solver"]["end_time"] = 0.3;
    text["solver"]["output_interval"] = 0.001;
    text["outputs"].push_back(json::parse(R"({"name": "chest", "kind": "accelerometer", "segment": "PEND",
                                              "point": [4, 1, -10], "unit": "g"})"));
    if (!effects.is_null()) text["effects"] = effects;
    return write_json(name + ".json", text);
  }
};

TEST_F(SensorMisalignment, RotationPremultipliesTheNominalSensorAxes) {
  const Mat3 nominal = ypr_matrix(0.1, -0.2, 0.3);
  Model pitched = pendulum_with_accelerometer(nominal);
  enable_effect(pitched, {"sensor_misalignment", "sensor", angles(0.0, 6.0 * degree, 0.0)});
  EXPECT_LT((pitched.outputs[0].sensor_axes - passive_y(6.0 * degree) * nominal).cwiseAbs().maxCoeff(), 1e-15);
  Model turned = pendulum_with_accelerometer(nominal);
  enable_effect(turned, {"sensor_misalignment", "sensor", angles(5.0 * degree, -4.0 * degree, 3.0 * degree)});
  const Mat3 expected = passive_x(3.0 * degree) * passive_y(-4.0 * degree) * passive_z(5.0 * degree) * nominal;
  EXPECT_LT((turned.outputs[0].sensor_axes - expected).cwiseAbs().maxCoeff(), 1e-15);
  // Still a rotation; no hook is added (the change is in the axes).
  EXPECT_LT((turned.outputs[0].sensor_axes * turned.outputs[0].sensor_axes.transpose() - Mat3::Identity()).norm(), 1e-14);
  EXPECT_TRUE(turned.outputs[0].sensor_terms.empty());
  // The default (no rotation) leaves the axes as they were.
  Model untouched = pendulum_with_accelerometer(nominal);
  enable_effect(untouched, {"sensor_misalignment", "sensor", angles(0.0, 0.0, 0.0)});
  EXPECT_EQ(untouched.outputs[0].sensor_axes, nominal);
}


TEST_F(SensorMisalignment, PitchMixesXAndZOfTheSwingingPendulum) {
  const double pitch = 6.0; // deg, the report's chest accelerometer in run 8
  const LoadedCase nominal = load_case(compound_pendulum("nominal", json()));
  const LoadedCase pitched = load_case(compound_pendulum(
      "pitched", json::parse(R"([{"type": "sensor_misalignment", "on": "chest", "pitch": 6}])")));
  ASSERT_EQ(pitched.effects.size(), 1u);
  EXPECT_NEAR(pitched.effects[0].parameters[1], pitch * degree, 1e-15);
  const Results before = simulate(nominal.model);
  const Results after = simulate(pitched.model);
  const double c = std::cos(pitch * degree), s = std::sin(pitch * degree);
  const auto& x = before.find_channel("chest.x")->values;
  const auto& y = before.find_channel("chest.y")->values;
  const auto& z = before.find_channel("chest.z")->values;
  const auto& r = before.find_channel("chest.r")->values;
  double largest_x = 0.0, largest_z = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double scale = 1e-9 * (1.0 + r[k]);
    ASSERT_NEAR(after.find_channel("chest.x")->values[k], c * x[k] - s * z[k], scale) << k;
    ASSERT_NEAR(after.find_channel("chest.y")->values[k], y[k], scale) << k;
    ASSERT_NEAR(after.find_channel("chest.z")->values[k], s * x[k] + c * z[k], scale) << k;
    ASSERT_NEAR(after.find_channel("chest.r")->values[k], r[k], scale) << k; // a rotation keeps the magnitude
    largest_x = std::max(largest_x, std::abs(x[k]));
    largest_z = std::max(largest_z, std::abs(z[k]));
  }
  // Both components are large here (tangential and centripetal), so the mixing shows.
  EXPECT_GT(largest_x, 0.15);
  EXPECT_GT(largest_z, 0.15);
}

} // namespace
} // namespace cvs
