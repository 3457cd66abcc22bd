// Planes, force-deflection functions and contacts.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include "core/outputs.hpp"
#include "pipeline/units/units.hpp"

#include <string>
#include <vector>

namespace cvs::case_test {
namespace {

// ---- Planes, functions and contacts -----------------------------------------------------------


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

} // namespace
} // namespace cvs::case_test
