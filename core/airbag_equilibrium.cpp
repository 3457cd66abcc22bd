#include "core/airbag_equilibrium.hpp"

#include "core/contact_forces.hpp"
#include "core/dense_kinsol.hpp"
#include "core/plane_geometry.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cvs {

namespace {

// A segment's ellipsoid in the reference frame: centre r + D^T c, axes E D.
PlacedEllipsoid placed(const Ellipsoid& ellipsoid, const SegmentPose& pose) {
  return placed_ellipsoid(ellipsoid, pose.position, pose.attitude);
}

} // namespace

// The SUNDIALS objects of one solver, made once.
struct AirbagEquilibriumSolver::Kinsol : DenseKinsol {};

namespace {

// Unknowns, made of order one: travel / L and gauge pressure / p_abs0.
struct Normalisation {
  double length = 1.0, pressure = 1.0;
};

Normalisation normalisation(const Airbag& bag) {
  return {bag.semi_axes.minCoeff(), bag.ambient_pressure + bag.initial_gauge_pressure};
}

struct ResidualContext {
  const AirbagEquilibriumSolver* solver = nullptr;
  Normalisation scale;
  AirbagEquilibrium* trial = nullptr; // the solver's workspace, sized once
};

int residual_function(N_Vector u, N_Vector f, void* user_data) {
  const auto* context = static_cast<const ResidualContext*>(user_data);
  const double* unknowns = N_VGetArrayPointer(u);
  double* residual = N_VGetArrayPointer(f);
  context->solver->evaluate(unknowns[0] * context->scale.length, unknowns[1] * context->scale.pressure, *context->trial,
                            residual);
  return std::isfinite(residual[0]) && std::isfinite(residual[1]) ? 0 : 1;
}

// KINSOL's name of a return flag (it allocates the text).
std::string flag_name(int flag) {
  char* name = KINGetReturnFlagName(flag);
  const std::string text = name ? name : "unknown flag";
  std::free(name);
  return text;
}

void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("KINSOL ") + call + " failed: " + flag_name(flag));
}

} // namespace

AirbagEquilibriumSolver::AirbagEquilibriumSolver(const Model& model, int airbag)
    : model_(model), airbag_(airbag), kinsol_(std::make_unique<Kinsol>()) {
  const Airbag& bag = model.airbags.at(airbag);
  equilibrium_.semi_axes = bag.semi_axes;
  equilibrium_.center = bag.center;
  equilibrium_.gauge_pressure = bag.initial_gauge_pressure;
  equilibrium_.contacts.resize(bag.contacts.size());
  equilibrium_.term_states.assign(bag.volume_terms.size(), 0.0);
  Kinsol& k = *kinsol_;
  check(SUNContext_Create(nullptr, &k.context), "SUNContext_Create");
  k.unknowns = N_VNew_Serial(2, k.context);
  k.scale = N_VNew_Serial(2, k.context);
  N_VConst(1.0, k.scale);
  k.memory = KINCreate(k.context);
  if (!k.memory) throw std::runtime_error("KINSOL KINCreate failed");
  check(KINInit(k.memory, residual_function, k.unknowns), "KINInit");
  k.matrix = SUNDenseMatrix(2, 2, k.context);
  k.linear_solver = SUNLinSol_Dense(k.unknowns, k.matrix, k.context);
  check(KINSetLinearSolver(k.memory, k.linear_solver, k.matrix), "KINSetLinearSolver");
  check(KINSetFuncNormTol(k.memory, airbag_residual_tolerance), "KINSetFuncNormTol");
  check(KINSetScaledStepTol(k.memory, 1e-14), "KINSetScaledStepTol");
  check(KINSetNumMaxIters(k.memory, 200), "KINSetNumMaxIters");
  // A fresh Jacobian at every iteration: two unknowns, a cheap difference quotient.
  check(KINSetMaxSetupCalls(k.memory, 1), "KINSetMaxSetupCalls");
}

AirbagEquilibriumSolver::~AirbagEquilibriumSolver() = default;

