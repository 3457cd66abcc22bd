// The solver's budgets in a case: read in the case's units (min_step) or as plain counts and wall
// seconds, their defaults kept when absent, and bad values refused with the file and JSON path.
#include "core/simulate.hpp"
#include "tests/pipeline/case/case_loader_test_support.hpp"

namespace cvs::case_test {
namespace solver_reader_test {

class SolverBudgets : public CaseLoaderTest {
 protected:
  // The pendulum case with this solver object.
  fs::path with_solver(const char* solver) {
    json text = json::parse(pendulum_case);
    text["solver"] = json::parse(solver);
    return write("case.json", text);
  }
};

TEST_F(SolverBudgets, AreReadWithTheirUnitsAndDefaults) {
  const LoadedCase plain = load_case(with_solver(R"({"end_time": 0.1})"));
  EXPECT_EQ(plain.model.solver.max_steps, 500000);
  EXPECT_EQ(plain.model.solver.max_wall_seconds, 0.0);
  EXPECT_EQ(plain.model.solver.min_step, 0.0);
  const LoadedCase set = load_case(with_solver(R"({"end_time": 0.1, "max_steps": 2000, "max_wall_seconds": 30, "min_step": 1e-9})"));
  EXPECT_EQ(set.model.solver.max_steps, 2000);
  EXPECT_EQ(set.model.solver.max_wall_seconds, 30.0);
  EXPECT_EQ(set.model.solver.min_step, 1e-9); // s, the case's time unit
}

TEST_F(SolverBudgets, BadValuesNameTheirPath) {
  EXPECT_EQ(error_of(with_solver(R"({"end_time": 0.1, "max_steps": 12.5})")),
            file_prefix() + "/solver/max_steps: expected a whole number of steps, 0 for no limit");
  EXPECT_EQ(error_of(with_solver(R"({"end_time": 0.1, "max_wall_seconds": -1})")),
            file_prefix() + "/solver/max_wall_seconds: expected a number of wall-clock seconds, 0 for no limit");
  EXPECT_NE(error_of(with_solver(R"({"end_time": 0.1, "min_step": -1e-9})")).find("/solver/min_step"), std::string::npos);
}

TEST_F(SolverBudgets, ACaseGivenTooFewStepsStopsWithTheBudgetsMessage) {
  const LoadedCase loaded = load_case(with_solver(R"({"end_time": 0.5, "max_step": 0.001, "max_steps": 5, "output_interval": 0.001})"));
  const Results results = simulate(loaded.model);
  EXPECT_NE(results.solver.stopped_early.find("the run exceeded its step budget: 5 accepted steps (solver.max_steps)"),
            std::string::npos)
      << results.solver.stopped_early;
  EXPECT_LT(results.time.back(), 0.5);
}

// A chain of `segments` segments of 10 lb on ball joints (flexure 5 in-lb/deg, torsion 2 in-lb/deg,
// a little viscous damping), each joint spinning, hung along z under gravity along x: the model
// that ground on for minutes without a word at 60 segments and more (issue 18).
json ball_chain(int segments) {
  json text = json::parse(R"({"name": "ball_chain", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "gravity": [386.088, 0, 0], "segments": [], "joints": [], "initial_state": {"joints": {}},
    "solver": {"method": "bdf", "relative_tolerance": 1e-6, "absolute_tolerance": 1e-8, "end_time": 0.002, "output_interval": 0.0001},
    "outputs": [{"name": "energy", "kind": "energy", "unit": "J"}]})");
  for (int i = 0; i < segments; ++i) {
    const std::string name = "S" + std::to_string(i), joint = "J" + std::to_string(i);
    text["segments"].push_back({{"name", name}, {"weight", 10}, {"inertia", {0.5, 0.5, 0.2}}});
    text["joints"].push_back({{"name", joint}, {"type", "ball"}, {"parent", i == 0 ? std::string("reference") : "S" + std::to_string(i - 1)},
                              {"child", name}, {"location_in_parent", {0, 0, i == 0 ? 0 : 3}}, {"location_in_child", {0, 0, -3}},
                              {"flexure", {{"linear", 5}}}, {"torsion", {{"linear", 2}}}, {"damping", {{"viscous", 0.01}}}});
    text["initial_state"]["joints"][joint] = {{"rotation_ypr", {0, 0, 0}}, {"angular_velocity", {0.0, i % 2 ? -20.0 : 20.0, 5.0}}};
  }
  return text;
}

// It stalled because the articulated-body algorithm amplified its rounding along the chain
// (core/forward_dynamics: the inertia pass now in congruence form); the 64-segment chain now
// takes about 15 steps for its 2 ms.
TEST_F(SolverBudgets, TheSixtyFourSegmentBallChainThatStalledRunsItsTwoMilliseconds) {
  const LoadedCase loaded = load_case(write("chain.json", ball_chain(64)));
  const Results results = simulate(loaded.model);
  EXPECT_TRUE(results.solver.stopped_early.empty()) << results.solver.stopped_early;
  EXPECT_NEAR(results.time.back(), 0.002, 1e-12);
  EXPECT_LT(results.solver.steps, 100);
}

// The issue's test: a 128-segment ball chain runs 50 ms at the default tolerances (relative 1e-8,
// absolute 1e-10) with its energy balance held.
TEST_F(SolverBudgets, AHundredAndTwentyEightSegmentBallChainRunsFiftyMillisecondsAtDefaultTolerancesHoldingItsEnergy) {
  json text = ball_chain(128);
  text["solver"] = {{"end_time", 0.05}, {"output_interval", 0.001}};
  const LoadedCase loaded = load_case(write("chain.json", text));
  const Results results = simulate(loaded.model);
  EXPECT_TRUE(results.solver.stopped_early.empty()) << results.solver.stopped_early;
  EXPECT_NEAR(results.time.back(), 0.05, 1e-12);
  const double imbalance = results.find_scalar("energy.largest_imbalance")->value;
  const double scale = results.find_scalar("energy.balance_scale")->value;
  EXPECT_GT(scale, 1000.0); // J: the chain falls some 40 cm under its 1300 lb
  EXPECT_LT(imbalance, 1e-6 * scale);
}

// A case made to stall: a pin held by a spring of 1e8 in-lb/deg, integrated by Adams (explicit in
// effect), so every step is bound by the spring's 14 kHz: its pace gives it away after two blocks
// of steps, naming the joint.
TEST_F(SolverBudgets, AStiffPinUnderAdamsStopsAtItsPaceNamingItsJoint) {
  json text = json::parse(R"({"name": "stiff_pin", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
    "segments": [{"name": "S0", "weight": 10, "inertia": [0.5, 0.5, 0.2]}],
    "joints": [{"name": "J0", "type": "pin", "parent": "reference", "child": "S0", "location_in_parent": [0, 0, 0],
                "location_in_child": [0, 0, -3], "flexure": {"linear": 1e8}}],
    "initial_state": {"joints": {"J0": {"angle": 1, "rate": 0}}},
    "solver": {"method": "adams", "relative_tolerance": 1e-6, "absolute_tolerance": 1e-8, "end_time": 100, "output_interval": 0.01}})");
  const LoadedCase loaded = load_case(write("stiff.json", text));
  const Results results = simulate(loaded.model);
  const std::string& stop = results.solver.stopped_early;
  EXPECT_NE(stop.find("at its pace the run would need about"), std::string::npos) << stop;
  EXPECT_NE(stop.find("beyond its step budget of 500000 (solver.max_steps) with 2000 steps taken"), std::string::npos) << stop;
  EXPECT_NE(stop.find("of joint J0"), std::string::npos) << stop;
  EXPECT_EQ(results.solver.steps, 2000);
  EXPECT_LT(results.time.back(), 1.0);
}

} // namespace solver_reader_test
} // namespace cvs::case_test

namespace cvs::case_test {
namespace solver_reader_test {

TEST_F(SolverBudgets, TheLinearSolverIsDenseUnlessTheCaseAsksForKrylov) {
  EXPECT_EQ(load_case(with_solver(R"({"end_time": 0.1})")).model.solver.linear_solver, LinearSolver::dense);
  EXPECT_EQ(load_case(with_solver(R"({"end_time": 0.1, "linear_solver": "krylov"})")).model.solver.linear_solver, LinearSolver::krylov);
  EXPECT_NE(error_of(with_solver(R"({"end_time": 0.1, "linear_solver": "gmres"})")).find("/solver/linear_solver"), std::string::npos);
  EXPECT_EQ(error_of(with_solver(R"({"end_time": 0.1, "method": "adams", "linear_solver": "krylov"})")),
            file_prefix() + "/solver/linear_solver: a linear solver is BDF's: Adams iterates without one");
}

} // namespace solver_reader_test
} // namespace cvs::case_test
