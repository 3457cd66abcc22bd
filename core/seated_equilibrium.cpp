#include "core/seated_equilibrium.hpp"

#include "core/dense_kinsol.hpp"
#include "core/forward_dynamics.hpp"
#include "core/joint_events.hpp"
#include "core/rotation.hpp"
#include "core/state.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace cvs {

namespace {

// Angles count as this lever (m) against lengths, in the unknowns and the residuals.
constexpr double seating_lever = 0.1;

// One unknown of the balance: the root's x, z or pitch, or an unlocked joint axis's angle.
struct SeatingUnknown {
  enum class Kind { root_x, root_z, root_pitch, joint_angle };
  Kind kind = Kind::root_x;
  int joint = 0, dof = 0;
};

struct SeatingProblem {
  Model model;       // the case's, without belts: the one the unknowns move
  Model start;       // its initial state as the case gave it
  int root_joint = 0;
  std::vector<SeatingUnknown> unknowns;
  double gravity = standard_gravity;
};

void place(SeatingProblem& problem, const double* x) {
  Model& model = problem.model;
  model.initial_state = problem.start.initial_state;
  JointInitialState& root = model.initial_state[problem.root_joint];
  for (std::size_t i = 0; i < problem.unknowns.size(); ++i) {
    const SeatingUnknown& unknown = problem.unknowns[i];
    switch (unknown.kind) {
      case SeatingUnknown::Kind::root_x: root.position.x() += x[i] * seating_lever; break;
      case SeatingUnknown::Kind::root_z: root.position.z() += x[i] * seating_lever; break;
      // A turn about the reference y axis: x_local = D (R_y x_reference).
      case SeatingUnknown::Kind::root_pitch: root.relative_rotation = root.relative_rotation * ypr_matrix(0.0, x[i], 0.0); break;
      case SeatingUnknown::Kind::joint_angle: model.initial_state[unknown.joint].angles[unknown.dof] += x[i]; break;
    }
  }
}

// The state at rest in the placed posture, its dynamics done.
State state_at_rest(const SeatingProblem& problem) {
  State state = make_state(problem.model);
  state.velocities.setZero();
  forward_dynamics(problem.model, state);
  return state;
}

void seating_residuals(const SeatingProblem& problem, const State& state, double* residual) {
  const JointLayout& root = state.layout[problem.root_joint];
  const Mat3& attitude = state.segments[problem.model.joints[problem.root_joint].child].attitude;
  const Vec3 angular = attitude.transpose() * Vec3(state.accelerations.segment<3>(root.velocity_offset));
  const Vec3 linear = attitude.transpose() * Vec3(state.accelerations.segment<3>(root.velocity_offset + 3));
  for (std::size_t i = 0; i < problem.unknowns.size(); ++i) {
    const SeatingUnknown& unknown = problem.unknowns[i];
    double value = 0.0;
    switch (unknown.kind) {
      case SeatingUnknown::Kind::root_x: value = linear.x(); break;
      case SeatingUnknown::Kind::root_z: value = linear.z(); break;
      case SeatingUnknown::Kind::root_pitch: value = angular.y() * seating_lever; break;
      case SeatingUnknown::Kind::joint_angle:
        value = state.accelerations[state.layout[unknown.joint].velocity_offset + unknown.dof] * seating_lever;
        break;
    }
    residual[i] = value / problem.gravity;
  }
}

int seating_residual_function(N_Vector u, N_Vector f, void* user_data) {
  auto* problem = static_cast<SeatingProblem*>(user_data);
  place(*problem, N_VGetArrayPointer(u));
  const State state = state_at_rest(*problem);
  double* residual = N_VGetArrayPointer(f);
  seating_residuals(*problem, state, residual);
  for (std::size_t i = 0; i < problem->unknowns.size(); ++i)
    if (!std::isfinite(residual[i])) return 1;
  return 0;
}

void check_seating(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("seating equilibrium: KINSOL ") + call + " failed (flag " + std::to_string(flag) + ")");
}

std::string axis_name(const Joint& joint, int dof) {
  if (joint.type != JointType::euler) return joint.name;
  static const char* const names[] = {"precession", "nutation", "spin"};
  return joint.name + " " + names[dof];
}

} // namespace

