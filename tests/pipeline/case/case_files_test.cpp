// Includes, merge patches and exclusions across a case's files.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include "core/rotation.hpp"

#include <string>

namespace cvs::case_test {
namespace {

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

} // namespace
} // namespace cvs::case_test
