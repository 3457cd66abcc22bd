// pivot_friction: T = c rate + T_c x (2 - x) sign(rate), x = min(1, |rate| / full_rate), on a pin
// to the reference; run on the verification compound pendulum (W = 180.37 lb, I_cg = 389.55
// lb-in-s^2, CG 62.6 in below the pin), loaded from its case with the effect in the case's units.
//
// Coulomb only: over a half swing from -A_n (at rest) to A_(n+1) (at rest) the friction takes
// T_c (A_n + A_(n+1)) from the potential energy, so m g l (cos A_(n+1) - cos A_n) = T_c (A_n + A_(n+1))
// exactly; for small angles A_n - A_(n+1) = 2 T_c / (m g l) (the equilibrium shifts by
// T_c / (m g l) against the swing on each half).
// Viscous only, small angles: I_p theta'' + c theta' + m g l theta = 0, zeta = c / (2 sqrt(I_p m g l)),
// successive extremes in ratio exp(-pi zeta / sqrt(1 - zeta^2)).
#include "core/effects/effect_library.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "tests/core/test_models.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace cvs {
namespace {

using json = nlohmann::json;
using std::numbers::pi;
constexpr double inch_pound = 0.0254 * 4.4482216152605;

class PivotFriction : public test::ScratchDirectoryTest {
 protected:
  // The compound pendulum released at rest from `release` deg, with the pin angle as an output.
  LoadedCase compound_pendulum(double release, double end_time, const json& effects) {
    json text = test::committed_case_copy("verification/compound_pendulum");
    text["initial_state"]["joints"]["PT"]["angle"] = release;
    text["solver"]["end_time"] = end_time;
    text["solver"]["output_interval"] = 1e-4;
    text["solver"]["relative_tolerance"] = 1e-9;
    text["solver"]["absolute_tolerance"] = 1e-11;
    text["outputs"] = json::parse(R"([{"name": "pin", "kind": "joint_angle", "joint": "PT"}])");
    text["effects"] = effects;
    return load_case(write_json("case.json", text));
  }

  // |angle| at each turning point (rate changing sign), starting with the release.
  static std::vector<double> turning_amplitudes(const Results& results, double release) {
    const auto& angle = results.find_channel("pin.flexure")->values;
    const auto& rate = results.find_channel("pin.flexure_rate")->values;
    std::vector<double> amplitudes{std::abs(release)};
    for (std::size_t k = 1; k < rate.size(); ++k)
      if (rate[k - 1] * rate[k] < 0.0) amplitudes.push_back(std::max(std::abs(angle[k - 1]), std::abs(angle[k])));
    return amplitudes;
  }

