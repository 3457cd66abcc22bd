// The static equilibrium of a closed air bag among bodies held in place (report Section 4.3):
// the bag's translation along its travel line and its gauge pressure such that the pressure's
// forces on the contact areas balance its weight, and the gas obeys p_abs (V_free - V_pen)^n =
// constant. Solved by KINSOL's Newton iteration with a line search (SUNDIALS).
#pragma once

#include "core/airbag_penetration.hpp"
#include "core/model.hpp"

#include <memory>
#include <vector>

namespace cvs {

// Where a segment is: CG position and attitude (rows: segment axes in reference axes).
struct SegmentPose {
  Vec3 position = Vec3::Zero();
  Mat3 attitude = Mat3::Identity();
};

// KINSOL's stopping tolerance on the max norm of the normalised residuals.
inline constexpr double airbag_residual_tolerance = 1e-12;

struct AirbagEquilibrium {
  double travel = 0.0;             // m, of the centre along the travel line from its start
  Vec3 center = Vec3::Zero();      // m, reference axes
  Vec3 semi_axes = Vec3::Zero();   // m, grown with the fabric effects' volume
  double gauge_pressure = 0.0;     // Pa
  double free_volume = 0.0;        // m^3, of the bag ellipsoid
  double penetration_volume = 0.0; // m^3, the bodies' volume inside it
  double compressing_volume = 0.0; // m^3, of penetration_volume (all of it unless a liner effect)
  double gas_volume() const { return free_volume - compressing_volume; }
  std::vector<BagPenetration> contacts; // one per Airbag::contacts
  std::vector<Vec3> friction_forces;    // N, on each body, reference axes (the bag takes the opposite)
  std::vector<double> term_states;      // one per Airbag::volume_terms
  long iterations = 0;                  // KINSOL's nonlinear iterations
};

// Solves one bag's equilibria in sequence; each solve starts from the previous one.
class AirbagEquilibriumSolver {
 public:
  AirbagEquilibriumSolver(const Model& model, int airbag);
  ~AirbagEquilibriumSolver();
  AirbagEquilibriumSolver(const AirbagEquilibriumSolver&) = delete;
  AirbagEquilibriumSolver& operator=(const AirbagEquilibriumSolver&) = delete;

  // At the start: the pressure is the initial gauge pressure; finds the travel and fixes the
  // gas constant. Throws std::runtime_error when KINSOL fails.
  const AirbagEquilibrium& start(const std::vector<SegmentPose>& poses);
  // `interval` s after the previous equilibrium: advances the fabric effects' states at the
  // previous pressure, then finds the travel and the pressure.
  const AirbagEquilibrium& advance(const std::vector<SegmentPose>& poses, double interval);
  const AirbagEquilibrium& current() const { return equilibrium_; }

  // The state at `travel` (m) and `gauge_pressure` (Pa), into `trial`, and the residuals KINSOL
  // drives to zero: the force on the bag along its travel line over p_abs0 L^2 (L its smallest
  // semi-axis), and the gas law's relative error (or, while starting, the pressure's).
  void evaluate(double travel, double gauge_pressure, AirbagEquilibrium& trial, double residual[2]) const;

 private:
  struct Kinsol;
  void solve();
  const Model& model_;
  int airbag_ = 0;
  double gas_constant_ = 0.0; // Pa m^(3n)
  AirbagEquilibrium equilibrium_;
  std::unique_ptr<Kinsol> kinsol_;
  bool starting_ = true;
  double interval_ = 0.0;              // s since the previous equilibrium (0: none, no slip)
  std::vector<SegmentPose> poses_, previous_poses_;
  mutable AirbagEquilibrium trial_;
};

} // namespace cvs