SeatedEquilibrium settle_seated_occupant(Model& model) {
  const SeatingEquilibrium& seating = model.seating;
  SeatingProblem problem;
  problem.model = model;
  problem.model.harnesses.clear();
  problem.model.standard_belts.clear();
  problem.start = problem.model;
  problem.root_joint = model.joint_of_segment.at(seating.segment);
  if (model.joints[problem.root_joint].type != JointType::free)
    throw std::invalid_argument("seating equilibrium: segment " + model.segments[seating.segment].name + " is not on a free joint");
  problem.gravity = std::max(model.gravity.norm(), 1e-9);
  using Kind = SeatingUnknown::Kind;
  const Kind root_kinds[] = {Kind::root_x, Kind::root_z, Kind::root_pitch};
  for (int k = 0; k < 3; ++k)
    if (seating.move[k]) problem.unknowns.push_back({root_kinds[k], 0, 0});
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.type == JointType::pin && !joint.initially_locked[0]) problem.unknowns.push_back({Kind::joint_angle, j, 0});
    if (joint.type == JointType::euler)
      for (int d = 0; d < 3; ++d)
        if (!joint.initially_locked[d] && !joint.permanently_locked[d]) problem.unknowns.push_back({Kind::joint_angle, j, d});
  }
  const int n = static_cast<int>(problem.unknowns.size());
  SeatedEquilibrium result;
  if (n > 0) {
    DenseKinsol k;
    check_seating(SUNContext_Create(nullptr, &k.context), "SUNContext_Create");
    k.unknowns = N_VNew_Serial(n, k.context);
    k.scale = N_VNew_Serial(n, k.context);
    N_VConst(0.0, k.unknowns);
    N_VConst(1.0, k.scale);
    k.memory = KINCreate(k.context);
    if (!k.memory) throw std::runtime_error("seating equilibrium: KINSOL KINCreate failed");
    check_seating(KINInit(k.memory, seating_residual_function, k.unknowns), "KINInit");
    check_seating(KINSetUserData(k.memory, &problem), "KINSetUserData");
    k.matrix = SUNDenseMatrix(n, n, k.context);
    k.linear_solver = SUNLinSol_Dense(k.unknowns, k.matrix, k.context);
    check_seating(KINSetLinearSolver(k.memory, k.linear_solver, k.matrix), "KINSetLinearSolver");
    check_seating(KINSetFuncNormTol(k.memory, 1e-10), "KINSetFuncNormTol");
    check_seating(KINSetScaledStepTol(k.memory, 1e-14), "KINSetScaledStepTol");
    check_seating(KINSetNumMaxIters(k.memory, 200), "KINSetNumMaxIters");
    check_seating(KINSetMaxSetupCalls(k.memory, 1), "KINSetMaxSetupCalls");
    const int flag = KINSol(k.memory, k.unknowns, KIN_LINESEARCH, k.scale, k.scale);
    long iterations = 0;
    KINGetNumNonlinSolvIters(k.memory, &iterations);
    result.iterations = static_cast<int>(iterations);
    place(problem, N_VGetArrayPointer(k.unknowns));
    std::vector<double> residual(n);
    seating_residuals(problem, state_at_rest(problem), residual.data());
    for (double r : residual) result.residual = std::max(result.residual, std::abs(r));
    if (flag < 0) {
      char text[300];
      std::snprintf(text, sizeof text,
                    "seating equilibrium: no balance found (KINSOL flag %d after %ld iterations); the largest dof "
                    "acceleration left is %.3g g: check that the seat, back and toeboard reach the dummy",
                    flag, iterations, result.residual);
      throw std::runtime_error(text);
    }
    for (int i = 0; i < n; ++i)
      if (problem.unknowns[i].kind == Kind::root_pitch) result.root_pitch_change = N_VGetArrayPointer(k.unknowns)[i];
  }
  // The static torques of the locked axes, then their maximum torques.
  State state = state_at_rest(problem);
  compute_joint_reactions(problem.model, state);
  result.root_position = problem.model.initial_state[problem.root_joint].position;
  model.initial_state = problem.model.initial_state;
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    Joint& joint = model.joints[j];
    if (joint.type == JointType::free) continue;
    const int axes = joint.type == JointType::euler ? 3 : 1;
    for (int d = 0; d < axes; ++d) {
      if (!joint.initially_locked[d] || joint.permanently_locked[d]) continue;
      JointDamping& damping = joint.axes[d].damping;
      if (damping.locked_max_torque > 0.0 && !seating.all_locked_joints) continue;
      const double torque = locked_torque_measure(problem.model, state, j, d);
      damping.locked_max_torque = seating.locked_torque_factor * torque;
      result.locked_torques.push_back({axis_name(joint, d), torque, damping.locked_max_torque});
    }
  }
  // The figures of the start as the run will see it: a lock that its static torque overloads
  // breaks at t = 0 (unlock_overloaded_joints), and what that sets moving counts.
  problem.model.joints = model.joints;
  State start = make_state(problem.model);
  start.velocities.setZero();
  result.unlocked_at_start = unlock_overloaded_joints(problem.model, start);
  forward_dynamics(problem.model, start);
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    // An air bag's body is held by the vehicle until the bag is full: not the occupant's weight.
    const bool bag_body = std::any_of(model.airbags.begin(), model.airbags.end(),
                                      [&](const Airbag& bag) { return bag.body_segment == static_cast<int>(s); });
    if (!bag_body) result.weight += model.segments[s].mass * problem.gravity;
    const double acceleration = Vec3(start.segments[s].acceleration.tail<3>()).norm();
    if (acceleration > result.largest_acceleration) {
      result.largest_acceleration = acceleration;
      result.largest_acceleration_segment = model.segments[s].name;
    }
  }
  const Vec3 up = -model.gravity / problem.gravity;
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
    if (model.contacts[c].target == Contact::Target::plane) result.vertical_contact_force += start.contacts[c].force.dot(up);
  return result;
}

} // namespace cvs
