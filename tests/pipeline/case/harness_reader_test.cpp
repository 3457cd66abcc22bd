// Harness belts: anchors, tie points, points, webbing functions, limiters, convergence settings.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace cvs::case_test {
namespace {

// The pendulum case (PEND, BOB) wearing a two-belt harness: a lap belt from a vehicle anchor with a
// limiter over two points of BOB's ellipsoid to a tie point, and a strap from PEND to the tie.
json harness_case() {
  json text = pendulum_case_for_belts();
  text["harnesses"] = json::parse(R"([{
    "name": "restraint", "convergence": "cvs_1980",
    "tie_points": [{"name": "latch", "segment": "BOB", "ellipsoid": "body", "position": [0, 4, 0], "friction": 0.5}],
    "belts": [
      {"name": "lap", "from": {"anchor": "vehicle", "position": [10, -10, 20], "limiter": {"force": 1500, "max_stroke": 6}},
       "to": {"tie": "latch"}, "friction_along": 0.5, "friction_across": 1.0,
       "points": [{"segment": "BOB", "ellipsoid": "body", "position": [5, -2, 0]},
                  {"segment": "BOB", "ellipsoid": 0, "position": [5, 2, 0], "friction_along": 0.1, "keep": true}],
       "webbing": "webbing", "energy_absorption": {"constant": 0.3}, "permanent_set": {"constant": 0.8}, "slack": 0.5},
      {"name": "strap", "from": {"anchor": "PEND", "position": [0, 0, 1]}, "to": {"tie": "latch"},
       "webbing": "webbing", "slack": -0.25,
       "rate_dependence": {"factor": {"constant": 1}, "rate_function": {"table": [[0, 0], [10, 100]]}}}
    ]}])");
  text["outputs"] = json::parse(R"([{"name": "lap", "kind": "belt", "belt": "lap", "components": ["force"], "unit": "lb"},
                                    {"name": "lap_travel", "kind": "belt", "belt": "lap", "components": ["slip", "stroke"], "unit": "in"},
                                    {"name": "latch", "kind": "tie_point", "tie": "latch", "unit": "in"}])");
  return text;
}

TEST_F(CaseLoaderTest, HarnessLoadsInSIWithItsDefaultsAndOverrides) {
  const Model model = load_case(write("case.json", harness_case())).model;
  ASSERT_EQ(model.harnesses.size(), 1u);
  const Harness& harness = model.harnesses[0];
  EXPECT_EQ(harness.max_iterations, 10);
  EXPECT_DOUBLE_EQ(harness.tolerance, 0.01);
  EXPECT_DOUBLE_EQ(harness.update_interval, 1e-4) << "default: every 0.1 ms";
  ASSERT_EQ(harness.ties.size(), 1u);
  EXPECT_EQ(harness.ties[0].segment, 1);
  expect_vector_near(harness.ties[0].position, Vec3(0, 4, 0) * inch, 1e-15);
  EXPECT_DOUBLE_EQ(harness.ties[0].friction, 0.5);
  EXPECT_FALSE(harness.ties[0].directional) << "one coefficient: a circular cone";
  ASSERT_EQ(harness.belts.size(), 2u);
  const HarnessBelt& lap = harness.belts[0];
  EXPECT_EQ(lap.first.kind, BeltEnd::Kind::anchor);
  EXPECT_EQ(lap.first.segment, reference_frame);
  EXPECT_NEAR(lap.first.limiter.force, 1500 * pound, 1e-9);
  EXPECT_NEAR(lap.first.limiter.max_stroke, 6 * inch, 1e-15);
  EXPECT_EQ(lap.last.kind, BeltEnd::Kind::tie);
  ASSERT_EQ(lap.points.size(), 2u);
  EXPECT_DOUBLE_EQ(lap.points[0].friction_along, 0.5);
  EXPECT_DOUBLE_EQ(lap.points[0].friction_across, 1.0);
  EXPECT_DOUBLE_EQ(lap.points[1].friction_along, 0.1);
  EXPECT_TRUE(lap.points[1].keep);
  EXPECT_NEAR(evaluate(lap.webbing, 0.02), 500 * pound, 1e-9) << "force against strain";
  EXPECT_TRUE(lap.has_energy_absorption);
  EXPECT_NEAR(lap.slack, 0.5 * inch, 1e-15);
  const HarnessBelt& strap = harness.belts[1];
  EXPECT_EQ(strap.first.segment, 0);
  EXPECT_FALSE(strap.first.limiter.present());
  EXPECT_TRUE(strap.rate_dependent);
  EXPECT_NEAR(evaluate(strap.rate_function, 5.0), 50 * pound, 1e-9) << "force against strain rate in 1/s";
  EXPECT_NEAR(strap.slack, -0.25 * inch, 1e-15);
  // Outputs: the force in lb, slip and stroke in in, the tie's position.
  ASSERT_EQ(model.outputs.size(), 3u);
  EXPECT_EQ(model.outputs[0].belt, 0);
  EXPECT_NEAR(model.outputs[0].scale, 1.0 / pound, 1e-12);
  EXPECT_NEAR(model.outputs[1].scale, 1.0 / inch, 1e-12);
  EXPECT_EQ(model.outputs[2].tie, 0);
}

