// Outputs of one segment against another: relative orientations and potentiometers.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include "core/outputs.hpp"
#include "core/rotation.hpp"
#include "pipeline/units/units.hpp"

#include <string>
#include <vector>

namespace cvs::case_test {
namespace {

// ---- Relative orientation and potentiometers ---------------------------------------------------

// The pendulum with named points on both segments, for outputs of one segment against the other.
json pendulum_with_points() {
  json text = json::parse(pendulum_case);
  text["segments"][0]["points"] = json::parse(R"([{"name": "pivot", "position": [0, 0, -62.6]}])");
  text["segments"][1]["points"] = json::parse(R"([{"name": "nose", "position": [3, 0, -1]}])");
  return text;
}

TEST_F(CaseLoaderTest, RelativeOrientationOutputs) {
  json text = pendulum_with_points();
  text["outputs"] = json::parse(R"([
    {"name": "chest", "kind": "relative_orientation", "segment": "BOB", "relative_to": "PEND",
     "frame_ypr": [0, 0, 180], "components": ["pitch"], "unit": "deg"},
    {"name": "bob", "kind": "relative_orientation", "segment": "BOB", "relative_to": "reference"}
  ])");
  const Model model = load_case(write("case.json", text)).model;
  ASSERT_EQ(model.outputs.size(), 2u);
  const OutputRequest& chest = model.outputs[0];
  EXPECT_EQ(chest.kind, OutputRequest::Kind::relative_orientation);
  EXPECT_EQ(chest.segment, index_of_segment(model, "BOB"));
  EXPECT_EQ(chest.relative_segment, index_of_segment(model, "PEND"));
  expect_matrix_near(chest.relative_frame, ypr_matrix(0, 0, std::numbers::pi), 1e-15);
  expect_matrix_near(chest.relative_frame, Vec3(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-15);
  EXPECT_EQ(chest.components, std::vector<std::string>{"pitch"});
  EXPECT_EQ(chest.unit, "deg");
  EXPECT_NEAR(chest.scale, 180 / std::numbers::pi, 1e-12);
  const OutputRequest& bob = model.outputs[1];
  EXPECT_EQ(bob.relative_segment, reference_frame);
  EXPECT_EQ(bob.relative_frame, Mat3::Identity()); // frame_ypr defaults to zeros
  EXPECT_EQ(bob.components, (std::vector<std::string>{"yaw", "pitch", "roll"}));
  EXPECT_EQ(bob.unit, "rad");

  // frame_ypr is in the case's angle unit.
  text["units"]["angle"] = "rad";
  text["outputs"][0]["frame_ypr"] = json::array({0.5, 0, 0});
  text["joints"][0]["flexure"]["stop"] = 0.1;
  expect_matrix_near(load_case(write("case.json", text)).model.outputs[0].relative_frame, ypr_matrix(0.5, 0, 0), 1e-15);
}

TEST_F(CaseLoaderTest, PotentiometerOutputs) {
  json text = pendulum_with_points();
  text["outputs"] = json::parse(R"([
    {"name": "head", "kind": "potentiometers", "segment": "BOB", "relative_to": "PEND", "base_point": "pivot",
     "frame_ypr": [0, 0, 180]},
    {"name": "nose", "kind": "potentiometers", "segment": "BOB", "point": "nose", "relative_to": "PEND",
     "base_point": [1, 2, 3], "components": ["theta_plus_phi", "phi"], "unit": "deg"},
    {"name": "arm", "kind": "potentiometers", "segment": "BOB", "point": [0, 0, 2], "relative_to": "reference",
     "base_point": [0, 0, 10], "components": ["radius"], "unit": "in"}
  ])");
  const Model model = load_case(write("case.json", text)).model;
  // SI for all four components: the angles in rad, then the radius in m, both named "head".
  ASSERT_EQ(model.outputs.size(), 4u);
  const OutputRequest& angles = model.outputs[0];
  const OutputRequest& radius = model.outputs[1];
  EXPECT_EQ(angles.name, "head");
  EXPECT_EQ(angles.kind, OutputRequest::Kind::potentiometers);
  EXPECT_EQ(angles.components, (std::vector<std::string>{"phi", "theta", "theta_plus_phi"}));
  EXPECT_EQ(angles.unit, "rad");
  EXPECT_EQ(radius.name, "head");
  EXPECT_EQ(radius.components, std::vector<std::string>{"radius"});
  EXPECT_EQ(radius.unit, "m");
  for (const OutputRequest* request : {&angles, &radius}) {
    EXPECT_EQ(request->segment, index_of_segment(model, "BOB"));
    EXPECT_EQ(request->relative_segment, index_of_segment(model, "PEND"));
    EXPECT_EQ(request->point, Vec3::Zero()); // the CG by default
    expect_vector_near(request->relative_point, Vec3(0, 0, -62.6 * inch), 1e-15);
    expect_matrix_near(request->relative_frame, ypr_matrix(0, 0, std::numbers::pi), 1e-15);
  }
  const OutputRequest& nose = model.outputs[2];
  EXPECT_EQ(nose.components, (std::vector<std::string>{"theta_plus_phi", "phi"}));
  EXPECT_EQ(nose.unit, "deg");
  EXPECT_NEAR(nose.scale, 180 / std::numbers::pi, 1e-12);
  expect_vector_near(nose.point, Vec3(3, 0, -1) * inch, 1e-15);
  expect_vector_near(nose.relative_point, Vec3(1, 2, 3) * inch, 1e-15);
  EXPECT_EQ(nose.relative_frame, Mat3::Identity());
  const OutputRequest& arm = model.outputs[3];
  EXPECT_EQ(arm.relative_segment, reference_frame);
  expect_vector_near(arm.point, Vec3(0, 0, 2) * inch, 1e-15);
  expect_vector_near(arm.relative_point, Vec3(0, 0, 10) * inch, 1e-15);
  EXPECT_EQ(arm.unit, "in");
  EXPECT_NEAR(arm.scale, 1 / inch, 1e-12);

