// Shared fixtures of the case loader tests: the report's units, a two-segment pendulum case and
// the Appendix B honeycomb case in them, a scratch folder per test, and a fixture that writes case
// files there and loads them.
#pragma once

#include "pipeline/case/case_loader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <unistd.h>
#include <utility>

namespace cvs::case_test {

using json = nlohmann::json;
namespace fs = std::filesystem;

inline constexpr double inch = 0.0254;
inline constexpr double pound = 4.4482216152605;
inline constexpr double deg = std::numbers::pi / 180.0;
inline constexpr double inch_pound = inch * pound;

// A two-segment case in the report's units: a pendulum on a pin to the reference with a bob on a ball joint.
inline const char* const pendulum_case = R"json({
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

// A fresh scratch folder per test, named by `prefix`, the test and the process; removed afterwards.
class ScratchFolderTest : public ::testing::Test {
 protected:
  explicit ScratchFolderTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    const std::string test_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    directory_ = fs::temp_directory_path() / (prefix_ + test_name + "_" + std::to_string(::getpid()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path directory_;

 private:
  std::string prefix_;
};

class CaseLoaderTest : public ScratchFolderTest {
 protected:
  CaseLoaderTest() : ScratchFolderTest("cvs_case_loader_") {}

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
};

// The pendulum case with an ellipsoid "body" on BOB and a function "webbing" (25,000 lb per unit
// strain) for belts to wrap and pull with.
inline json pendulum_case_for_belts() {
  json text = json::parse(pendulum_case);
  text["segments"][1]["ellipsoids"] = json::parse(R"([{"name": "body", "semi_axes": [5, 4, 6]}])");
  text["functions"] = json::parse(R"({"webbing": {"polynomial": [0, 25000], "end": 1}})");
  return text;
}

inline void expect_matrix_near(const Mat3& actual, const Mat3& expected, double tolerance) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tolerance) << "actual\n" << actual << "\nexpected\n" << expected;
}

inline void expect_vector_near(const Vec3& actual, const Vec3& expected, double tolerance) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

inline int index_of_joint(const Model& model, const std::string& name) {
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
    if (model.joints[j].name == name) return j;
  return -1;
}

inline int index_of_segment(const Model& model, const std::string& name) {
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s)
    if (model.segments[s].name == name) return s;
  return -1;
}

// The honeycomb and friction-panel contacts of Appendix B (cards D.2, E, F.1), on a pendulum with
// a sphere. Function "constant_0.01" is both the R factor of the honeycomb (dimensionless) and the
// force-deflection function of the friction panel (0.01 lb), as in the deck.
inline const char* const honeycomb_case = R"json({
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

} // namespace cvs::case_test