TEST_F(CaseLoaderTest, HarnessUpdateIntervalIsATimeInTheCaseUnits) {
  json text = harness_case();
  text["units"]["time"] = "ms";
  text["harnesses"][0]["update_interval"] = 0.25;
  EXPECT_DOUBLE_EQ(load_case(write("case.json", text)).model.harnesses[0].update_interval, 2.5e-4);
}

TEST_F(CaseLoaderTest, TiePointTakesAtbsTwoCoefficientsAlongAndAcrossInsteadOfOne) {
  json text = harness_case();
  text["harnesses"][0]["tie_points"][0].erase("friction");
  text["harnesses"][0]["tie_points"][0]["friction_along"] = 0.1;
  text["harnesses"][0]["tie_points"][0]["friction_across"] = 1.0;
  const TiePoint tie = load_case(write("case.json", text)).model.harnesses[0].ties[0];
  EXPECT_TRUE(tie.directional);
  EXPECT_DOUBLE_EQ(tie.friction_along, 0.1);
  EXPECT_DOUBLE_EQ(tie.friction_across, 1.0);
  text["harnesses"][0]["tie_points"][0]["friction"] = 0.5;
  EXPECT_EQ(error_of(write("case.json", text)),
            file_prefix() + "/harnesses/0/tie_points/0/friction: give either \"friction\" or \"friction_along\" and "
                            "\"friction_across\", not both");
}

TEST_F(CaseLoaderTest, BadHarnessesAreNamedByTheirJsonPointer) {
  auto error_with_change = [&](auto change) {
    json text = harness_case();
    change(text);
    return error_of(write("case.json", text));
  };
  const std::string prefix = file_prefix() + "/harnesses/0/";
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["belts"][0]["to"]["tie"] = "buckle"; }),
            prefix + "belts/0/to/tie: harness \"restraint\" has no tie point \"buckle\"");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["belts"][0]["points"][0]["ellipsoid"] = "chest"; }),
            prefix + "belts/0/points/0/ellipsoid: segment \"BOB\" has no ellipsoid \"chest\"");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["belts"][1]["name"] = "lap"; }),
            prefix + "belts/1/name: duplicate belt name");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["belts"][0]["from"]["limiter"]["force"] = 0; }),
            prefix + "belts/0/from/limiter/force: expected a positive force");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["belts"][1]["energy_absorption"] = {{"constant", 0.3}}; }),
            prefix + "belts/1/rate_dependence: a rate-dependent webbing has no R and G (ATB FUNC_RATE_DEP): remove "
                     "energy_absorption and permanent_set");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["belts"][1]["to"] = {{"anchor", "vehicle"}, {"position", {0, 0, 0}}}; }),
            prefix + "tie_points: tie point \"latch\" joins 1 belt end(s); a tie point joins two or more");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["convergence"] = "fast"; }),
            prefix + "convergence: unknown value \"fast\"; expected one of: atb, cvs_1980");
  EXPECT_EQ(error_with_change([](json& t) { t["harnesses"][0]["update_interval"] = -1; }),
            prefix + "update_interval: expected a positive time");
  EXPECT_EQ(error_with_change([](json& t) { t["outputs"][0]["belt"] = "sash"; }),
            file_prefix() + "/outputs/0/belt: unknown belt \"sash\"");
}

} // namespace
} // namespace cvs::case_test
