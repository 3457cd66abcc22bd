// The physics gates (pipeline/run/physics_gates) on results made to trip them, against the gates'
// definitions: a sample that is not a number, an acceleration beyond 1000 g in any of its units,
// a contact deflected past its force function's last point, a HIC36 above 10,000 (a square pulse
// of a g for T s has HIC = T a^2.5 when T <= 36 ms), an energy balance open by more than 1 % and
// a quaternion 1 % off unit length; and end to end, committed cases driven to trip them: marked in
// their results files, their report pages and `cvs validate --check`.
#include "pipeline/run/physics_gates.hpp"

#include "pipeline/run/results_file.hpp"
#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

namespace cvs {
namespace {

// 0.1 s at 10 kHz with one channel of `unit`, zero but for `value` over [start, start + width).
Results results_with(const std::string& name, const std::string& unit, double value, double start, double width) {
  Results results;
  Channel channel{name, unit, "", "", {}};
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 1e-4;
    results.time.push_back(t);
    channel.values.push_back(t >= start - 1e-12 && t < start + width - 1e-12 ? value : 0.0);
  }
  results.channels.push_back(channel);
  return results;
}

TEST(PhysicsGates, AnOrdinaryRunTripsNone) {
  EXPECT_TRUE(physics_gates(Model{}, results_with("head.accel.r", "g", 80.0, 0.02, 0.01), {"head.accel.r"}).empty());
}

TEST(PhysicsGates, ANonFiniteSampleTripsWithItsChannelAndTime) {
  Results results = results_with("belt.force", "N", 100.0, 0.0, 0.1);
  results.channels[0].values[300] = std::numeric_limits<double>::quiet_NaN();
  const auto gates = physics_gates(Model{}, results, {});
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].name, "non_finite_output");
  EXPECT_NE(gates[0].message.find("belt.force is nan at 0.0300 s"), std::string::npos) << gates[0].message;
}

TEST(PhysicsGates, AccelerationBeyondThousandGTripsInAnyOfItsUnits) {
  // 1001 g and 999 g in m/s^2 and in in/s^2.
  const double g = 9.80665, inch = 0.0254;
  EXPECT_EQ(physics_gates(Model{}, results_with("a", "m/s^2", 1001.0 * g, 0.05, 1e-4), {}).size(), 1u);
  EXPECT_TRUE(physics_gates(Model{}, results_with("a", "m/s^2", 999.0 * g, 0.05, 1e-4), {}).empty());
  const auto gates = physics_gates(Model{}, results_with("a", "in/s^2", -1001.0 * g / inch, 0.05, 1e-4), {});
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].name, "acceleration_above_1000_g");
  EXPECT_NE(gates[0].message.find("reaches 1001 g at 0.0500 s"), std::string::npos) << gates[0].message;
  // Not an acceleration: a force of 5000 N trips nothing.
  EXPECT_TRUE(physics_gates(Model{}, results_with("f", "N", 5000.0, 0.05, 0.01), {}).empty());
}

TEST(PhysicsGates, AContactDeflectedPastItsFunctionsLastPointTrips) {
  // A table to 2 in (0.0508 m); the run's largest deflection 2.5 in trips, 1.9 in does not.
  Model model;
  Contact contact;
  contact.name = "knee_bolster";
  contact.force_deflection = table_function({0.0, 0.0508}, {0.0, 4000.0});
  model.contacts.push_back(contact);
  Results results = results_with("f", "N", 0.0, 0.0, 0.0);
  results.scalars.push_back({"knee_bolster.largest_deflection", 1.9 * 0.0254, "m", ""});
  EXPECT_TRUE(physics_gates(model, results, {}).empty());
  results.scalars.back().value = 2.5 * 0.0254;
  const auto gates = physics_gates(model, results, {});
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].name, "deflection_beyond_function");
  EXPECT_NE(gates[0].message.find("contact knee_bolster deflected 2.5 in, beyond its force-deflection function's last point at 2 in"),
            std::string::npos)
      << gates[0].message;
  // A constant function covers every deflection.
  model.contacts[0].force_deflection = constant_function(100.0);
  EXPECT_TRUE(physics_gates(model, results, {}).empty());
}

TEST(PhysicsGates, HicAboveTenThousandTripsOnARatedChannelOnlyClosedForm) {
  // 36 ms at 150 g: HIC36 = 0.036 x 150^2.5 = 9920 (passes); at 160 g: 11651 (trips).
  ASSERT_LT(0.036 * std::pow(150.0, 2.5), gate_hic_limit);
  ASSERT_GT(0.036 * std::pow(160.0, 2.5), gate_hic_limit);
  EXPECT_TRUE(physics_gates(Model{}, results_with("head.accel.r", "g", 150.0, 0.02, 0.036), {"head.accel.r"}).empty());
  const auto gates = physics_gates(Model{}, results_with("head.accel.r", "g", 160.0, 0.02, 0.036), {"head.accel.r"});
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].name, "hic_above_10000");
  // The closed form within half a percent (the pulse's edges fall between samples).
  const std::size_t at = gates[0].message.find("HIC36 ");
  ASSERT_NE(at, std::string::npos) << gates[0].message;
  EXPECT_NEAR(std::stod(gates[0].message.substr(at + 6)), 0.036 * std::pow(160.0, 2.5), 0.005 * 0.036 * std::pow(160.0, 2.5));
  EXPECT_TRUE(physics_gates(Model{}, results_with("head.accel.r", "g", 160.0, 0.02, 0.036), {}).empty()) << "not rated for injury";
}

