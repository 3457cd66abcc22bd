// A preconditioner for CVODE's Krylov solver (SPGMR) whose cost grows linearly with the segments:
// the Newton matrix I - gamma J kept only in each joint's own block, its coordinates and dofs
// [q_j; v_j]. There J holds dq_j'/dq_j and dq_j'/dv_j (the joint's kinematics), and
// D_j^-1 dtau_j/dq_j and D_j^-1 dtau_j/dv_j: the joint's springs, stops, viscous and Coulomb
// torques over D_j, the inertia its dofs see in the articulated-body algorithm with every other
// joint free (Featherstone 2008, ch. 7). The derivatives come from differences of the joint
// torques with one coordinate of every joint moved at once (each joint's torque and coordinate
// rates depend on its own coordinates alone): one evaluation of the forward dynamics at y and
// one per coordinate of the widest joint (at most 14 with a free joint) per setup, whatever the
// number of segments. Contacts, belts and bags are left to the Krylov iterations. The blocks
// live in workspaces sized once (no allocation in setup or solve).
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

#include <Eigen/LU>

#include <vector>

namespace cvs {

class JointBlockPreconditioner {
public:
  static constexpr int largest_block = 13; // a free joint: 7 coordinates, 6 dofs
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, largest_block, largest_block>;
  using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, largest_block, 1>;

  JointBlockPreconditioner(const Model& model, const State& state);

  // At the flat state y (core/simulate: q, v, dissipated energy) and time t: the blocks of
  // I - gamma J, factored.
  void setup(const Model& model, State& state, double time, const double* y, double gamma);
  // The same blocks of J, factored again for a new gamma.
  void refactor(double gamma);
  // z = P^-1 r, block by block; the dissipated energy's row is the identity.
  void solve(const double* r, double* z) const;

private:
  struct JointBlock {
    int position_offset = 0, position_count = 0, velocity_offset = 0, velocity_count = 0;
    Block jacobian;                    // J's block, rows and columns [q_j; v_j]
    Eigen::PartialPivLU<Block> factor; // of I - gamma J
  };
  std::vector<JointBlock> blocks_;
  int position_size_ = 0, velocity_size_ = 0;
  Eigen::VectorXd base_torques_, base_rates_, moved_;
};

} // namespace cvs
