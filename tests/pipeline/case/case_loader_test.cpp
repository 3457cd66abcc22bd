#include "pipeline/case/case_loader.hpp"

#include "core/outputs.hpp"
#include "core/rotation.hpp"
#include "core/joint_coordinates.hpp"
#include "pipeline/units/units.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <unistd.h>

#ifndef CVS_SOURCE_DIR
#define CVS_SOURCE_DIR "."
#endif

namespace cvs {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr double inch = 0.0254;
constexpr double pound = 4.4482216152605;
constexpr double deg = std::numbers::pi / 180.0;
constexpr double inch_pound = inch * pound;

// A two-segment case in the report's units: a pendulum on a pin to the reference with a bob on a ball joint.
const char* const pendulum_case = R"json({
  "name": "pendulum",
  "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
  "segments": [
    {"name": "PEND", "weight": 180.37, "inertia": [389.55, 389.55, 10.0]},
    {"name": "BOB", "weight": 10, "inertia": [1, 1, 1]}
  ],
  "joints": [
    {"name": "PT", "type": "pin", "parent": "reference", "child": "PEND",
     "location_in_parent": [0, 0, 0], "location_in_child": [0, 0, -62.6],
     "flexure": {"linear": 29.95, "stop": 10}},
    {"name": "PB", "type": "ball", "parent": "PEND", "child": "BOB",
     "location_in_parent": [0, 0, 10], "location_in_child": [0, 0, -1]}
  ]
})json";

class CaseLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    directory_ = fs::temp_directory_path() / ("cvs_case_loader_" + test_name + "_" + std::to_string(::getpid()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = directory_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path write(const std::string& name, const json& value) { return write(name, value.dump(2)); }

  // The CaseError message of loading `file`, or "loaded" when it loads.
  static std::string error_of(const fs::path& file) {
    try {
      load_case(file);
    } catch (const CaseError& error) {
      return error.what();
    }
    return "loaded";
  }

  // The pendulum case with one change applied.
  std::string error_with(void (*change)(json&)) {
    json text = json::parse(pendulum_case);
    change(text);
    return error_of(write("case.json", text));
  }

  std::string file_prefix() const { return (directory_ / "case.json").string() + ": "; }

  fs::path directory_;
};

void expect_matrix_near(const Mat3& actual, const Mat3& expected, double tolerance) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tolerance) << "actual\n" << actual << "\nexpected\n" << expected;
}

void expect_vector_near(const Vec3& actual, const Vec3& expected, double tolerance) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

int index_of_joint(const Model& model, const std::string& name) {
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
    if (model.joints[j].name == name) return j;
  return -1;
}

int index_of_segment(const Model& model, const std::string& name) {
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s)
    if (model.segments[s].name == name) return s;
  return -1;
}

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

// ---- Includes, merge patches and exclusions ---------------------------------------------------

TEST_F(CaseLoaderTest, IncludeMergePatchAndExclude) {
  const std::string model_text = R"json({
    "name": "three_links",
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [
      {"name": "A", "weight": 10, "inertia": [1, 1, 1]},
      {"name": "B", "weight": 20, "inertia": [2, 2, 2], "principal_axes_ypr": [0, 10, 0]},
      {"name": "C", "weight": 30, "inertia": [3, 3, 3]}
    ],
    "joints": [
      {"name": "AB", "type": "pin", "parent": "A", "child": "B",
       "location_in_parent": [0, 0, 5], "location_in_child": [0, 0, -5],
       "flexure": {"linear": 5, "stop": 10}, "damping": {"coulomb": 3}},
      {"name": "BC", "type": "ball", "parent": "B", "child": "C",
       "location_in_parent": [0, 0, 5], "location_in_child": [0, 0, -5]}
    ]
  })json";
  const std::string case_text = R"json({
    "name": "patched",
    "units": {"length": "mm", "force": "N", "time": "s", "angle": "rad"},
    "include": ["../models/three_links.json"],
    "exclude": ["C"],
    "segments": [
      {"name": "A", "weight": 100},
      {"name": "D", "mass": 2, "inertia": [0.1, 0.1, 0.1]}
    ],
    "joints": [
      {"name": "AB", "flexure": {"stop": 0.5}, "location_in_child": [0, 0, -100], "damping": null}
    ]
  })json";
  const fs::path model_file = write("models/three_links.json", model_text);
  const fs::path case_file = write("cases/case.json", case_text);
  const LoadedCase loaded = load_case(case_file);
  const Model& model = loaded.model;

  // Included segments first, then the case's new ones; C is gone.
  ASSERT_EQ(model.segments.size(), 3u);
  EXPECT_EQ(model.segments[0].name, "A");
  EXPECT_EQ(model.segments[1].name, "B");
  EXPECT_EQ(model.segments[2].name, "D");
  EXPECT_NEAR(model.segments[0].mass, 100 / 9.80665, 1e-12);  // patched, in the case's newtons
  EXPECT_NEAR(model.segments[0].principal_moments.x(), inch_pound, 1e-15); // kept, in the model's units
  EXPECT_NEAR(model.segments[1].mass, 20 * 0.45359237, 1e-12);
  expect_matrix_near(model.segments[1].principal_axes, ypr_matrix(0, 10 * deg, 0), 1e-15);
  EXPECT_NEAR(model.segments[2].mass, 2000.0, 1e-9); // the mass unit of mm, N, s is N s^2/mm = 1000 kg

  // BC went with C (with a warning); A and D have no joint and get free ones, listed first.
  ASSERT_EQ(model.joints.size(), 3u);
  EXPECT_EQ(model.joints[0].name, "A.free");
  EXPECT_EQ(model.joints[1].name, "D.free");
  EXPECT_EQ(model.joints[0].type, JointType::free);
  const Joint& pin = model.joints[2];
  EXPECT_EQ(pin.name, "AB");
  EXPECT_EQ(pin.type, JointType::pin);
  EXPECT_NEAR(pin.axes[0].spring.linear, 5 * inch_pound / deg, 1e-12); // the model's in-lb/deg
  EXPECT_NEAR(pin.axes[0].spring.stop, 0.5, 1e-15);                     // the case's rad
  EXPECT_EQ(pin.axes[0].damping.coulomb, 0.0);                          // deleted by null
  expect_vector_near(pin.location_in_parent, Vec3(0, 0, 5 * inch), 1e-15);
  expect_vector_near(pin.location_in_child, Vec3(0, 0, -0.1), 1e-15);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("joint \"BC\" dropped: its child \"C\" is excluded"), std::string::npos)
      << loaded.warnings[0];

  // Every file read, in order, and its bytes for the hash.
  ASSERT_EQ(loaded.files_read.size(), 2u);
  EXPECT_EQ(loaded.files_read[0], case_file);
  EXPECT_EQ(fs::weakly_canonical(loaded.files_read[1]), fs::weakly_canonical(model_file));
  EXPECT_EQ(loaded.sha256_input, case_text + model_text);
}

