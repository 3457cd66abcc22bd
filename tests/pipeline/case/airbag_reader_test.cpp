// An inflating bag in a dynamic case (report Section 5.2; ATB card D.4): its gas supply, vent and
// deployment read in SI, and the case runs with the bag's full time among its scalars.
#include "tests/pipeline/case/case_loader_test_support.hpp"

#include "core/simulate.hpp"

#include <cmath>
#include <string>

namespace cvs::case_test {
namespace {

constexpr double psi = pound / (inch * inch);

// The pendulum case with a bag deploying rearward from 30 in ahead of BOB's ellipsoid, the note's
// sled supply (3000 psig, 126.1 in^3, 0.94 in^2, 530 degR), a vent, and 80 ms to run.
json inflating_bag_case() {
  json text = pendulum_case_for_belts();
  text["airbags"] = json::parse(R"([{
    "name": "bag", "semi_axes": [14, 22.5, 14], "orientation_ypr": [180, 0, 0], "ambient_pressure": 14.7,
    "polytropic_exponent": 1.4, "contacts": [{"name": "bob", "segment": "BOB", "ellipsoid": "body"}],
    "inflation": {"deployment_point": [30, 0, 72], "deployment_time": 0.002, "supply_gauge_pressure": 3000,
                  "cylinder_volume": 126.1, "throat_area": 0.94, "temperature_rankine": 530,
                  "accommodate_penetration_during_deployment": false},
    "vent": {"opening_pressure": 1, "area": 2}}])");
  text["solver"] = json::parse(R"({"end_time": 0.08, "output_interval": 0.001})");
  text["outputs"] = json::parse(R"([{"name": "bag", "kind": "airbag", "airbag": "bag", "components": ["pressure"], "unit": "psi"}])");
  return text;
}

TEST_F(CaseLoaderTest, InflatingBagLoadsItsSupplyAndVentInSI) {
  const Model model = load_case(write("case.json", inflating_bag_case())).model;
  ASSERT_EQ(model.airbags.size(), 1u);
  const Airbag& bag = model.airbags[0];
  EXPECT_TRUE(bag.inflating);
  EXPECT_FALSE(bag.accommodate_penetration_during_deployment);
  expect_vector_near(bag.deployment_point, Vec3(30, 0, 72) * inch, 1e-15);
  EXPECT_NEAR(bag.supply.supply_gauge_pressure, 3000 * psi, 1e-6);
  EXPECT_NEAR(bag.supply.ambient_pressure, 14.7 * psi, 1e-9);
  EXPECT_NEAR(bag.supply.cylinder_volume, 126.1 * inch * inch * inch, 1e-15);
  EXPECT_NEAR(bag.supply.throat_area, 0.94 * inch * inch, 1e-15);
  EXPECT_NEAR(bag.supply.temperature, 530.0 / 1.8, 1e-12);
  EXPECT_DOUBLE_EQ(bag.supply.gas_constant, 287.05);
  EXPECT_DOUBLE_EQ(bag.supply.deployment_time, 0.002);
  EXPECT_NEAR(bag.vent.opening_pressure, 1 * psi, 1e-9);
  EXPECT_NEAR(bag.vent.area, 2 * inch * inch, 1e-15);
}

TEST_F(CaseLoaderTest, InflatingBagCaseRunsAndSaysWhenTheBagWasFull) {
  const Results results = simulate(load_case(write("case.json", inflating_bag_case())).model);
  const Scalar* full = results.find_scalar("bag.time_full");
  ASSERT_NE(full, nullptr);
  const double full_time = full->value;
  // The supply delivers the bag's volume at best asymptotically (V0 = g pa V_full / p0), so the
  // bag away from the bob never fills: -1, and no pressure.
  EXPECT_EQ(full_time, -1.0);
  const Channel* pressure = results.find_channel("bag.pressure");
  ASSERT_NE(pressure, nullptr);
  for (const double value : pressure->values) EXPECT_EQ(value, 0.0);
}

TEST_F(CaseLoaderTest, RigidBodyBagGetsAFreeSegmentAtItsFullPlaceAndItsTieSpringInSI) {
  json text = inflating_bag_case();
  text["airbags"][0]["rigid_body"] = json::parse(R"({"tie_stiffness": 100})");
  text["airbags"][0]["weight"] = 2.0;
  const Model model = load_case(write("case.json", text)).model;
  const Airbag& bag = model.airbags[0];
  ASSERT_GE(bag.body_segment, 0);
  EXPECT_EQ(model.segments[bag.body_segment].name, "bag_body");
  EXPECT_NEAR(bag.tie_stiffness, 100 * pound / inch, 1e-9);
  EXPECT_EQ(model.joints.back().type, JointType::free);
  // Where the full bag starts: 14 in rearward (its x axis) of the deployment point.
  expect_vector_near(model.initial_state.back().position, Vec3(16, 0, 72) * inch, 1e-12);
  EXPECT_GT(model.segments[bag.body_segment].mass, 2.0 * pound / standard_gravity);
  text["airbags"][0]["rigid_body"] = json::parse(R"({"tie_stiffness": -1})");
  EXPECT_NE(error_of(write("case.json", text)).find("/airbags/0/rigid_body/tie_stiffness"), std::string::npos);
}

} // namespace
} // namespace cvs::case_test