TEST(PhysicsGates, AnEnergyBalanceOpenByMoreThanOnePercentOfTheEnergyAtPlayTrips) {
  Results results = results_with("f", "N", 0.0, 0.0, 0.0);
  results.scalars.push_back({"energy.largest_imbalance", 9.9, "J", "at 0.0500 s"});
  results.scalars.push_back({"energy.balance_scale", 1000.0, "J", ""});
  EXPECT_TRUE(physics_gates(Model{}, results, {}).empty());
  results.scalars[0].value = 10.1;
  const auto gates = physics_gates(Model{}, results, {});
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].name, "energy_imbalance_above_1_percent");
  EXPECT_NE(gates[0].message.find("10.1 J more or less than the vehicle's work, 1.01 % of the 1000 J at play (at 0.0500 s)"),
            std::string::npos)
      << gates[0].message;
}

TEST(PhysicsGates, AQuaternionOnePercentOffUnitLengthTrips) {
  Results results = results_with("f", "N", 0.0, 0.0, 0.0);
  results.scalars.push_back({"joints.largest_quaternion_drift", 0.0099, "", ""});
  EXPECT_TRUE(physics_gates(Model{}, results, {}).empty());
  results.scalars[0].value = 0.0101;
  const auto gates = physics_gates(Model{}, results, {});
  ASSERT_EQ(gates.size(), 1u);
  EXPECT_EQ(gates[0].name, "quaternion_drift_above_1_percent");
  EXPECT_NE(gates[0].message.find("left unit length by 1.01 %"), std::string::npos) << gates[0].message;
}

class PhysicsGatesOfACase : public test::ScratchDirectoryTest {};

TEST_F(PhysicsGatesOfACase, CommittedVerificationCasesIntegratedTooLooselyTripTheEnergyAndQuaternionGates) {
  // The compound pendulum closes its balance to 1e-9 of its energy at its tolerance 1e-10; at 1e-2
  // it opens by about 3 %. The free chain's quaternions stay within 1e-10 of unit length at its
  // own tolerance; at 0.5 they drift by about 2 %.
  const std::filesystem::path source = CVS_SOURCE_DIR;
  std::filesystem::create_directories(directory_ / "cases" / "verification");
  std::filesystem::create_directory_symlink(source / "measured", directory_ / "measured");
  for (const auto& [name, tolerance] : {std::pair<std::string, double>{"compound_pendulum", 1e-2}, {"free_chain_energy", 0.5}}) {
    nlohmann::json text;
    std::ifstream(source / "cases" / "verification" / (name + ".json")) >> text;
    text["solver"]["relative_tolerance"] = tolerance;
    text["solver"]["absolute_tolerance"] = tolerance;
    std::ofstream(directory_ / "cases" / "verification" / (name + ".json")) << text.dump(1);
  }
  const test::CommandOutcome outcome = test::run_cvs("validate --cases '" + (directory_ / "cases").string() + "' --out '" +
                                                     (directory_ / "out").string() + "' --history '" +
                                                     (directory_ / "history.tsv").string() + "' --check");
  EXPECT_EQ(outcome.exit_code, 3) << outcome.output;
  EXPECT_NE(outcome.output.find("not trusted: compound_pendulum: physics gate energy_imbalance_above_1_percent: "),
            std::string::npos)
      << outcome.output;
  EXPECT_NE(outcome.output.find("not trusted: free_chain_energy: physics gate quaternion_drift_above_1_percent: "),
            std::string::npos)
      << outcome.output;
  std::ifstream page(directory_ / "out" / "report" / "cases" / "compound_pendulum.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<code>energy_imbalance_above_1_percent</code>"), std::string::npos);
}

TEST_F(PhysicsGatesOfACase, AFreeFallDummyUnder2000GIsMarkedInItsResultsReportAndCheck) {
  // The committed free-fall case, gravity raised to 2000 g: its head accelerometer reads 2000 g.
  const std::filesystem::path source = CVS_SOURCE_DIR;
  nlohmann::json text;
  std::ifstream(source / "cases/dummy/part572_free_fall.json") >> text;
  text["gravity"] = {0.0, 0.0, 2000.0 * 386.0886};
  text["solver"]["end_time"] = 0.01;
  std::filesystem::create_directories(directory_ / "cases" / "dummy");
  std::filesystem::create_directory_symlink(source / "cases" / "models", directory_ / "cases" / "models");
  std::ofstream(directory_ / "cases" / "dummy" / "heavy_fall.json") << text.dump(1);
  const test::CommandOutcome outcome = test::run_cvs("validate --cases '" + (directory_ / "cases").string() + "' --out '" +
                                                     (directory_ / "out").string() + "' --history '" +
                                                     (directory_ / "history.tsv").string() + "' --check");
  EXPECT_EQ(outcome.exit_code, 3) << outcome.output;
  EXPECT_NE(outcome.output.find("GATED"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("not trusted: part572_free_fall: physics gate acceleration_above_1000_g: head.accel"),
            std::string::npos)
      << outcome.output;
  const Results results = read_results_file(directory_ / "out" / "results" / "dummy" / "heavy_fall.h5");
  bool marked = false;
  for (const std::string& message : results.messages) marked = marked || message.rfind("physics gate acceleration_above_1000_g: ", 0) == 0;
  EXPECT_TRUE(marked) << "the results file's /messages";
  std::ifstream page(directory_ / "out" / "report" / "cases" / "part572_free_fall.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("physics gate tripped"), std::string::npos);
  EXPECT_NE(html.find("<code>acceleration_above_1000_g</code>"), std::string::npos);
}

} // namespace
} // namespace cvs