// Patches stack through include levels, as nlohmann's merge_patch would, each value in its own file's units.
TEST_F(CaseLoaderTest, PatchesStackAcrossIncludeLevels) {
  const json bottom = json::parse(R"({"name": "bottom", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "X", "weight": 1, "inertia": [1, 1, 1], "principal_axes_ypr": [0, 10, 0],
                  "points": [{"name": "p", "position": [1, 0, 0]}]}]})");
  const json middle = json::parse(R"({"name": "middle", "include": ["bottom.json"],
    "units": {"length": "cm", "force": "N", "time": "s", "angle": "deg"},
    "segments": [{"name": "X", "inertia": [2, 2, 2], "points": [{"name": "q", "position": [0, 1, 0]}]}]})");
  const json top = json::parse(R"({"name": "top", "include": ["middle.json"],
    "units": {"length": "m", "force": "N", "time": "s", "angle": "rad"},
    "segments": [{"name": "X", "weight": null, "mass": 3}]})");
  write("bottom.json", bottom);
  write("middle.json", middle);
  const Model model = load_case(write("top.json", top)).model;
  ASSERT_EQ(model.segments.size(), 1u);
  const Segment& segment = model.segments[0];
  EXPECT_EQ(segment.mass, 3.0);                                                   // top: kg
  EXPECT_NEAR(segment.principal_moments.x(), 2 * 1 * 0.01, 1e-15);               // middle: N cm s^2
  expect_matrix_near(segment.principal_axes, ypr_matrix(0, 10 * deg, 0), 1e-15); // bottom: deg
  ASSERT_EQ(segment.points.size(), 1u);                                          // arrays are replaced whole
  EXPECT_EQ(segment.points[0].name, "q");
  expect_vector_near(segment.points[0].position, Vec3(0, 0.01, 0), 1e-15);

  // The same members as nlohmann's merge_patch of the three entries.
  json merged = bottom["segments"][0];
  merged.merge_patch(middle["segments"][0]);
  merged.merge_patch(top["segments"][0]);
  EXPECT_EQ(merged, json::parse(R"({"name": "X", "mass": 3, "inertia": [2, 2, 2], "principal_axes_ypr": [0, 10, 0],
                                    "points": [{"name": "q", "position": [0, 1, 0]}]})"));
}

TEST_F(CaseLoaderTest, ErrorsInIncludedAndPatchedFilesNameTheirFile) {
  write("models/m.json", std::string(R"({"name": "m", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "A", "weight": "heavy", "inertia": [1, 1, 1]}]})"));
  const fs::path case_file = write("case.json", std::string(R"({"name": "c", "include": ["models/m.json"],
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"}})"));
  EXPECT_EQ(error_of(case_file), (directory_ / "models/m.json").string() + ": /segments/0/weight: expected a number");

  // The patch overrides the bad value; its own bad value is reported in the case file.
  write("case.json", std::string(R"({"name": "c", "include": ["models/m.json"],
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "A", "weight": 5, "inertia": [1, 1, "x"]}]})"));
  EXPECT_EQ(error_of(case_file), file_prefix() + "/segments/0/inertia/2: expected a number");

  write("case.json", std::string(R"({"name": "c", "include": ["models/m.json"], "exclude": ["Z"],
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"}})"));
  EXPECT_EQ(error_of(case_file), file_prefix() + "/exclude/0: no included segment, joint, plane or contact is named \"Z\"");

  write("case.json", std::string(R"({"name": "c", "include": ["models/missing.json"],
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"}})"));
  EXPECT_EQ(error_of(case_file),
            file_prefix() + "/include/0: cannot read included file " + (directory_ / "models/missing.json").string());

  write("models/m.json", std::string(R"({"name": "m", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "solver": {"end_time": 1}})"));
  write("case.json", std::string(R"({"name": "c", "include": ["models/m.json"],
    "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"}})"));
  EXPECT_EQ(error_of(case_file), (directory_ / "models/m.json").string() +
                                     ": /solver: only the top-level case may set this (this file is included)");
}

TEST_F(CaseLoaderTest, IncludeCycleIsAnError) {
  write("a.json", std::string(R"({"name": "a", "include": ["b.json"], "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"}})"));
  write("b.json", std::string(R"({"name": "b", "include": ["a.json"], "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"}})"));
  const std::string message = error_of(directory_ / "a.json");
  EXPECT_EQ(message.rfind((directory_ / "b.json").string() + ": /include/0: include cycle", 0), 0u) << message;
}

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
  // Euler: R = Rz(spin) Ry(nutation) Rz(precession); rates along precession, nutation and spin axes.
  const Vec3 angles = model.initial_state[1].angles, rates = model.initial_state[1].rates;
  const Mat3 euler = passive_z(angles[2]) * passive_y(angles[1]) * passive_z(angles[0]);
  const Vec3 euler_rate = rates[0] * (euler * Vec3::UnitZ()) + rates[1] * (passive_z(angles[2]) * Vec3::UnitY()) +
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

