// The report's own check of the Euler joints: Section 3.2 (f) and (e) list "typical values" of the
// hips, (precession, nutation, spin) = (0, -90, 0) "sitting with leg forward", (90, -90, 0)
// "standing" and (0, 0, 0) "leg horizontal to the left" (L1439-L1441; mirrored for the right hip,
// L1467-L1469). With the model's Table 3-5 frames they hold only for ATB's z-x-z sequence (EULRAD).
#include "core/kinematics.hpp"
#include "core/state.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <string>

namespace cvs {
namespace {

class Part572HipPostures : public test::ScratchDirectoryTest {
 protected:
  // The thigh's direction from the hip to the knee in the pelvis's (LT's) axes, at these hip angles (deg).
  Vec3 thigh_direction(const std::string& hip, const Vec3& angles) const;
};

Vec3 Part572HipPostures::thigh_direction(const std::string& hip, const Vec3& angles) const {
  nlohmann::json text = {{"name", "hip_posture"},
                         {"units", {{"length", "in"}, {"force", "lb"}, {"time", "s"}, {"angle", "deg"}}},
                         {"include", {(test::source_directory / "cases/models/part572_50th.json").string()}},
                         {"initial_state", {{"joints", {{hip, {{"angles", {angles.x(), angles.y(), angles.z()}}}}}}}}};
  const Model model = load_case(write_json(hip + ".json", text)).model;
  State state = make_state(model);
  compute_kinematics(model, state);
  const int lt = 0;
  const int thigh = hip == "LH" ? 5 : 8; // LUL, RUL (Table 3-1 order)
  EXPECT_EQ(model.segments[thigh].name, hip == "LH" ? "LUL" : "RUL");
  const Joint& knee = model.joints[model.joint_of_segment[thigh + 1]];
  const SegmentWorkspace& upper = state.segments[thigh];
  const Joint& hip_joint = model.joints[model.joint_of_segment[thigh]];
  const Vec3 hip_point = upper.position + upper.attitude.transpose() * hip_joint.location_in_child;
  const Vec3 knee_point = upper.position + upper.attitude.transpose() * knee.location_in_parent;
  return (state.segments[lt].attitude * (knee_point - hip_point)).normalized();
}

// Within 15 deg: the hip-to-knee line leans 9.6 deg off the joint's z axis (YPR2's 4.76 deg pitch
// and the joint points of Table 3-4; the report notes the leg bone is not the pin's axis, L1443).
// Under a z-y-z sequence "sitting" would point the leg straight down and "standing" backwards.
constexpr double within_15_degrees = 0.9659;

TEST_F(Part572HipPostures, TheReportsTypicalHipAnglesSitStandAndSpreadTheLegs) {
  for (const auto& [hip, sign] : {std::pair<std::string, double>{"LH", -1.0}, {"RH", 1.0}}) {
    const Vec3 sitting = thigh_direction(hip, Vec3(0, 90 * sign, 0));
    const Vec3 standing = thigh_direction(hip, Vec3(-90 * sign, 90 * sign, 0));
    const Vec3 spread = thigh_direction(hip, Vec3(0, 0, 0));
    EXPECT_GT(sitting.x(), within_15_degrees) << hip << " sitting: leg forward, got " << sitting.transpose();
    EXPECT_GT(standing.z(), within_15_degrees) << hip << " standing: leg down, got " << standing.transpose();
    EXPECT_GT(spread.y() * sign, within_15_degrees) << hip << " leg horizontal to the side, got " << spread.transpose();
  }
}

} // namespace
} // namespace cvs
