// The initial state: joint coordinates from absolute attitudes, and their defaults.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include "core/rotation.hpp"

namespace cvs::case_test {
namespace {

// ---- Initial state resolution -----------------------------------------------------------------

// A free A, an Euler joint A-B, a ball joint B-C and a pin C-D, all with tilted joint frames.
TEST_F(CaseLoaderTest, AbsoluteAttitudesRoundTripThroughJointCoordinates) {
  json text = json::parse(R"json({
    "name": "chain",
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [
      {"name": "A", "weight": 10, "inertia": [1, 1, 1]},
      {"name": "B", "weight": 10, "inertia": [1, 1, 1]},
      {"name": "C", "weight": 10, "inertia": [1, 1, 1]},
      {"name": "D", "weight": 10, "inertia": [1, 1, 1]}
    ],
    "joints": [
      {"name": "CD", "type": "pin", "parent": "C", "child": "D", "location_in_parent": [0, 0, 3],
       "location_in_child": [0, 0, -3], "frame_in_parent_ypr": [15, -5, 2], "frame_in_child_ypr": [0, 43, 0]},
      {"name": "AB", "type": "euler", "parent": "A", "child": "B", "location_in_parent": [0, -3.5, 1.7],
       "location_in_child": [1.3, 0, -9], "frame_in_parent_ypr": [-90, 90, 0], "frame_in_child_ypr": [0, 4.76, 0],
       "precession": {"symmetry_center": 27}, "nutation": {"symmetry_center": -70}},
      {"name": "BC", "type": "ball", "parent": "B", "child": "C", "location_in_parent": [0, 0, 3],
       "location_in_child": [0, 0, -3], "frame_in_parent_ypr": [0, -20, 0], "frame_in_child_ypr": [5, 0, 0]}
    ]
  })json");
  const Vec3 ypr_a(10, 20, -5), ypr_b(40, -30, 25), ypr_c(-15, 60, 5);
  const Vec3 omega_a(0.3, -0.2, 0.1), omega_b(-1, 2, 0.5), omega_c(0.4, 0.4, -0.7); // rad/s, own axes
  // D follows C on the pin at 35 deg, 2 rad/s, so its absolute attitude is consistent with the pin.
  const Mat3 attitude_c = ypr_matrix(ypr_c * deg);
  const Mat3 pin_parent_frame = ypr_matrix(Vec3(15, -5, 2) * deg), pin_child_frame = ypr_matrix(Vec3(0, 43, 0) * deg);
  const Mat3 c_to_d = pin_child_frame.transpose() * passive_y(35 * deg) * pin_parent_frame;
  const Mat3 attitude_d = c_to_d * attitude_c;
  const Vec3 omega_d = c_to_d * omega_c + pin_child_frame.transpose() * Vec3(0, 2, 0);
  auto degrees = [](const Vec3& v) { return json::array({v.x() / deg, v.y() / deg, v.z() / deg}); };
  text["initial_state"]["segments"] = {
      {"A", {{"orientation_ypr", degrees(ypr_a * deg)}, {"angular_velocity", degrees(omega_a)},
             {"position", {1, 2, 3}}, {"velocity", {4, 5, 6}}}},
      {"B", {{"orientation_ypr", degrees(ypr_b * deg)}, {"angular_velocity", degrees(omega_b)}}},
      {"C", {{"orientation_ypr", degrees(ypr_c * deg)}, {"angular_velocity", degrees(omega_c)}}},
      {"D", {{"orientation_ypr", degrees(ypr_angles(attitude_d))}, {"angular_velocity", degrees(omega_d)}}}};
  const Model model = load_case(write("case.json", text)).model;

  // Tree order: A.free, then AB, BC, CD whatever the listed order.
  ASSERT_EQ(model.joints.size(), 4u);
  EXPECT_EQ(model.joints[0].name, "A.free");
  EXPECT_EQ(model.joints[1].name, "AB");
  EXPECT_EQ(model.joints[2].name, "BC");
  EXPECT_EQ(model.joints[3].name, "CD");

  // Recompute every absolute attitude and angular velocity from the joint coordinates alone.
  const auto& free_state = model.initial_state[0];
  const Mat3 attitude_a = free_state.relative_rotation;
  const Vec3 recomputed_omega_a = attitude_a * free_state.angular_velocity;
  expect_matrix_near(attitude_a, ypr_matrix(ypr_a * deg), 1e-12);
  expect_vector_near(recomputed_omega_a, omega_a, 1e-12);
  expect_vector_near(free_state.position, Vec3(1, 2, 3) * inch, 1e-15);
  expect_vector_near(free_state.linear_velocity, Vec3(4, 5, 6) * inch, 1e-15);