// ---- Planes, functions and contacts -----------------------------------------------------------

// The honeycomb and friction-panel contacts of Appendix B (cards D.2, E, F.1), on a pendulum with
// a sphere. Function "constant_0.01" is both the R factor of the honeycomb (dimensionless) and the
// force-deflection function of the friction panel (0.01 lb), as in the deck.
const char* const honeycomb_case = R"json({
  "name": "honeycomb",
  "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
  "segments": [
    {"name": "PEND", "weight": 180.37, "inertia": [389.55, 389.55, 10.0],
     "ellipsoids": [{"name": "rod", "semi_axes": [1, 1, 30]},
                    {"name": "sphere", "semi_axes": [3, 3, 3], "center": [0, 0, 5]}]}
  ],
  "joints": [
    {"name": "PT", "type": "pin", "parent": "reference", "child": "PEND",
     "location_in_parent": [0, 0, 0], "location_in_child": [0, 0, -62.6]}
  ],
  "planes": [
    {"name": "honeycomb", "corners": [[2.5, -5, 70.25], [2.5, 5, 70.25], [2.5, -5, 60.25]]},
    {"name": "friction_panel", "corners": [[0, 5, 67], [5, 5, 67], [0, -5, 67]], "notes": "plane 2"}
  ],
  "functions": {
    "honeycomb_force": {"table": [[0, 0], [0.1, 50], [0.2, 190], [0.3, 340], [0.4, 530], [0.5, 750], [0.6, 930],
                                  [0.7, 1000], [0.8, 1000], [0.9, 990], [1.0, 950], [1.1, 960], [5.0, 960]],
                        "notes": "function 1, HONEYCOMB FORCE T8 (D1 = -5)"},
    "constant_0.01": {"constant": 0.01},
    "panel_friction": {"constant": 10000}
  },
  "contacts": [
    {"name": "honeycomb", "type": "ellipsoid_plane", "plane": "honeycomb", "segment": "PEND", "ellipsoid": "sphere",
     "force_deflection": "honeycomb_force", "energy_absorption": "constant_0.01",
     "permanent_set": {"constant": 0.954}, "friction": {"constant": 0.25}},
    {"name": "friction_panel", "type": "ellipsoid_plane", "plane": "friction_panel", "segment": "PEND", "ellipsoid": 1,
     "force_deflection": "constant_0.01", "friction": "panel_friction", "contact_point_factor": 0.5}
  ]
})json";

TEST_F(CaseLoaderTest, AppendixBHoneycombLoadsInSI) {
  const Model model = load_case(write("case.json", std::string(honeycomb_case))).model;
  ASSERT_EQ(model.planes.size(), 2u);
  EXPECT_EQ(model.planes[0].name, "honeycomb");
  expect_vector_near(model.planes[0].corner_1, Vec3(2.5, -5, 70.25) * inch, 1e-15);
  expect_vector_near(model.planes[0].corner_2, Vec3(2.5, 5, 70.25) * inch, 1e-15);
  expect_vector_near(model.planes[0].corner_3, Vec3(2.5, -5, 60.25) * inch, 1e-15);
  expect_vector_near(model.planes[1].corner_2, Vec3(5, 5, 67) * inch, 1e-15);

  ASSERT_EQ(model.contacts.size(), 2u);
  const Contact& honeycomb = model.contacts[0];
  EXPECT_EQ(honeycomb.name, "honeycomb");
  EXPECT_EQ(honeycomb.plane, 0);
  EXPECT_EQ(honeycomb.segment, 0);
  EXPECT_EQ(honeycomb.ellipsoid, 1); // "sphere", the segment's second ellipsoid
  EXPECT_EQ(honeycomb.contact_point_factor, 0.0);

  // The 13-point table: x in m, F in N; one part ending at the last point, D0 = 0.
  const ForceFunction& force = honeycomb.force_deflection;
  EXPECT_EQ(force.start, 0.0);
  ASSERT_EQ(force.parts.size(), 1u);
  const FunctionPart& table = force.parts[0];
  EXPECT_EQ(table.kind, FunctionPart::Kind::table);
  const std::vector<double> x_in{0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 5.0};
  const std::vector<double> f_lb{0, 50, 190, 340, 530, 750, 930, 1000, 1000, 990, 950, 960, 960};
  ASSERT_EQ(table.x.size(), 13u);
  ASSERT_EQ(table.y.size(), 13u);
  for (std::size_t i = 0; i < 13; ++i) {
    EXPECT_NEAR(table.x[i], x_in[i] * inch, 1e-15) << i;
    EXPECT_NEAR(table.y[i], f_lb[i] * pound, 1e-10) << i;
  }
  EXPECT_NEAR(table.end, 5.0 * inch, 1e-15);
  EXPECT_NEAR(evaluate(force, 0.65 * inch), 965 * pound, 1e-9); // halfway between 930 and 1000 lb
  EXPECT_NEAR(table.y[7], 4448.22, 1e-2);                        // 1000 lb

  // R, G and friction are factors: no conversion.
  ASSERT_TRUE(honeycomb.has_energy_absorption);
  EXPECT_NEAR(evaluate(honeycomb.energy_absorption, 0.01), 0.01, 1e-15);
  ASSERT_TRUE(honeycomb.has_permanent_set);
  EXPECT_NEAR(evaluate(honeycomb.permanent_set, 0.01), 0.954, 1e-15);
  EXPECT_NEAR(evaluate(honeycomb.friction, 0.01), 0.25, 1e-15);

  // The same named function as a force: 0.01 lb.
  const Contact& panel = model.contacts[1];
  EXPECT_EQ(panel.plane, 1);
  EXPECT_EQ(panel.ellipsoid, 1); // by index
  EXPECT_NEAR(evaluate(panel.force_deflection, 0.01), 0.01 * pound, 1e-15);
  EXPECT_FALSE(panel.has_energy_absorption);
  EXPECT_FALSE(panel.has_permanent_set);
  EXPECT_EQ(evaluate(panel.friction, 0.01), 10000.0);
  EXPECT_EQ(panel.contact_point_factor, 0.5);
}