  struct Pendulum {
    double mgl = 0.0;        // N m
    double inertia = 0.0;    // kg m^2 about the pin
  };
  static Pendulum pendulum_of(const Model& model) {
    const double l = model.joints[0].location_in_child.norm();
    const double m = model.segments[0].mass;
    return {m * standard_gravity * l, model.segments[0].principal_moments.y() + m * l * l};
  }
};

TEST_F(PivotFriction, CoulombTorqueTakesItsWorkFromEachHalfSwing) {
  // 442.5 in-lb = 50 N m against m g l = 1275.7 N m, released at -54 deg (the case's own swing).
  const double coulomb = 442.5; // in-lb
  const LoadedCase loaded = compound_pendulum(
      -54.0, 7.5, json::parse(R"([{"type": "pivot_friction", "on": "PT", "coulomb": 442.5, "full_rate": 0.1}])"));
  ASSERT_EQ(loaded.effects.size(), 1u);
  const double torque = coulomb * inch_pound;
  EXPECT_NEAR(loaded.effects[0].parameters[0], torque, 1e-12);
  EXPECT_NEAR(loaded.effects[0].parameters[2], 0.1 * degree, 1e-15);
  const Pendulum p = pendulum_of(loaded.model);
  EXPECT_NEAR(p.mgl, 1275.73, 0.01);
  const Results results = simulate(loaded.model);
  const std::vector<double> a = turning_amplitudes(results, 54.0 * degree);
  ASSERT_GE(a.size(), 5u);
  double worst = 0.0;
  for (std::size_t n = 0; n + 1 < a.size(); ++n) {
    SCOPED_TRACE(n);
    const double potential_drop = p.mgl * (std::cos(a[n + 1]) - std::cos(a[n]));
    const double friction_work = torque * (a[n] + a[n + 1]);
    EXPECT_NEAR(potential_drop, friction_work, 1e-3 * friction_work);
    worst = std::max(worst, std::abs(potential_drop / friction_work - 1.0));
  }
  RecordProperty("half_swings", static_cast<int>(a.size() - 1));
  RecordProperty("worst_energy_relative_error", ::testing::PrintToString(worst));
  // Without the friction the case swings back to 54 deg.
  EXPECT_LT(a[1], 50.0 * degree);
}

TEST_F(PivotFriction, SmallAngleCoulombDecrementIsTwiceTheTorqueOverMgl) {
  // T_c = 49.4 in-lb: 2 T_c / (m g l) = 0.50 deg per half swing from 5 deg.
  const LoadedCase loaded = compound_pendulum(
      -5.0, 7.5, json::parse(R"([{"type": "pivot_friction", "on": "PT", "coulomb": 49.4, "full_rate": 0.1}])"));
  const Pendulum p = pendulum_of(loaded.model);
  const double decrement = 2.0 * 49.4 * inch_pound / p.mgl;
  const Results results = simulate(loaded.model);
  const std::vector<double> a = turning_amplitudes(results, 5.0 * degree);
  ASSERT_GE(a.size(), 5u);
  double worst = 0.0;
  for (std::size_t n = 0; n + 1 < a.size(); ++n) {
    EXPECT_NEAR(a[n] - a[n + 1], decrement, 2e-2 * decrement) << n;
    worst = std::max(worst, std::abs((a[n] - a[n + 1]) / decrement - 1.0));
  }
  RecordProperty("worst_decrement_relative_error", ::testing::PrintToString(worst));
}

TEST_F(PivotFriction, ViscousTorqueDecaysAtTheAnalyticDampingRatio) {
  // c = 3.5 in-lb-s/deg = 22.66 N m s/rad against 2 sqrt(I_p m g l) = 1131 N m s: zeta = 0.0200.
  const double viscous = 3.5; // in-lb-s/deg
  const LoadedCase loaded = compound_pendulum(
      -2.0, 7.5, json::parse(R"([{"type": "pivot_friction", "on": "PT", "coulomb": 0, "viscous": 3.5}])"));
  const double c = viscous * inch_pound / degree;
  EXPECT_NEAR(loaded.effects[0].parameters[1], c, 1e-12 * c);
  const Pendulum p = pendulum_of(loaded.model);
  const double zeta = c / (2.0 * std::sqrt(p.inertia * p.mgl));
  const Results results = simulate(loaded.model);
  const std::vector<double> a = turning_amplitudes(results, 2.0 * degree);
  ASSERT_GE(a.size(), 5u);
  const double half_decrement = std::log(a.front() / a.back()) / (a.size() - 1);
  const double measured_zeta = half_decrement / std::sqrt(pi * pi + half_decrement * half_decrement);
  EXPECT_NEAR(measured_zeta, zeta, 2e-2 * zeta);
  RecordProperty("zeta", ::testing::PrintToString(zeta));
  RecordProperty("zeta_relative_error", ::testing::PrintToString(measured_zeta / zeta - 1.0));
  // Each half swing, not only on average.
  for (std::size_t n = 0; n + 1 < a.size(); ++n)
    EXPECT_NEAR(a[n + 1] / a[n], std::exp(-pi * zeta / std::sqrt(1.0 - zeta * zeta)), 1e-3) << n;
}

TEST_F(PivotFriction, BearingTorqueIsViscousPlusTheRampedCoulombTorque) {
  const LoadedCase loaded = compound_pendulum(
      -5.0, 0.01,
      json::parse(R"([{"type": "pivot_friction", "on": "PT", "coulomb": 20, "viscous": 2, "full_rate": 4}])"));
  const JointTorqueTerm& term = loaded.model.joints[0].torque_terms.at(0);
  const double tc = 20 * inch_pound, c = 2 * inch_pound / degree, v = 4 * degree;
  const auto torque = [&term](double rate) { return term.torque(term.parameters, {0.1, rate, 0.0, 5.0}); };
  EXPECT_EQ(torque(0.0), 0.0);
  EXPECT_NEAR(torque(0.5 * v), c * 0.5 * v + 0.75 * tc, 1e-12);
  EXPECT_NEAR(torque(-0.5 * v), -(c * 0.5 * v + 0.75 * tc), 1e-12);
  EXPECT_NEAR(torque(3.0), c * 3.0 + tc, 1e-12);
  EXPECT_NEAR(torque(-3.0), -(c * 3.0 + tc), 1e-12);
  // Opposes the swing whatever the angle or spring torque.
  EXPECT_EQ(term.torque(term.parameters, {-0.4, 1.0, 0.0, -7.0}), torque(1.0));
}

} // namespace
} // namespace cvs
