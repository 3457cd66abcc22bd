// The deploying bag with no occupant: its scale is (V_g / V_full)^(1/3) exactly, its centre
// travels s a along its x axis from the deployment point, and it is full exactly when the gas
// delivered reaches its volume, at the time the blowdown's closed form gives.
#include "core/airbag_deployment.hpp"

#include "core/airbag_gas_supply.hpp"
#include "core/airbag_penetration.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cvs {
namespace {

const Vec3 bag_semi_axes(0.3556, 0.5715, 0.3556); // 14 x 22.5 x 14 in
const Vec3 rearward(-1.0, 0.0, 0.0);
const Vec3 dash_point(0.9, 0.0, -0.4);

TEST(AirbagDeployment, ScaleIsTheCubeRootOfTheVolumeFractionAndTheCentreTravelsSTimesA) {
  const double full = ellipsoid_volume(bag_semi_axes);
  for (const double fraction : {0.0, 0.001, 0.2, 0.77, 0.999}) {
    const DeploymentGeometry geometry = deployment_geometry(bag_semi_axes, rearward, dash_point, fraction * full);
    EXPECT_FALSE(geometry.full);
    EXPECT_NEAR(geometry.scale, std::cbrt(fraction), 1e-15);
    EXPECT_NEAR((geometry.semi_axes - geometry.scale * bag_semi_axes).norm(), 0.0, 1e-15);
    EXPECT_NEAR(ellipsoid_volume(geometry.semi_axes), fraction * full, 1e-12 * full);
    EXPECT_NEAR((geometry.center - (dash_point + geometry.scale * bag_semi_axes.x() * rearward)).norm(), 0.0, 1e-15);
  }
  const DeploymentGeometry over = deployment_geometry(bag_semi_axes, rearward, dash_point, 1.5 * full);
  EXPECT_TRUE(over.full);
  EXPECT_EQ(over.scale, 1.0);
}

TEST(AirbagDeployment, BagFedByTheSupplyIsFullWhenTheClosedFormSaysAnalytic) {
  // A supply able to deliver 2 % more than the bag holds: full when 1 - p/p0 = 1/1.02, i.e. at
  // t_d + ((1 - 1/1.02)^(-(g-1)/(2g)) - 1) / C.
  GasSupply supply;
  supply.deployment_time = 0.002;
  supply.supply_gauge_pressure = 2.0e7;
  supply.throat_area = 6.0e-4;
  const double full = ellipsoid_volume(bag_semi_axes);
  supply.cylinder_volume = 1.02 * full * supply.heat_capacity_ratio * supply.ambient_pressure /
                           (supply.ambient_pressure + supply.supply_gauge_pressure);
  const double gamma = supply.heat_capacity_ratio;
  const double full_time =
      supply.deployment_time + (std::pow(1.0 - 1.0 / 1.02, -(gamma - 1.0) / (2.0 * gamma)) - 1.0) / blowdown_rate(supply);
  auto at = [&](double time) {
    return deployment_geometry(bag_semi_axes, rearward, dash_point, gas_supply_state(supply, time).delivered_volume);
  };
  EXPECT_FALSE(at(full_time * (1.0 - 1e-9)).full);
  EXPECT_TRUE(at(full_time * (1.0 + 1e-9)).full);
  EXPECT_GT(at(0.5 * full_time).scale, 0.0);
  EXPECT_LT(at(0.5 * full_time).scale, 1.0);
}

} // namespace
} // namespace cvs