TEST_F(CaseLoaderTest, FrictionDefaultsToZero) {
  json text = json::parse(honeycomb_case);
  text["contacts"][0].erase("friction");
  const Model model = load_case(write("case.json", text)).model;
  EXPECT_EQ(evaluate(model.contacts[0].friction, 0.1), 0.0);
}

TEST_F(CaseLoaderTest, NamedAndInlineFunctionsAreTheSame) {
  json text = json::parse(honeycomb_case);
  text["contacts"][1]["force_deflection"] = text["functions"]["honeycomb_force"];
  text["contacts"][1]["friction"] = json::parse(R"({"constant": 0.25})");
  text["functions"]["friction_0.25"] = json::parse(R"({"constant": 0.25})");
  text["contacts"][0]["friction"] = "friction_0.25";
  const Model model = load_case(write("case.json", text)).model;
  const ForceFunction& named = model.contacts[0].force_deflection;
  const ForceFunction& inline_copy = model.contacts[1].force_deflection;
  EXPECT_EQ(inline_copy.parts[0].x, named.parts[0].x);
  EXPECT_EQ(inline_copy.parts[0].y, named.parts[0].y);
  for (double x : {0.0, 0.001, 0.01, 0.02, 0.2})
    EXPECT_EQ(evaluate(model.contacts[0].friction, x), evaluate(model.contacts[1].friction, x));
}

TEST_F(CaseLoaderTest, PolynomialAndTwoPartFunctions) {
  json text = json::parse(honeycomb_case);
  // F = 10 + 20 x + 3 x^2 lb (x in inches) from D0 = 0.5 in to 4 in.
  text["functions"]["poly"] = json::parse(R"({"polynomial": [10, 20, 3], "end": 4, "start": 0.5})");
  // Two parts (card E.2 with D2 != 0): a table to 1 in, then F = 50 + 50 x lb to 3 in.
  text["functions"]["two_part"] = json::parse(R"({"parts": [{"table": [[0, 0], [1, 100]]},
                                                             {"polynomial": [50, 50], "end": 3}],
                                                  "start": 0.25, "notes": "two parts"})");
  // A constant part with an end, then a table.
  text["functions"]["step"] = json::parse(R"({"parts": [{"constant": 0.1, "end": 1}, {"table": [[1, 0.2], [2, 0.4]]}]})");
  text["contacts"][0]["force_deflection"] = "poly";
  text["contacts"][1]["force_deflection"] = "two_part";
  text["contacts"][1]["friction"] = "step";
  const Model model = load_case(write("case.json", text)).model;

  const ForceFunction& poly = model.contacts[0].force_deflection;
  ASSERT_EQ(poly.parts.size(), 1u);
  EXPECT_EQ(poly.parts[0].kind, FunctionPart::Kind::polynomial);
  EXPECT_NEAR(poly.start, 0.5 * inch, 1e-15);
  EXPECT_NEAR(poly.parts[0].end, 4 * inch, 1e-15);
  EXPECT_NEAR(poly.parts[0].coefficients[0], 10 * pound, 1e-12);
  EXPECT_NEAR(poly.parts[0].coefficients[1], 20 * pound / inch, 1e-9);
  EXPECT_NEAR(poly.parts[0].coefficients[2], 3 * pound / (inch * inch), 1e-6);
  EXPECT_EQ(poly.parts[0].coefficients[3], 0.0);
  EXPECT_NEAR(evaluate(poly, 2 * inch), (10 + 40 + 12) * pound, 1e-9);

  const ForceFunction& two_part = model.contacts[1].force_deflection;
  ASSERT_EQ(two_part.parts.size(), 2u);
  EXPECT_NEAR(two_part.start, 0.25 * inch, 1e-15);
  EXPECT_EQ(two_part.parts[0].kind, FunctionPart::Kind::table);
  EXPECT_NEAR(two_part.parts[0].end, 1 * inch, 1e-15);
  EXPECT_EQ(two_part.parts[1].kind, FunctionPart::Kind::polynomial);
  EXPECT_NEAR(two_part.parts[1].end, 3 * inch, 1e-15);
  EXPECT_NEAR(evaluate(two_part, 0.5 * inch), 50 * pound, 1e-9);
  EXPECT_NEAR(evaluate(two_part, 2 * inch), 150 * pound, 1e-9);
  EXPECT_NEAR(evaluate(two_part, 4 * inch), 200 * pound, 1e-9); // held above the last end

  const ForceFunction& step = model.contacts[1].friction;
  ASSERT_EQ(step.parts.size(), 2u);
  EXPECT_EQ(step.parts[0].kind, FunctionPart::Kind::constant);
  EXPECT_NEAR(step.parts[0].end, inch, 1e-15);
  EXPECT_NEAR(evaluate(step, 0.5 * inch), 0.1, 1e-15);
  EXPECT_NEAR(evaluate(step, 1.5 * inch), 0.3, 1e-12);
}

