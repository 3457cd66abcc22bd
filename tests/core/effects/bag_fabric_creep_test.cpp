// bag_fabric_creep: a Kelvin-Voigt volume dV_c/dt = (C (p - p0) - V_c) / tau. After a hold much
// longer than tau the bag is where the stretch effect of the same compliance puts it at once; on
// unloading after the hold the force is lower than on loading at the same stroke (Section 4.3).
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "tests/core/airbag_test_models.hpp"
#include "tests/core/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

using test::ambient;
using test::bag_on_floor;
using test::bag_radius;
using test::channel;
using test::initial_gauge;

const double compliance = 4.0 / 3.0 * std::numbers::pi * std::pow(bag_radius, 3) / (ambient + initial_gauge);

// Stroke 0.08 m in 10 s, held until `hold_end`, back to 0 over 10 s; every 0.1 s.
Model loaded_and_held(double hold_end) {
  Model model = bag_on_floor(5.0, 0.08);
  model.prescribed_motions[0].time = {0.0, 10.0, hold_end, hold_end + 10.0};
  model.prescribed_motions[0].displacement = {0.0, 0.08, 0.08, 0.0};
  model.solver.end_time = hold_end + 10.0;
  model.solver.output_interval = 0.1;
  return model;
}

double value_at(const Results& results, const std::string& name, double time) {
  const auto& values = channel(results, name);
  for (std::size_t k = 0; k < results.time.size(); ++k)
    if (std::abs(results.time[k] - time) < 1e-9) return values[k];
  throw std::runtime_error("no sample at the time");
}

TEST(BagFabricCreep, LongHoldEndsAtTheStretchEquilibriumOfTheSameCompliance) {
  const double tau = 5.0, hold_end = 200.0; // 38 time constants
  Model creeping = loaded_and_held(hold_end), stretched = creeping;
  enable_effect(creeping, {"bag_fabric_creep", "bag", test::effect_parameters({compliance, tau})});
  enable_effect(stretched, {"bag_fabric_stretch", "bag", test::effect_parameters({compliance})});
  const Results a = simulate(creeping), b = simulate(stretched);
  const double creep_end = value_at(a, "bag.pressure", hold_end), stretch_end = value_at(b, "bag.pressure", hold_end);
  EXPECT_NEAR(creep_end / stretch_end, 1.0, 1e-9);
  // At the end of loading, 2 tau in, the creep has not caught up: the pressure is higher.
  EXPECT_GT(value_at(a, "bag.pressure", 10.0), value_at(b, "bag.pressure", 10.0) * 1.01);
}

TEST(BagFabricCreep, UnloadingAfterTheHoldPressesLessThanLoadingAtTheSameStroke) {
  const double hold_end = 130.0;
  Model model = loaded_and_held(hold_end);
  enable_effect(model, {"bag_fabric_creep", "bag", test::effect_parameters({compliance, 60.0})});
  const Results results = simulate(model);
  for (const double stroke : {0.02, 0.04, 0.06}) {
    const double loading = value_at(results, "top.force", stroke / 0.08 * 10.0);
    const double unloading = value_at(results, "top.force", hold_end + (0.08 - stroke) / 0.08 * 10.0);
    EXPECT_LT(unloading, 0.95 * loading) << stroke;
  }
  // The pressure falls during the hold.
  EXPECT_LT(value_at(results, "bag.pressure", hold_end), value_at(results, "bag.pressure", 10.0));
}

} // namespace
} // namespace cvs