  auto child_of = [](const Joint& joint, const Mat3& relative, const Vec3& relative_rate, const Mat3& parent_attitude,
                     const Vec3& parent_omega, Mat3& attitude, Vec3& omega) {
    const Mat3 parent_to_child = joint.frame_in_child.transpose() * relative * joint.frame_in_parent;
    attitude = parent_to_child * parent_attitude;
    omega = parent_to_child * parent_omega + joint.frame_in_child.transpose() * relative_rate;
  };
  // Euler (ATB EULRAD, z-x-z): R = Rz(spin) Rx(nutation) Rz(precession); rates along the precession,
  // nutation and spin axes.
  const Vec3 angles = model.initial_state[1].angles, rates = model.initial_state[1].rates;
  const Mat3 euler = passive_z(angles[2]) * passive_x(angles[1]) * passive_z(angles[0]);
  const Vec3 euler_rate = rates[0] * (euler * Vec3::UnitZ()) + rates[1] * (passive_z(angles[2]) * Vec3::UnitX()) +
                          rates[2] * Vec3::UnitZ();
  expect_matrix_near(model.initial_state[1].relative_rotation, euler, 1e-12);
  Mat3 attitude_b;
  Vec3 recomputed_omega_b;
  child_of(model.joints[1], euler, euler_rate, attitude_a, recomputed_omega_a, attitude_b, recomputed_omega_b);
  expect_matrix_near(attitude_b, ypr_matrix(ypr_b * deg), 1e-12);
  expect_vector_near(recomputed_omega_b, omega_b, 1e-12);
  // The branch nearest the centre of symmetry (27, -70, 0): nutation negative.
  EXPECT_LT(angles[1], 0.0);

  Mat3 recomputed_c;
  Vec3 recomputed_omega_c;
  child_of(model.joints[2], model.initial_state[2].relative_rotation, model.initial_state[2].rates, attitude_b,
           recomputed_omega_b, recomputed_c, recomputed_omega_c);
  expect_matrix_near(recomputed_c, attitude_c, 1e-12);
  expect_vector_near(recomputed_omega_c, omega_c, 1e-12);

  EXPECT_NEAR(model.initial_state[3].angles[0], 35 * deg, 1e-12);
  EXPECT_NEAR(model.initial_state[3].rates[0], 2.0, 1e-12);
  Mat3 recomputed_d;
  Vec3 recomputed_omega_d;
  child_of(model.joints[3], passive_y(model.initial_state[3].angles[0]), Vec3(0, model.initial_state[3].rates[0], 0),
           recomputed_c, recomputed_omega_c, recomputed_d, recomputed_omega_d);
  expect_matrix_near(recomputed_d, attitude_d, 1e-12);
  expect_vector_near(recomputed_omega_d, omega_d, 1e-12);
}

TEST_F(CaseLoaderTest, JointCoordinatesAndDefaults) {
  json text = json::parse(pendulum_case);
  text["initial_state"] = json::parse(R"({"joints": {"PT": {"angle": -54, "rate": 10},
                                                   "PB": {"rotation_ypr": [0, 0, 30], "angular_velocity": [0, 5, 0]}}})");
  Model model = load_case(write("case.json", text)).model;
  const int pin = index_of_joint(model, "PT"), ball = index_of_joint(model, "PB");
  EXPECT_NEAR(model.initial_state[pin].angles[0], -54 * deg, 1e-15);
  EXPECT_NEAR(model.initial_state[pin].rates[0], 10 * deg, 1e-15);
  expect_matrix_near(model.initial_state[pin].relative_rotation, passive_y(-54 * deg), 1e-15);
  expect_matrix_near(model.initial_state[ball].relative_rotation, ypr_matrix(0, 0, 30 * deg), 1e-15);
  expect_vector_near(model.initial_state[ball].rates, Vec3(0, 5 * deg, 0), 1e-15);

  // The same pendulum given by its absolute attitude (the README's two equivalent forms).
  text["initial_state"] = json::parse(R"({"segments": {"PEND": {"orientation_ypr": [0, -54, 0]}}})");
  model = load_case(write("case.json", text)).model;
  EXPECT_NEAR(model.initial_state[pin].angles[0], -54 * deg, 1e-12);
  expect_matrix_near(model.initial_state[ball].relative_rotation, Mat3::Identity(), 1e-15);
}

} // namespace
} // namespace cvs::case_test