TEST_F(CaseLoaderTest, ContactOutputs) {
  json text = json::parse(honeycomb_case);
  text["outputs"] = json::parse(R"([
    {"name": "honeycomb", "kind": "contact", "contact": "honeycomb"},
    {"name": "panel", "kind": "contact", "contact": "friction_panel", "components": ["force", "x"], "unit": "lb"},
    {"name": "crush", "kind": "contact", "contact": "honeycomb", "components": ["deflection"], "unit": "in"}
  ])");
  const Model model = load_case(write("case.json", text)).model;
  // One unit per request: the default (all components, SI) is stored as its forces in N, then the
  // deflection in m, both named "honeycomb" (channels honeycomb.force ... honeycomb.deflection).
  ASSERT_EQ(model.outputs.size(), 4u);
  EXPECT_EQ(model.outputs[0].name, "honeycomb");
  EXPECT_EQ(model.outputs[0].kind, OutputRequest::Kind::contact);
  EXPECT_EQ(model.outputs[0].contact, 0);
  EXPECT_EQ(model.outputs[0].components, (std::vector<std::string>{"force", "friction", "x", "y", "z"}));
  EXPECT_EQ(model.outputs[0].unit, "N");
  EXPECT_EQ(model.outputs[1].name, "honeycomb");
  EXPECT_EQ(model.outputs[1].contact, 0);
  EXPECT_EQ(model.outputs[1].components, std::vector<std::string>{"deflection"});
  EXPECT_EQ(model.outputs[1].unit, "m");
  EXPECT_EQ(model.outputs[2].contact, 1);
  EXPECT_EQ(model.outputs[2].components, (std::vector<std::string>{"force", "x"}));
  EXPECT_EQ(model.outputs[2].unit, "lb");
  EXPECT_NEAR(model.outputs[2].scale, 1 / pound, 1e-15);
  EXPECT_EQ(model.outputs[3].unit, "in");
  EXPECT_NEAR(model.outputs[3].scale, 1 / inch, 1e-12);
}

// The loader's contact components are the engine's, in the engine's order.
TEST(Units, ContactComponentsMatchTheEngine) {
  using Kind = OutputRequest::Kind;
  const std::vector<std::string> loader{"force", "friction", "x", "y", "z", "deflection"};
  EXPECT_EQ(output_dimension(Kind::contact, "force"), Dimension::force);
  EXPECT_EQ(output_dimension(Kind::contact, "z"), Dimension::force);
  EXPECT_EQ(output_dimension(Kind::contact, "deflection"), Dimension::length);
  EXPECT_NEAR(output_unit(Kind::contact, "friction", "lb").scale, 1 / pound, 1e-15);
  EXPECT_NEAR(output_unit(Kind::contact, "deflection", "mm").scale, 1e3, 1e-12);
  EXPECT_THROW(output_unit(Kind::contact, "deflection", "lb"), std::invalid_argument);
  EXPECT_EQ(output_components(Kind::contact), loader);
}

TEST_F(CaseLoaderTest, ContactErrors) {
  auto error_with_contact = [this](void (*change)(json&)) {
    json text = json::parse(honeycomb_case);
    change(text);
    return error_of(write("case.json", text));
  };
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["plane"] = "wall"; }),
            file_prefix() + "/contacts/0/plane: unknown plane \"wall\"");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["segment"] = "HEAD"; }),
            file_prefix() + "/contacts/0/segment: unknown segment \"HEAD\"");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["ellipsoid"] = "head"; }),
            file_prefix() + "/contacts/0/ellipsoid: segment \"PEND\" has no ellipsoid \"head\"");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][1]["ellipsoid"] = 2; }),
            file_prefix() + "/contacts/1/ellipsoid: segment \"PEND\" has no ellipsoid 2 (it has 2; indices start at 0)");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][1]["ellipsoid"] = -1; }),
            file_prefix() + "/contacts/1/ellipsoid: expected an ellipsoid name or an index from 0");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["type"] = "ellipsoid_cylinder"; }),
            file_prefix() + "/contacts/0/type: unknown contact type \"ellipsoid_cylinder\" (expected one of: "
                            "ellipsoid_plane, ellipsoid_ellipsoid)");
  // A segment-segment contact names the other segment's ellipsoid instead of a plane.
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["type"] = "ellipsoid_ellipsoid"; }),
            file_prefix() + "/contacts/0/plane: unknown key; allowed here: name, notes, type, segment, ellipsoid, "
                            "force_deflection, energy_absorption, permanent_set, friction, other_segment, other_ellipsoid");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0].erase("type"); }),
            file_prefix() + "/contacts/0: missing required field \"type\"");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["force_deflection"] = "honeycomb"; }),
            file_prefix() + "/contacts/0/force_deflection: unknown function \"honeycomb\"");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][0]["friction"] = 0.25; }),
            file_prefix() + "/contacts/0/friction: expected a function name or a function object");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][1]["contact_point_factor"] = 2; }),
            file_prefix() + "/contacts/1/contact_point_factor: expected a number from 0 to 1");
  EXPECT_EQ(error_with_contact([](json& t) { t["contacts"][1]["name"] = "honeycomb"; }),
            file_prefix() + "/contacts/1/name: contact \"honeycomb\" is given twice in this file");
  EXPECT_EQ(error_with_contact([](json& t) {
              t["outputs"] = json::parse(R"([{"name": "c", "kind": "contact", "contact": "wall"}])");
            }),
            file_prefix() + "/outputs/0/contact: unknown contact \"wall\"");
  EXPECT_EQ(error_with_contact([](json& t) {
              t["outputs"] = json::parse(R"([{"name": "c", "kind": "contact", "contact": "honeycomb", "unit": "lb"}])");
            }),
            file_prefix() + "/outputs/0/unit: unit \"lb\" does not fit component \"deflection\" (expected one of: SI, "
                            "m, in, mm, ft); give it in another output, or use SI");
  EXPECT_EQ(error_with_contact([](json& t) {
              t["outputs"] = json::parse(R"([{"name": "c", "kind": "contact", "contact": "honeycomb",
                                              "components": ["normal"]}])");
            }),
            file_prefix() + "/outputs/0/components/0: unknown value \"normal\"; expected one of: force, friction, x, y, "
                            "z, deflection");

  // Planes.
  EXPECT_EQ(error_with_contact([](json& t) { t["planes"][0]["corners"][2] = json::array({2.5, 15, 70.25}); }),
            file_prefix() + "/planes/0/corners: the corners are collinear (they span no plane)");
  EXPECT_EQ(error_with_contact([](json& t) { t["planes"][0]["corners"].erase(2); }),
            file_prefix() + "/planes/0/corners: expected 3 corners [[x, y, z], [x, y, z], [x, y, z]]");
  EXPECT_EQ(error_with_contact([](json& t) { t["planes"][0]["normal"] = json::array({1, 0, 0}); }),
            file_prefix() + "/planes/0/normal: unknown key; allowed here: name, notes, corners");
}

