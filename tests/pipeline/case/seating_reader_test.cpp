// The seated start ("seating") and the plane force outputs.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include <string>

namespace cvs::case_test {
namespace {

TEST_F(CaseLoaderTest, SeatingAndPlaneForcesLoad) {
  json text = json::parse(honeycomb_case);
  text["seating"] = json::parse(R"({"segment": "PEND", "move": ["z", "pitch"], "locked_torque_factor": 2, "locked_torques": "all"})");
  text["outputs"] = json::parse(R"([{"name": "wall", "kind": "plane_forces", "plane": "honeycomb", "components": ["normal", "tangential"], "unit": "lb"}])");
  const Model model = load_case(write("case.json", text)).model;
  EXPECT_TRUE(model.seating.enabled);
  EXPECT_EQ(model.seating.segment, 0);
  EXPECT_EQ(model.seating.move, (std::array<bool, 3>{false, true, true}));
  EXPECT_DOUBLE_EQ(model.seating.locked_torque_factor, 2.0);
  EXPECT_TRUE(model.seating.all_locked_joints);
  ASSERT_EQ(model.outputs.size(), 1u);
  EXPECT_EQ(model.outputs[0].plane, 0);
  EXPECT_NEAR(model.outputs[0].scale, 1.0 / pound, 1e-12);
}

TEST_F(CaseLoaderTest, BadSeatingIsNamedByItsJsonPointer) {
  auto error_with_seating = [&](const char* seating) {
    json text = json::parse(honeycomb_case);
    text["seating"] = json::parse(seating);
    return error_of(write("case.json", text));
  };
  EXPECT_EQ(error_with_seating(R"({"segment": "PELVIS"})"), file_prefix() + "/seating/segment: unknown segment \"PELVIS\"");
  EXPECT_EQ(error_with_seating(R"({"segment": "PEND", "move": ["x", "x"]})"), file_prefix() + "/seating/move/1: given twice");
  EXPECT_EQ(error_with_seating(R"({"segment": "PEND", "locked_torque_factor": 0.5})"),
            file_prefix() + "/seating/locked_torque_factor: expected a factor of 1 or more (the report's 1.5)");
}

} // namespace
} // namespace cvs::case_test
