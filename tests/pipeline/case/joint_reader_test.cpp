// Joints, among them joints to the reference written in CVS order.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include "core/rotation.hpp"
#include "core/joint_coordinates.hpp"

namespace cvs::case_test {
namespace {

// ---- Joints to the reference written in CVS order --------------------------------------------

TEST_F(CaseLoaderTest, CvsOrderReferenceJointIsStoredReversed) {
  json text = json::parse(pendulum_case);
  text["joints"][0] = json::parse(R"({"name": "PT", "type": "pin", "parent": "PEND", "child": "reference",
      "location_in_parent": [0, 0, -62.6], "location_in_child": [1, 2, 3],
      "frame_in_parent_ypr": [0, 0, 0], "frame_in_child_ypr": [10, 0, 0]})");
  text["initial_state"] = json::parse(R"({"joints": {"PT": {"angle": 30, "rate": 5}}})");
  const Model model = load_case(write("case.json", text)).model;
  const int j = index_of_joint(model, "PT");
  const Joint& joint = model.joints[j];
  EXPECT_EQ(joint.parent, reference_frame);
  EXPECT_EQ(joint.child, index_of_segment(model, "PEND"));
  EXPECT_TRUE(joint.proximal_is_child);
  expect_vector_near(joint.location_in_parent, Vec3(1, 2, 3) * inch, 1e-15);
  expect_vector_near(joint.location_in_child, Vec3(0, 0, -62.6) * inch, 1e-15);
  expect_matrix_near(joint.frame_in_parent, ypr_matrix(10 * deg, 0, 0), 1e-15);
  expect_matrix_near(joint.frame_in_child, Mat3::Identity(), 1e-15);
  EXPECT_NEAR(model.initial_state[j].angles[0], -30 * deg, 1e-15);
  EXPECT_NEAR(model.initial_state[j].rates[0], -5 * deg, 1e-15);

  // The case's sense: x_reference_joint = passive_y(30 deg) x_pendulum_joint, with
  // R = D2 * D_reference * D_pendulum^T * D1^T (case frames: D1 = I in PEND, D2 = ypr(10,0,0) in the reference).
  const SegmentAttitude pendulum = child_attitude_from_joint(joint, model.initial_state[j], SegmentAttitude{});
  expect_matrix_near(ypr_matrix(10 * deg, 0, 0) * pendulum.attitude.transpose(), passive_y(30 * deg), 1e-12);
}

TEST_F(CaseLoaderTest, CvsOrderBallJointTransposesItsRotation) {
  json text = json::parse(pendulum_case);
  text["joints"][0] = json::parse(R"({"name": "PT", "type": "ball", "parent": "PEND", "child": "reference",
      "location_in_parent": [0, 0, -62.6], "location_in_child": [0, 0, 0]})");
  text["initial_state"] = json::parse(R"({"joints": {"PT": {"rotation_ypr": [0, 20, 5], "angular_velocity": [1, 2, 3]}}})");
  const Model model = load_case(write("case.json", text)).model;
  const int j = index_of_joint(model, "PT");
  const Mat3 case_rotation = ypr_matrix(0, 20 * deg, 5 * deg);
  expect_matrix_near(model.initial_state[j].relative_rotation, case_rotation.transpose(), 1e-15);
  // The case gives the reference's angular velocity against PEND in reference joint axes: w = -w_PEND.
  const Vec3 case_rate = Vec3(1, 2, 3) * deg;
  expect_vector_near(model.initial_state[j].rates, -(case_rotation.transpose() * case_rate), 1e-15);
  const SegmentAttitude pendulum = child_attitude_from_joint(model.joints[j], model.initial_state[j], SegmentAttitude{});
  expect_vector_near(case_rotation * pendulum.angular_velocity, -case_rate, 1e-15);
}

TEST_F(CaseLoaderTest, CvsOrderEulerJointIsRefused) {
  EXPECT_EQ(error_with([](json& t) {
              t["joints"][0] = json::parse(R"({"name": "PT", "type": "euler", "parent": "PEND", "child": "reference",
                  "location_in_parent": [0, 0, 0], "location_in_child": [0, 0, 0]})");
            }),
            file_prefix() + "/joints/0/child: an euler joint to the reference must be written with \"parent\": \"reference\"");
}

} // namespace
} // namespace cvs::case_test