TEST_F(CaseLoaderTest, FunctionErrors) {
  auto error_with_function = [this](const char* function) {
    json text = json::parse(honeycomb_case);
    text["functions"]["f"] = json::parse(function);
    return error_of(write("case.json", text));
  };
  // Named functions are checked even when unused.
  EXPECT_EQ(error_with_function(R"({"table": [[0, 0], [0.1, 50], [0.3, 190], [0.2, 340]]})"),
            file_prefix() + "/functions/f/table/3/0: x must increase strictly along the table");
  EXPECT_EQ(error_with_function(R"({"table": [[0, 0], [0, 50]]})"),
            file_prefix() + "/functions/f/table/1/0: x must increase strictly along the table");
  EXPECT_EQ(error_with_function(R"({"constant": 1, "table": [[0, 0], [1, 1]]})"),
            file_prefix() + "/functions/f: give exactly one of constant, table, polynomial, parts "
                            "(found \"constant\", \"table\")");
  EXPECT_EQ(error_with_function(R"({"start": 1})"),
            file_prefix() + "/functions/f: expected a function: an object with one of constant, table, polynomial, parts");
  EXPECT_EQ(error_with_function(R"({"table": [[0, 0]]})"),
            file_prefix() + "/functions/f/table: expected at least 2 points [x, y]");
  EXPECT_EQ(error_with_function(R"({"table": [[0, 0], [1, 2, 3]]})"),
            file_prefix() + "/functions/f/table/1: expected a point [x, y]");
  EXPECT_EQ(error_with_function(R"({"polynomial": [1, 2, 3, 4, 5, 6, 7], "end": 1})"),
            file_prefix() + "/functions/f/polynomial: expected 1 to 6 coefficients c0 .. c5");
  EXPECT_EQ(error_with_function(R"({"polynomial": [1, 2]})"),
            file_prefix() + "/functions/f: missing required field \"end\"");
  EXPECT_EQ(error_with_function(R"({"polynomial": [1, 2], "end": 1, "start": 2})"),
            file_prefix() + "/functions/f/end: expected an end beyond the start");
  EXPECT_EQ(error_with_function(R"({"constant": 1, "end": 2})"),
            file_prefix() + "/functions/f/end: unknown key; allowed here: constant, start, notes");
  EXPECT_EQ(error_with_function(R"({"parts": [{"constant": 1}, {"constant": 2}]})"),
            file_prefix() + "/functions/f/parts/0: a constant part followed by another part needs an \"end\"");
  EXPECT_EQ(error_with_function(R"({"parts": [{"constant": 1, "end": 1}, {"constant": 2}, {"constant": 3}]})"),
            file_prefix() + "/functions/f/parts: expected 1 or 2 parts");
  EXPECT_EQ(error_with_function(R"({"parts": [{"constant": 1, "table": [[0, 0], [1, 1]]}]})"),
            file_prefix() + "/functions/f/parts/0: give exactly one of constant, table, polynomial "
                            "(found \"constant\", \"table\")");
  EXPECT_EQ(error_with_function(R"({"parts": [{"table": [[0, 0], [1, 1]], "start": 0}]})"),
            file_prefix() + "/functions/f/parts/0/start: unknown key; allowed here: table, notes");
  // validate()'s own checks land on the function.
  EXPECT_EQ(error_with_function(R"({"parts": [{"polynomial": [1], "end": 2}, {"constant": 3, "end": 1}]})"),
            file_prefix() + "/functions/f: force function: part ends must increase");
  EXPECT_EQ(error_with_function(R"("honeycomb_force")"),
            file_prefix() + "/functions/f: expected a function object ({\"constant\": ..}, {\"table\": ..}, "
                            "{\"polynomial\": ..} or {\"parts\": ..})");
  // Inline functions report their place in the contact.
  json text = json::parse(honeycomb_case);
  text["contacts"][0]["permanent_set"] = json::parse(R"({"constant": 0.9, "polynomial": [1], "end": 1})");
  EXPECT_EQ(error_of(write("case.json", text)),
            file_prefix() + "/contacts/0/permanent_set: give exactly one of constant, table, polynomial, parts "
                            "(found \"constant\", \"polynomial\")");
}

