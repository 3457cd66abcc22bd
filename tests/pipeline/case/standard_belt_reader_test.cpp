// Standard two-point belts: anchors, fixed point, webbing, slack or total length, friction, and
// their outputs.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include <string>

namespace cvs::case_test {
namespace {

// The pendulum case (PEND, BOB) with a standard belt over BOB's ellipsoid from a vehicle anchor to
// an anchor in PEND.
json standard_belt_case() {
  json text = pendulum_case_for_belts();
  text["standard_belts"] = json::parse(R"([{
    "name": "lap", "segment": "BOB", "ellipsoid": "body", "fixed_point": [-5, 0, 0],
    "anchor_a": {"anchor": "vehicle", "position": [10, -10, 20]},
    "anchor_b": {"anchor": "PEND", "position": [0, 10, 1]},
    "webbing": "webbing", "energy_absorption": {"constant": 0.3}, "friction": true, "total_length": 40}])");
  text["outputs"] = json::parse(R"([{"name": "lap", "kind": "standard_belt", "belt": "lap", "components": ["force_a", "force_b"], "unit": "lb"},
                                    {"name": "lap_geometry", "kind": "standard_belt", "belt": "lap", "components": ["length"], "unit": "in"}])");
  return text;
}

TEST_F(CaseLoaderTest, StandardBeltLoadsInSI) {
  const Model model = load_case(write("case.json", standard_belt_case())).model;
  ASSERT_EQ(model.standard_belts.size(), 1u);
  const StandardBelt& belt = model.standard_belts[0];
  EXPECT_EQ(belt.segment, 1);
  EXPECT_EQ(belt.ellipsoid, 0);
  expect_vector_near(belt.fixed_point, Vec3(-5, 0, 0) * inch, 1e-15);
  EXPECT_EQ(belt.anchor_a.segment, reference_frame);
  EXPECT_EQ(belt.anchor_b.segment, 0);
  expect_vector_near(belt.anchor_b.position, Vec3(0, 10, 1) * inch, 1e-15);
  EXPECT_NEAR(evaluate(belt.webbing, 0.02), 500 * pound, 1e-9) << "force against strain";
  EXPECT_TRUE(belt.has_energy_absorption);
  EXPECT_FALSE(belt.has_permanent_set);
  EXPECT_TRUE(belt.friction);
  EXPECT_NEAR(belt.total_length, 40 * inch, 1e-15);
  ASSERT_EQ(model.outputs.size(), 2u);
  EXPECT_EQ(model.outputs[0].kind, OutputRequest::Kind::standard_belt);
  EXPECT_EQ(model.outputs[0].standard_belt, 0);
}

TEST_F(CaseLoaderTest, BadStandardBeltsAreNamedByTheirJsonPointer) {
  auto error_with_change = [&](auto change) {
    json text = standard_belt_case();
    change(text);
    return error_of(write("case.json", text));
  };
  const std::string prefix = file_prefix() + "/standard_belts/0/";
  EXPECT_EQ(error_with_change([](json& t) { t["standard_belts"][0]["anchor_b"]["anchor"] = "BOB"; }),
            prefix + "anchor_b: an anchor cannot be fixed in the belt's own segment");
  EXPECT_EQ(error_with_change([](json& t) { t["standard_belts"][0]["slack"] = 1; }),
            prefix + "total_length: give slack or total_length, not both");
  EXPECT_EQ(error_with_change([](json& t) { t["standard_belts"][0]["ellipsoid"] = "chest"; }),
            prefix + "ellipsoid: segment \"BOB\" has no ellipsoid \"chest\"");
  EXPECT_EQ(error_with_change([](json& t) { t["standard_belts"][0]["fixed_point"] = "front"; }),
            prefix + "fixed_point: expected an array of 3 numbers");
  EXPECT_EQ(error_with_change([](json& t) { t["outputs"][0]["belt"] = "sash"; }),
            file_prefix() + "/outputs/0/belt: unknown standard belt \"sash\"");
  EXPECT_EQ(error_with_change([](json& t) { t["outputs"][1]["unit"] = "lb"; }),
            file_prefix() + "/outputs/1/unit: unit \"lb\" does not fit component \"length\" (expected one of: SI, m, in, mm, ft); give it in another output, or use SI");
}

} // namespace
} // namespace cvs::case_test
