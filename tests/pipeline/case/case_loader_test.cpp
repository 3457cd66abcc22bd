// Loading whole cases: the units, their conversion to SI, the error messages, the Part 572 model.
#include "tests/pipeline/case/case_loader_test_support.hpp"
#include "tests/test_support/committed_cases.hpp"

#include "core/rotation.hpp"
#include "pipeline/units/units.hpp"

#include <array>
#include <string>
#include <vector>

namespace cvs::case_test {
namespace {

// ---- Units ------------------------------------------------------------------------------------

TEST(Units, ReportUnitsToSI) {
  const UnitSystem units = make_unit_system("in", "lb", "s", "deg");
  // 1 lb of weight is 0.45359237 kg exactly (the pound-force is defined with standard gravity).
  EXPECT_NEAR(units.mass_of_weight(180.37), 180.37 * 0.45359237, 1e-12);
  EXPECT_NEAR(units.spring_coefficient(1) * 29.95, 29.95 * inch_pound / deg, 1e-12);
  EXPECT_NEAR(units.factor(Dimension::spring_linear) * 29.95, 193.883, 1e-3);
  EXPECT_NEAR(units.factor(Dimension::spring_quadratic), inch_pound / (deg * deg), 1e-9);
  EXPECT_NEAR(units.factor(Dimension::spring_cubic), inch_pound / (deg * deg * deg), 1e-6);
  EXPECT_NEAR(units.factor(Dimension::mass), pound / inch, 1e-12);                 // lb s^2/in = 175.127 kg
  EXPECT_NEAR(units.factor(Dimension::moment_of_inertia), inch_pound, 1e-15);     // lb in s^2
  EXPECT_NEAR(units.factor(Dimension::viscous), inch_pound / deg, 1e-12);          // in-lb s/deg
  EXPECT_NEAR(units.factor(Dimension::angular_speed), deg, 1e-15);
  EXPECT_NEAR(units.factor(Dimension::linear_speed), inch, 1e-15);
  EXPECT_NEAR(units.factor(Dimension::acceleration), inch, 1e-15);
  EXPECT_NEAR(units.standard_gravity_in_case_units(), 386.0886, 1e-4);
  // W / g in case units, times the case's mass unit, is the same mass.
  EXPECT_NEAR(180.37 / units.standard_gravity_in_case_units() * units.factor(Dimension::mass),
              units.mass_of_weight(180.37), 1e-12);
}

TEST(Units, MetricAndMilliseconds) {
  const UnitSystem units = make_unit_system("mm", "kN", "ms", "rad");
  EXPECT_NEAR(units.factor(Dimension::linear_speed), 1.0, 1e-15);     // mm/ms = m/s
  EXPECT_NEAR(units.factor(Dimension::acceleration), 1e3, 1e-9);      // mm/ms^2
  EXPECT_NEAR(units.factor(Dimension::torque), 1.0, 1e-15);           // kN mm = N m
  EXPECT_NEAR(units.factor(Dimension::mass), 1e3 * 1e-6 / 1e-3, 1e-12);
  EXPECT_NEAR(make_unit_system("ft", "N", "s", "deg").length, 0.3048, 1e-15);
  EXPECT_NEAR(make_unit_system("cm", "N", "s", "deg").length, 0.01, 1e-15);
}

TEST(Units, UnknownBaseUnitIsAnError) {
  EXPECT_THROW(make_unit_system("furlong", "lb", "s", "deg"), std::invalid_argument);
  EXPECT_THROW(make_unit_system("in", "kg", "s", "deg"), std::invalid_argument);
  EXPECT_THROW(make_unit_system("in", "lb", "min", "deg"), std::invalid_argument);
  EXPECT_THROW(make_unit_system("in", "lb", "s", "grad"), std::invalid_argument);
}

TEST(Units, OutputUnits) {
  using Kind = OutputRequest::Kind;
  EXPECT_NEAR(output_unit(Kind::segment_acceleration, "x", "g").scale, 1.0 / 9.80665, 1e-15);
  EXPECT_NEAR(output_unit(Kind::accelerometer, "r", "in/s^2").scale, 1.0 / inch, 1e-9);
  EXPECT_NEAR(output_unit(Kind::joint_angle, "flexure", "deg").scale, 180.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(output_unit(Kind::segment_orientation, "pitch", "deg").scale, 180.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(output_unit(Kind::segment_position, "x", "in").scale, 1.0 / inch, 1e-9);
  EXPECT_NEAR(output_unit(Kind::segment_velocity, "x", "ft/s").scale, 1.0 / 0.3048, 1e-12);
  EXPECT_NEAR(output_unit(Kind::joint_force, "x", "lb").scale, 1.0 / pound, 1e-15);
  EXPECT_NEAR(output_unit(Kind::joint_torque, "y", "in-lb").scale, 1.0 / inch_pound, 1e-9);
  EXPECT_NEAR(output_unit(Kind::energy, "total", "in-lb").scale, 1.0 / inch_pound, 1e-9);
  EXPECT_NEAR(output_unit(Kind::segment_angular_velocity, "x", "deg/s").scale, 180.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(output_unit(Kind::segment_angular_acceleration, "x", "deg/s^2").scale, 180.0 / std::numbers::pi, 1e-12);
  const OutputUnit si = output_unit(Kind::segment_acceleration, "x", "SI");
  EXPECT_EQ(si.name, "m/s^2");
  EXPECT_EQ(si.scale, 1.0);
  EXPECT_EQ(output_unit(Kind::joint_torque, "x", "SI").name, "N-m");
  EXPECT_THROW(output_unit(Kind::joint_force, "x", "deg"), std::invalid_argument);
  EXPECT_THROW(output_unit(Kind::segment_position, "x", "furlong"), std::invalid_argument);
}

// ---- Conversion on load -----------------------------------------------------------------------

TEST_F(CaseLoaderTest, ConvertsTheReportUnitsToSI) {
  const LoadedCase loaded = load_case(write("case.json", std::string(pendulum_case)));
  const Model& model = loaded.model;
  ASSERT_EQ(model.segments.size(), 2u);
  EXPECT_NEAR(model.segments[0].mass, 81.8145, 1e-4);  // 180.37 lb
  EXPECT_NEAR(model.segments[0].principal_moments.x(), 389.55 * inch_pound, 1e-9);
  const Joint& pin = model.joints[index_of_joint(model, "PT")];
  EXPECT_NEAR(pin.axes[0].spring.linear, 193.883, 1e-3);  // 29.95 in-lb/deg in N m/rad
  EXPECT_NEAR(pin.axes[0].spring.stop, 10 * deg, 1e-15);
  EXPECT_EQ(pin.axes[0].spring.energy_dissipation, 1.0);
  expect_vector_near(pin.location_in_child, Vec3(0, 0, -62.6 * inch), 1e-15);
  expect_vector_near(model.gravity, Vec3(0, 0, 9.80665), 1e-15);
  EXPECT_EQ(loaded.files_read.size(), 1u);
  EXPECT_EQ(loaded.sha256_input, std::string(pendulum_case));
}

TEST_F(CaseLoaderTest, ReadsVehicleSolverAndOutputs) {
  json text = json::parse(pendulum_case);
  text["segments"][0]["points"] = json::parse(R"([{"name": "accelerometer", "position": [0, 0, 1.2]}])");
  text["vehicle"] = json::parse(R"({"kind": "half_sine", "direction": [2, 0, 0], "initial_speed": 354, "duration": 0.1})");
  text["solver"] = json::parse(R"({"method": "bdf", "end_time": 0.25, "output_interval": 0.0005})");
  text["gravity"] = json::array({0, 0, 386.088});
  text["outputs"] = json::parse(R"([
    {"name": "pendulum", "kind": "segment_orientation", "segment": "PEND", "components": ["pitch"], "unit": "deg"},
    {"name": "sensor", "kind": "accelerometer", "segment": "PEND", "point": "accelerometer", "axes_ypr": [0, 90, 0], "unit": "g"},
    {"name": "tip", "kind": "segment_acceleration", "segment": "BOB", "point": [0, 0, 2], "axes": "segment"},
    {"name": "hinge", "kind": "joint_angle", "joint": "PB"},
    {"name": "energy", "kind": "energy", "unit": "in-lb"}
  ])");
  const Model model = load_case(write("case.json", text)).model;
  EXPECT_EQ(model.vehicle.kind, VehicleMotion::Kind::half_sine);
  expect_vector_near(model.vehicle.direction, Vec3::UnitX(), 1e-15);
  EXPECT_NEAR(model.vehicle.initial_speed, 354 * inch, 1e-12);
  EXPECT_EQ(model.solver.method, IntegrationMethod::bdf);
  EXPECT_EQ(model.solver.end_time, 0.25);
  EXPECT_NEAR(model.gravity.z(), 386.088 * inch, 1e-12);
  // The ball joint's default components are three angles and two rates: two requests.
  ASSERT_EQ(model.outputs.size(), 6u);
  EXPECT_EQ(model.outputs[0].components, std::vector<std::string>{"pitch"});
  EXPECT_EQ(model.outputs[0].unit, "deg");
  EXPECT_NEAR(model.outputs[0].scale, 180 / std::numbers::pi, 1e-12);
  expect_vector_near(model.outputs[1].point, Vec3(0, 0, 1.2 * inch), 1e-15);
  expect_matrix_near(model.outputs[1].sensor_axes, ypr_matrix(0, 90 * deg, 0), 1e-15);
  EXPECT_NEAR(model.outputs[1].scale, 1 / 9.80665, 1e-15);
  EXPECT_TRUE(model.outputs[2].in_segment_axes);
  EXPECT_EQ(model.outputs[2].segment, 1);
  EXPECT_EQ(model.outputs[2].components, (std::vector<std::string>{"x", "y", "z", "r"}));
  EXPECT_EQ(model.outputs[2].unit, "m/s^2");
  EXPECT_EQ(model.outputs[3].components, (std::vector<std::string>{"flexure", "azimuth", "torsion"}));
  EXPECT_EQ(model.outputs[3].joint, index_of_joint(model, "PB"));
  EXPECT_EQ(model.outputs[3].unit, "rad");
  EXPECT_EQ(model.outputs[4].components, (std::vector<std::string>{"flexure_rate", "torsion_rate"}));
  EXPECT_EQ(model.outputs[4].unit, "rad/s");
  EXPECT_EQ(model.outputs[5].components.size(), 5u);
}

TEST_F(CaseLoaderTest, ReadsATableVehicle) {
  json text = json::parse(pendulum_case);
  text["units"]["time"] = "ms";
  text["vehicle"] = json::parse(R"({"kind": "table", "time": [0, 50, 100], "deceleration_g": [0, 20, 0]})");
  const Model model = load_case(write("case.json", text)).model;
  EXPECT_EQ(model.vehicle.table_time, (std::vector<double>{0, 0.05, 0.1}));
  EXPECT_NEAR(model.vehicle.table_deceleration[1], 20 * 9.80665, 1e-12);
}

// ---- Error messages ---------------------------------------------------------------------------

TEST_F(CaseLoaderTest, WrongTypeNamesFileAndPointer) {
  EXPECT_EQ(error_with([](json& t) { t["joints"][0]["flexure"]["stop"] = "ten"; }),
            file_prefix() + "/joints/0/flexure/stop: expected a number");
  EXPECT_EQ(error_with([](json& t) { t["segments"][1]["inertia"] = json::array({1, 1}); }),
            file_prefix() + "/segments/1/inertia: expected an array of 3 numbers");
  EXPECT_EQ(error_with([](json& t) { t["segments"][1]["inertia"][2] = true; }),
            file_prefix() + "/segments/1/inertia/2: expected a number");
}

TEST_F(CaseLoaderTest, MissingRequiredField) {
  EXPECT_EQ(error_with([](json& t) { t["segments"][1].erase("inertia"); }),
            file_prefix() + "/segments/1: missing required field \"inertia\"");
  EXPECT_EQ(error_with([](json& t) { t.erase("units"); }), file_prefix() + "missing required field \"units\"");
}

TEST_F(CaseLoaderTest, UnknownKey) {
  EXPECT_EQ(error_with([](json& t) { t["segments"][0]["wieght"] = 1; }),
            file_prefix() + "/segments/0/wieght: unknown key; allowed here: name, notes, weight, mass, inertia, "
                            "principal_axes_ypr, ellipsoids, points");
  EXPECT_EQ(error_with([](json& t) { t["joints"][0]["torsion"] = json::object(); }),
            file_prefix() + "/joints/0/torsion: unknown key; allowed here: name, notes, type, parent, child, "
                            "location_in_parent, location_in_child, frame_in_parent_ypr, frame_in_child_ypr, locked, "
                            "flexure, damping");
}

TEST_F(CaseLoaderTest, UnknownSegmentInAJoint) {
  EXPECT_EQ(error_with([](json& t) { t["joints"][1]["parent"] = "PENDX"; }),
            file_prefix() + "/joints/1/parent: unknown segment \"PENDX\"");
}

TEST_F(CaseLoaderTest, BadUnit) {
  EXPECT_EQ(error_with([](json& t) { t["units"]["length"] = "furlong"; }),
            file_prefix() + "/units/length: unknown length unit \"furlong\" (expected one of: in, ft, mm, cm, m)");
  EXPECT_EQ(error_with([](json& t) {
              t["outputs"] = json::parse(R"([{"name": "a", "kind": "joint_angle", "joint": "PT", "unit": "g"}])");
            }),
            file_prefix() + "/outputs/0/unit: unit \"g\" does not fit component \"flexure\" (expected one of: SI, rad, deg); give it in another output, or use SI");
}

TEST_F(CaseLoaderTest, BadEnum) {
  EXPECT_EQ(error_with([](json& t) { t["joints"][0]["type"] = "hinge"; }),
            file_prefix() + "/joints/0/type: unknown value \"hinge\"; expected one of: ball, pin, euler, free");
  EXPECT_EQ(error_with([](json& t) {
              t["outputs"] = json::parse(R"([{"name": "a", "kind": "joint_angle", "joint": "PT", "components": ["torsion"]}])");
            }),
            file_prefix() + "/outputs/0/components/0: unknown value \"torsion\"; expected one of: flexure, flexure_rate");
}

TEST_F(CaseLoaderTest, TreeErrors) {
  EXPECT_EQ(error_with([](json& t) {
              t["joints"][1]["parent"] = "reference";
              t["joints"][1]["child"] = "PEND";
            }),
            file_prefix() + "/joints/1/child: segment \"PEND\" already has joint \"PT\" (each segment has exactly one joint)");
  EXPECT_EQ(error_with([](json& t) {
              t["joints"][0]["parent"] = "BOB";
            }),
            file_prefix() + "/joints/0: joint \"PT\" is part of a closed loop of segments not connected to the reference");
  EXPECT_EQ(error_with([](json& t) {
              t["outputs"] = json::parse(R"([{"name": "a", "kind": "joint_force", "joint": "XX"}])");
            }),
            file_prefix() + "/outputs/0/joint: unknown joint \"XX\"");
}

TEST_F(CaseLoaderTest, JsonSyntaxErrorGivesThePosition) {
  const std::string message = error_of(write("case.json", std::string("{\n  \"name\": \"x\",\n}\n")));
  EXPECT_EQ(message.rfind(file_prefix() + "invalid JSON: parse error at line 3, column 1", 0), 0u) << message;
  EXPECT_NE(message.find("(byte "), std::string::npos) << message;
}

TEST_F(CaseLoaderTest, DuplicateKeyIsAnError) {
  const std::string text = R"({"name": "x", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "A", "weight": 1, "weight": 2, "inertia": [1, 1, 1]}]})";
  EXPECT_EQ(error_of(write("case.json", text)), file_prefix() + "/segments/0/weight: duplicate key");
}

TEST_F(CaseLoaderTest, InitialStateErrors) {
  EXPECT_EQ(error_with([](json& t) {
              t["initial_state"] = json::parse(R"({"segments": {"PEND": {"position": [0, 0, 1]}}})");
            }),
            file_prefix() + "/initial_state/segments/PEND/position: position is only for a segment on a free joint; "
                            "\"PEND\" is the child of joint \"PT\"");
  EXPECT_EQ(error_with([](json& t) {
              t["initial_state"] = json::parse(R"({"segments": {"PEND": {"orientation_ypr": [0, -54, 0]}},
                                                  "joints": {"PT": {"angle": -54}}})");
            }),
            file_prefix() + "/initial_state/joints/PT: both this joint's coordinates and the attitude of its child "
                            "segment (/initial_state/segments/PEND) are given; give one");
  // A pin cannot yaw its segment.
  const std::string message = error_with([](json& t) {
    t["initial_state"] = json::parse(R"({"segments": {"PEND": {"orientation_ypr": [5, -54, 0]}}})");
  });
  EXPECT_EQ(message.rfind(file_prefix() + "/initial_state/segments/PEND: joint \"PT\": the segments' attitudes are "
                                          "not a rotation about the pin's y axis",
                          0),
            0u)
      << message;
}

// ---- The Part 572 model -----------------------------------------------------------------------

TEST_F(CaseLoaderTest, Part572ModelLoads) {
  const fs::path model_file = test::source_directory / "cases/models/part572_50th.json";
  json text = {{"name", "part572"},
               {"units", {{"length", "in"}, {"force", "lb"}, {"time", "s"}, {"angle", "deg"}}},
               {"include", {fs::absolute(model_file).string()}}};
  const LoadedCase loaded = load_case(write("case.json", text));
  const Model& model = loaded.model;
  EXPECT_TRUE(loaded.warnings.empty());
  ASSERT_EQ(model.segments.size(), 15u);
  ASSERT_EQ(model.joints.size(), 15u);
  EXPECT_EQ(model.joints[0].name, "LT.free");
  EXPECT_EQ(model.joints[0].type, JointType::free);
  EXPECT_EQ(model.joints[0].child, index_of_segment(model, "LT"));

  // Table 3-2 weights: 29.04 + 3.00 + 37.87 + 1.82 + 9.67 + 2 (20.99 + 7.00 + 2.76 + 4.76 + 4.61) = 161.64 lb.
  double weight = 0.0;
  for (const auto& segment : model.segments) weight += segment.mass * standard_gravity / pound;
  EXPECT_NEAR(weight, 161.64, 1e-9);

  const Joint& pelvis = model.joints[index_of_joint(model, "P")];
  EXPECT_EQ(pelvis.type, JointType::ball);
  EXPECT_NEAR(pelvis.axes[0].spring.linear, 50 * inch_pound / deg, 1e-9);  // 50 in-lb/deg = 323.7 N m/rad
  EXPECT_NEAR(pelvis.axes[0].spring.linear, 323.67, 1e-2);
  EXPECT_NEAR(pelvis.axes[1].spring.linear, 34.383 * inch_pound / deg, 1e-9);
  EXPECT_NEAR(pelvis.axes[0].damping.coulomb, 122.4 * inch_pound, 1e-9);
  EXPECT_TRUE(pelvis.initially_locked[0]);

  const Joint& knee = model.joints[index_of_joint(model, "LK")];
  EXPECT_EQ(knee.type, JointType::pin);
  EXPECT_FALSE(knee.initially_locked[0]);
  expect_matrix_near(knee.frame_in_child, ypr_matrix(0, 43 * deg, 0), 1e-15);

  const int left_hip = index_of_joint(model, "LH");
  const Joint& hip = model.joints[left_hip];
  EXPECT_EQ(hip.type, JointType::euler);
  expect_vector_near(hip.symmetry_center, Vec3(27, -70, 0) * deg, 1e-15);
  EXPECT_FALSE(hip.permanently_locked[2]);
  EXPECT_TRUE(model.joints[index_of_joint(model, "LA")].permanently_locked[2]);
  EXPECT_TRUE(model.joints[index_of_joint(model, "RE")].permanently_locked[2]);
  EXPECT_EQ(hip.initially_locked, (std::array<bool, 3>{true, true, true}));
  // Default initial Euler angles are the centres of symmetry.
  expect_vector_near(model.initial_state[left_hip].angles, Vec3(27, -70, 0) * deg, 1e-15);

  // Every parent precedes its children.
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].parent == reference_frame) continue;
    EXPECT_LT(model.joint_of_segment[model.joints[j].parent], static_cast<int>(j));
  }
}

} // namespace
} // namespace cvs::case_test