// A model file may carry planes, functions and contacts; the case patches them by name, and each
// function value keeps the units of the file that wrote it.
TEST_F(CaseLoaderTest, IncludedPlanesFunctionsAndContacts) {
  json model_file = json::parse(honeycomb_case);
  model_file["name"] = "honeycomb_rig";
  write("models/rig.json", model_file);
  const json case_file = json::parse(R"({
    "name": "patched_rig",
    "units": {"length": "mm", "force": "N", "time": "s", "angle": "deg"},
    "include": ["models/rig.json"],
    "functions": {"constant_0.01": {"constant": 0.02}, "stiff": {"table": [[0, 0], [10, 1000]]}},
    "planes": [{"name": "floor", "corners": [[0, 0, 1000], [0, 1000, 1000], [1000, 0, 1000]]}],
    "contacts": [{"name": "honeycomb", "permanent_set": null, "force_deflection": "stiff"},
                 {"name": "floor", "type": "ellipsoid_plane", "plane": "floor", "segment": "PEND",
                  "ellipsoid": "rod", "force_deflection": "honeycomb_force"}],
    "outputs": [{"name": "floor", "kind": "contact", "contact": "floor", "components": ["deflection"], "unit": "mm"}]
  })");
  const Model model = load_case(write("case.json", case_file)).model;
  ASSERT_EQ(model.planes.size(), 3u);
  expect_vector_near(model.planes[2].corner_2, Vec3(0, 1, 1), 1e-15);
  ASSERT_EQ(model.contacts.size(), 3u);
  const Contact& honeycomb = model.contacts[0];
  EXPECT_NEAR(evaluate(honeycomb.energy_absorption, 0.0), 0.02, 1e-15); // patched function
  EXPECT_FALSE(honeycomb.has_permanent_set);                            // deleted by the patch
  EXPECT_NEAR(evaluate(honeycomb.force_deflection, 0.005), 500.0, 1e-9); // the case's mm and N
  EXPECT_NEAR(evaluate(model.contacts[1].force_deflection, 0.0), 0.02, 1e-15); // 0.02 N now
  // The model's table, in the model's inches and pounds, used by the case's contact.
  const Contact& floor = model.contacts[2];
  EXPECT_EQ(floor.plane, 2);
  EXPECT_EQ(floor.ellipsoid, 0);
  EXPECT_NEAR(evaluate(floor.force_deflection, 0.1 * inch), 50 * pound, 1e-9);
  EXPECT_EQ(model.outputs[0].contact, 2);

  // Excluding a plane or a segment drops the contacts on it, with a warning.
  json excluding = case_file;
  excluding.erase("outputs");
  excluding.erase("contacts");
  excluding["exclude"] = json::array({"honeycomb"});
  const LoadedCase loaded = load_case(write("case.json", excluding));
  ASSERT_EQ(loaded.model.planes.size(), 2u);
  EXPECT_EQ(loaded.model.planes[0].name, "friction_panel");
  ASSERT_EQ(loaded.model.contacts.size(), 1u); // "honeycomb" went by name
  EXPECT_EQ(loaded.model.contacts[0].name, "friction_panel");
  EXPECT_EQ(loaded.model.contacts[0].plane, 0);
  EXPECT_TRUE(loaded.warnings.empty());
  excluding["exclude"] = json::array({"friction_panel"});
  const LoadedCase without_panel = load_case(write("case.json", excluding));
  ASSERT_EQ(without_panel.model.contacts.size(), 1u);
  EXPECT_EQ(without_panel.model.contacts[0].name, "honeycomb");
  ASSERT_EQ(without_panel.warnings.size(), 0u); // the plane and the contact share the name
  excluding["include"] = json::array({"models/rig2.json"});
  json renamed = model_file;
  renamed["planes"][1]["name"] = "panel";
  renamed["contacts"][1]["plane"] = "panel";
  write("models/rig2.json", renamed);
  excluding["exclude"] = json::array({"panel"});
  const LoadedCase dropped = load_case(write("case.json", excluding));
  ASSERT_EQ(dropped.model.contacts.size(), 1u);
  ASSERT_EQ(dropped.warnings.size(), 1u);
  EXPECT_NE(dropped.warnings[0].find("/exclude/0: contact \"friction_panel\" dropped: its plane \"panel\" is excluded"),
            std::string::npos)
      << dropped.warnings[0];

  // An included file's function errors name that file.
  model_file["functions"]["honeycomb_force"]["table"][2][0] = 0.05;
  write("models/rig.json", model_file);
  EXPECT_EQ(error_of(write("case.json", case_file)),
            (directory_ / "models/rig.json").string() +
                ": /functions/honeycomb_force/table/2/0: x must increase strictly along the table");
}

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

// ---- Case scalars -----------------------------------------------------------------------------