  // The engine makes the channels of the split output in the output's order, under its name.
  Results results;
  OutputRecorder recorder(model, results);
  std::vector<std::string> names, units;
  for (const Channel& channel : results.channels) {
    names.push_back(channel.name);
    units.push_back(channel.unit);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"head.phi", "head.theta", "head.theta_plus_phi", "head.radius",
                                              "nose.theta_plus_phi", "nose.phi", "arm.radius"}));
  EXPECT_EQ(units, (std::vector<std::string>{"rad", "rad", "rad", "m", "deg", "deg", "in"}));
}

// The loader's components are the engine's, in the engine's order, with their dimensions.
TEST(Units, RelativeOutputComponentsMatchTheEngine) {
  using Kind = OutputRequest::Kind;
  EXPECT_EQ(output_components(Kind::relative_orientation), (std::vector<std::string>{"yaw", "pitch", "roll"}));
  EXPECT_EQ(output_components(Kind::potentiometers),
            (std::vector<std::string>{"phi", "theta", "theta_plus_phi", "radius"}));
  EXPECT_EQ(output_dimension(Kind::relative_orientation, "roll"), Dimension::angle);
  for (const char* angle : {"phi", "theta", "theta_plus_phi"})
    EXPECT_EQ(output_dimension(Kind::potentiometers, angle), Dimension::angle) << angle;
  EXPECT_EQ(output_dimension(Kind::potentiometers, "radius"), Dimension::length);
  EXPECT_NEAR(output_unit(Kind::potentiometers, "radius", "mm").scale, 1e3, 1e-12);
  EXPECT_THROW(output_unit(Kind::potentiometers, "radius", "deg"), std::invalid_argument);
  EXPECT_THROW(output_unit(Kind::potentiometers, "phi", "in"), std::invalid_argument);
}

TEST_F(CaseLoaderTest, RelativeOutputErrors) {
  auto error_with_output = [this](const char* output) {
    json text = pendulum_with_points();
    text["outputs"] = json::array({json::parse(output)});
    return error_of(write("case.json", text));
  };
  EXPECT_EQ(error_with_output(R"({"name": "c", "kind": "relative_orientation", "segment": "BOB", "relative_to": "HEAD"})"),
            file_prefix() + "/outputs/0/relative_to: unknown segment \"HEAD\" (expected a segment or \"reference\")");
  EXPECT_EQ(error_with_output(R"({"name": "c", "kind": "relative_orientation", "segment": "BOB"})"),
            file_prefix() + "/outputs/0: missing required field \"relative_to\"");
  EXPECT_EQ(error_with_output(R"({"name": "c", "kind": "relative_orientation", "segment": "BOB", "relative_to": "BOB"})"),
            file_prefix() + "/outputs/0/relative_to: a segment cannot be measured against itself; name another "
                            "segment or \"reference\"");
  EXPECT_EQ(error_with_output(R"({"name": "c", "kind": "relative_orientation", "segment": "BOB", "relative_to": "PEND",
                                  "base_point": [0, 0, 0]})"),
            file_prefix() + "/outputs/0/base_point: unknown key; allowed here: name, kind, components, channel_names, unit, notes, "
                            "segment, relative_to, frame_ypr");
  EXPECT_EQ(error_with_output(R"({"name": "c", "kind": "relative_orientation", "segment": "BOB", "relative_to": "PEND",
                                  "frame_ypr": [0, 180]})"),
            file_prefix() + "/outputs/0/frame_ypr: expected an array of 3 numbers");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "relative_to": "PEND"})"),
            file_prefix() + "/outputs/0: missing required field \"base_point\"");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "relative_to": "PEND",
                                  "base_point": "nose"})"),
            file_prefix() + "/outputs/0/base_point: segment \"PEND\" has no point \"nose\"");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "relative_to": "reference",
                                  "base_point": "pivot"})"),
            file_prefix() + "/outputs/0/base_point: the reference has no named points; give the base point as "
                            "[x, y, z] in reference axes");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "relative_to": "PEND",
                                  "base_point": 3})"),
            file_prefix() + "/outputs/0/base_point: expected a point name or an array of 3 numbers");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "point": "pivot",
                                  "relative_to": "PEND", "base_point": "pivot"})"),
            file_prefix() + "/outputs/0/point: segment \"BOB\" has no point \"pivot\"");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "relative_to": "PEND",
                                  "base_point": "pivot", "unit": "deg"})"),
            file_prefix() + "/outputs/0/unit: unit \"deg\" does not fit component \"radius\" (expected one of: SI, "
                            "m, in, mm, ft); give it in another output, or use SI");
  EXPECT_EQ(error_with_output(R"({"name": "h", "kind": "potentiometers", "segment": "BOB", "relative_to": "PEND",
                                  "base_point": "pivot", "components": ["psi"]})"),
            file_prefix() + "/outputs/0/components/0: unknown value \"psi\"; expected one of: phi, theta, "
                            "theta_plus_phi, radius");
}

} // namespace
} // namespace cvs::case_test