void AirbagEquilibriumSolver::evaluate(double travel, double gauge_pressure, AirbagEquilibrium& trial,
                                       double residual[2]) const {
  const Airbag& bag = model_.airbags[airbag_];
  trial.travel = travel;
  trial.gauge_pressure = gauge_pressure;
  trial.center = bag.center + travel * bag.travel_direction;
  trial.term_states = equilibrium_.term_states;
  // The fabric effects' extra volume grows the ellipsoid by s = (V / V_nominal)^(1/3) (ATB's
  // inflation scaling).
  const double nominal = ellipsoid_volume(bag.semi_axes);
  trial.free_volume = nominal;
  for (std::size_t t = 0; t < bag.volume_terms.size(); ++t) {
    const AirbagVolumeTerm& term = bag.volume_terms[t];
    trial.free_volume += term.volume(term.parameters, gauge_pressure - bag.initial_gauge_pressure, trial.term_states[t]);
  }
  trial.semi_axes = bag.semi_axes * std::cbrt(std::max(trial.free_volume, 1e-6 * nominal) / nominal);
  const PlacedEllipsoid placed_bag{trial.center, bag.orientation, trial.semi_axes};
  trial.contacts.resize(bag.contacts.size());
  trial.friction_forces.assign(bag.contacts.size(), Vec3::Zero());
  trial.penetration_volume = 0.0;
  // The bag's velocity along its line since the previous equilibrium.
  const Vec3 bag_velocity =
      interval_ > 0.0 ? Vec3((travel - equilibrium_.travel) / interval_ * bag.travel_direction) : Vec3::Zero();
  Vec3 force = bag.mass * model_.gravity;
  for (std::size_t c = 0; c < bag.contacts.size(); ++c) {
    const AirbagContact& contact = bag.contacts[c];
    BagPenetration& penetration = trial.contacts[c];
    if (contact.target == AirbagContact::Target::plane) {
      const Plane& plane = model_.planes[contact.plane];
      const PlaneGeometry geometry = plane_from_points(plane.corner_1, plane.corner_2, plane.corner_3);
      penetration = plane_bag_penetration(placed_bag, geometry.origin, geometry.normal, bag.lens);
    } else if (contact.target == AirbagContact::Target::panel) {
      penetration = ellipsoid_bag_penetration(placed_bag, placed_panel(contact), bag.lens);
    } else {
      const Ellipsoid& ellipsoid = model_.segments[contact.segment].ellipsoids[contact.ellipsoid];
      penetration = ellipsoid_bag_penetration(placed_bag, placed(ellipsoid, poses_[contact.segment]), bag.lens);
    }
    if (!penetration.in_contact()) continue;
    trial.penetration_volume += penetration.volume;
    // The gauge pressure on the contact area pushes the bag away from the body.
    const double area = contact.area_factor * penetration.area;
    force -= gauge_pressure * area * penetration.direction;
    // Friction against the slip of the bag on the body (planes and panels do not move).
    if (bag.friction > 0.0 && interval_ > 0.0) {
      Vec3 body_velocity = Vec3::Zero();
      if (contact.target == AirbagContact::Target::ellipsoid)
        body_velocity = (poses_[contact.segment].position - previous_poses_[contact.segment].position) / interval_;
      Vec3 slip = bag_velocity - body_velocity;
      slip -= slip.dot(penetration.direction) * penetration.direction;
      const Vec3 on_bag = bag.friction * gauge_pressure * area *
                          friction_direction_factor(slip, airbag_friction_ramp_speed);
      force += on_bag;
      trial.friction_forces[c] = -on_bag;
    }
  }
  trial.compressing_volume = gas_compressing_volume(bag, trial.penetration_volume, trial.free_volume);
  const Normalisation scale = normalisation(bag);
  residual[0] = force.dot(bag.travel_direction) / (scale.pressure * scale.length * scale.length);
  if (starting_) {
    residual[1] = (gauge_pressure - bag.initial_gauge_pressure) / scale.pressure;
  } else {
    const double absolute = gauge_pressure + bag.ambient_pressure;
    residual[1] = (absolute * std::pow(std::max(trial.gas_volume(), 0.0), bag.polytropic_exponent) - gas_constant_) /
                  gas_constant_;
  }
}

const AirbagEquilibrium& AirbagEquilibriumSolver::start(const std::vector<SegmentPose>& poses) {
  const Airbag& bag = model_.airbags[airbag_];
  poses_ = poses;
  previous_poses_ = poses;
  interval_ = 0.0;
  starting_ = true;
  // Newton needs a contact to start from: move the bag along its weight until it touches.
  const double step = 1e-3 * bag.semi_axes.minCoeff();
  const double sense = bag.travel_direction.dot(model_.gravity) >= 0.0 ? 1.0 : -1.0;
  double residual[2];
  double travel = 0.0;
  for (int k = 0; k < 10000; ++k) {
    evaluate(travel, bag.initial_gauge_pressure, trial_, residual);
    bool touching = false;
    for (const auto& contact : trial_.contacts) touching = touching || contact.in_contact();
    if (touching) break;
    travel += sense * step;
  }
  travel += sense * step;
  equilibrium_.travel = travel;
  equilibrium_.gauge_pressure = bag.initial_gauge_pressure;
  solve();
  const double absolute = equilibrium_.gauge_pressure + bag.ambient_pressure;
  gas_constant_ = absolute * std::pow(equilibrium_.gas_volume(), bag.polytropic_exponent);
  starting_ = false;
  return equilibrium_;
}

const AirbagEquilibrium& AirbagEquilibriumSolver::advance(const std::vector<SegmentPose>& poses, double interval) {
  const Airbag& bag = model_.airbags[airbag_];
  for (std::size_t t = 0; t < bag.volume_terms.size(); ++t) {
    const AirbagVolumeTerm& term = bag.volume_terms[t];
    if (term.advance)
      equilibrium_.term_states[t] =
          term.advance(term.parameters, equilibrium_.gauge_pressure - bag.initial_gauge_pressure,
                       equilibrium_.term_states[t], interval);
  }
  previous_poses_ = poses_;
  poses_ = poses;
  interval_ = interval;
  solve();
  return equilibrium_;
}

void AirbagEquilibriumSolver::solve() {
  const Airbag& bag = model_.airbags[airbag_];
  const Normalisation scale = normalisation(bag);
  ResidualContext context{this, scale, &trial_};
  Kinsol& k = *kinsol_;
  double* unknowns = N_VGetArrayPointer(k.unknowns);
  unknowns[0] = equilibrium_.travel / scale.length;
  unknowns[1] = equilibrium_.gauge_pressure / scale.pressure;
  check(KINSetUserData(k.memory, &context), "KINSetUserData");
  const int flag = KINSol(k.memory, k.unknowns, KIN_LINESEARCH, k.scale, k.scale);
  if (flag < 0)
    throw std::runtime_error("air bag " + bag.name + ": KINSOL found no equilibrium (" + flag_name(flag) + ")");
  long iterations = 0;
  KINGetNumNonlinSolvIters(k.memory, &iterations);
  // The state at the solution (evaluate keeps the fabric effects' states).
  double residual[2];
  evaluate(unknowns[0] * scale.length, unknowns[1] * scale.pressure, trial_, residual);
  equilibrium_ = trial_;
  equilibrium_.iterations = iterations;
}

} // namespace cvs