TEST_F(CaseLoaderTest, ReadsScalars) {
  json text = json::parse(honeycomb_case);
  text["units"]["time"] = "ms";
  text["solver"] = json::parse(R"({"end_time": 200})");
  text["outputs"] = json::parse(R"([{"name": "pendulum", "kind": "segment_orientation", "segment": "PEND"}])");
  text["scalars"] = json::parse(R"([
    {"name": "peak_pitch", "channel": "pendulum.pitch", "statistic": "max", "description": "largest pitch",
     "notes": "whole run"},
    {"name": "early_min", "channel": "pendulum.pitch", "statistic": "min", "from": 10, "to": 50.5},
    {"name": "t_low", "channel": "pendulum.pitch", "statistic": "time_of_min",
     "from": "honeycomb.time_of_first_contact", "to": 200},
    {"name": "pitch_at_low", "channel": "pendulum.pitch", "statistic": "value_at", "at": "t_low"},
    {"name": "t_high", "channel": "pendulum.pitch", "statistic": "time_of_max", "to": "t_low"}
  ])");
  const LoadedCase loaded = load_case(write("case.json", text));
  using Statistic = ScalarRequest::Statistic;
  using Kind = ScalarTime::Kind;
  ASSERT_EQ(loaded.scalars.size(), 5u);
  const ScalarRequest& peak = loaded.scalars[0];
  EXPECT_EQ(peak.name, "peak_pitch");
  EXPECT_EQ(peak.channel, "pendulum.pitch");
  EXPECT_EQ(peak.statistic, Statistic::max);
  EXPECT_EQ(peak.description, "largest pitch");
  EXPECT_EQ(peak.from.kind, Kind::none); // the start of the run
  EXPECT_EQ(peak.to.kind, Kind::none);   // the end of the run
  const ScalarRequest& early = loaded.scalars[1];
  EXPECT_EQ(early.statistic, Statistic::min);
  EXPECT_EQ(early.from.kind, Kind::seconds);
  EXPECT_NEAR(early.from.seconds, 0.010, 1e-15); // case time units: ms
  EXPECT_NEAR(early.to.seconds, 0.0505, 1e-15);
  EXPECT_EQ(early.description, "");
  const ScalarRequest& low = loaded.scalars[2];
  EXPECT_EQ(low.statistic, Statistic::time_of_min);
  EXPECT_EQ(low.from.kind, Kind::scalar);
  EXPECT_EQ(low.from.scalar, "honeycomb.time_of_first_contact");
  EXPECT_NEAR(low.to.seconds, 0.2, 1e-15);
  const ScalarRequest& at_low = loaded.scalars[3];
  EXPECT_EQ(at_low.statistic, Statistic::value_at);
  EXPECT_EQ(at_low.at.kind, Kind::scalar);
  EXPECT_EQ(at_low.at.scalar, "t_low");
  EXPECT_EQ(loaded.scalars[4].statistic, Statistic::time_of_max);
  EXPECT_EQ(loaded.scalars[4].to.scalar, "t_low");
  EXPECT_EQ(loaded.scalars[4].from.kind, Kind::none);

  // No "scalars": none.
  text.erase("scalars");
  EXPECT_TRUE(load_case(write("case.json", text)).scalars.empty());
}

TEST_F(CaseLoaderTest, ScalarErrors) {
  auto error_with_scalars = [this](const char* scalars) {
    json text = json::parse(honeycomb_case);
    text["solver"] = json::parse(R"({"end_time": 0.2})");
    text["scalars"] = json::parse(scalars);
    return error_of(write("case.json", text));
  };
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "mean"}])"),
            file_prefix() + "/scalars/0/statistic: unknown value \"mean\"; expected one of: min, max, value_at, "
                            "time_of_min, time_of_max, frequency, peak_ratio");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c"}])"),
            file_prefix() + "/scalars/0: missing required field \"statistic\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max"},
                                   {"name": "v", "channel": "c", "statistic": "value_at"}])"),
            file_prefix() + "/scalars/1: missing required field \"at\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "at": 0.1}])"),
            file_prefix() + "/scalars/0/at: \"at\" is only for statistic value_at (a window is \"from\" and \"to\")");
  EXPECT_EQ(error_with_scalars(R"([{"name": "v", "channel": "c", "statistic": "value_at", "at": 0.1, "to": 0.2}])"),
            file_prefix() + "/scalars/0/to: \"to\" sets a window; statistic value_at takes only \"at\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max"},
                                   {"name": "s", "channel": "d", "statistic": "min"}])"),
            file_prefix() + "/scalars/1/name: duplicate scalar name");
  EXPECT_EQ(error_with_scalars(R"([{"name": "honeycomb.time_of_first_contact", "channel": "c", "statistic": "max"}])"),
            file_prefix() + "/scalars/0/name: scalar name \"honeycomb.time_of_first_contact\" is taken by the "
                            "first-contact time of contact \"honeycomb\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "a/b", "channel": "c", "statistic": "max"}])"),
            file_prefix() + "/scalars/0/name: expected a non-empty name without '/'");
  EXPECT_EQ(error_with_scalars(R"([{"channel": "c", "statistic": "max"}])"),
            file_prefix() + "/scalars/0: missing required field \"name\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "statistic": "max"}])"),
            file_prefix() + "/scalars/0: missing required field \"channel\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "window": [0, 1]}])"),
            file_prefix() + "/scalars/0/window: unknown key; allowed here: name, channel, statistic, from, to, at, "
                            "description, notes");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": 0.15, "to": 0.1}])"),
            file_prefix() + "/scalars/0/to: the window ends before it starts (\"from\" is later)");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "to": 0.3}])"),
            file_prefix() + "/scalars/0/to: expected a time within the run (0 to the solver's end_time)");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": -0.1}])"),
            file_prefix() + "/scalars/0/from: expected a time within the run (0 to the solver's end_time)");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": true}])"),
            file_prefix() + "/scalars/0/from: expected a time (a number) or the name of a scalar");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": "s"}])"),
            file_prefix() + "/scalars/0/from: a scalar cannot refer to itself");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": "t"},
                                   {"name": "t", "channel": "c", "statistic": "time_of_max"}])"),
            file_prefix() + "/scalars/0/from: scalar \"t\" comes later in \"scalars\" (/scalars/1); scalars are "
                            "computed in order");
  EXPECT_EQ(error_with_scalars(R"({"name": "s"})"), file_prefix() + "/scalars: expected an array");

  // Only the case itself may ask for scalars.
  write("model.json", json::parse(R"({"name": "m", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
                                       "scalars": []})"));
  json text = json::parse(pendulum_case);
  text["include"] = json::array({"model.json"});
  EXPECT_EQ(error_of(write("case.json", text)),
            (directory_ / "model.json").string() + ": /scalars: only the top-level case may set this (this file is included)");
}

// ---- The Part 572 model -----------------------------------------------------------------------

TEST_F(CaseLoaderTest, Part572ModelLoads) {
  const fs::path model_file = fs::path(CVS_SOURCE_DIR) / "cases/models/part572_50th.json";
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
} // namespace cvs
