#include "core/joint_block_preconditioner.hpp"

#include "core/forward_dynamics.hpp"
#include "core/simulate.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

// Generalized joint torques of every joint, laid out as the velocities.
void gather_torques(const State& state, Eigen::VectorXd& torques) {
  for (std::size_t j = 0; j < state.joints.size(); ++j)
    torques.segment(state.layout[j].velocity_offset, state.layout[j].velocity_count) =
        state.joints[j].generalized_force.head(state.layout[j].velocity_count);
}

} // namespace

JointBlockPreconditioner::JointBlockPreconditioner(const Model& model, const State& state)
    : position_size_(state.position_size), velocity_size_(state.velocity_size) {
  blocks_.resize(model.joints.size());
  for (std::size_t j = 0; j < blocks_.size(); ++j) {
    JointBlock& block = blocks_[j];
    block.position_offset = state.layout[j].position_offset;
    block.position_count = state.layout[j].position_count;
    block.velocity_offset = state.layout[j].velocity_offset;
    block.velocity_count = state.layout[j].velocity_count;
    const int size = block.position_count + block.velocity_count;
    block.jacobian = Block::Zero(size, size);
    block.factor = Eigen::PartialPivLU<Block>(size);
  }
  base_torques_ = Eigen::VectorXd::Zero(velocity_size_);
  base_rates_ = Eigen::VectorXd::Zero(position_size_);
  moved_ = Eigen::VectorXd::Zero(std::max(position_size_, velocity_size_));
}

void JointBlockPreconditioner::setup(const Model& model, State& state, double time, const double* y, double gamma) {
  load_state(state, time, y);
  forward_dynamics(model, state);
  gather_torques(state, base_torques_);
  base_rates_ = state.position_derivatives;
  for (JointBlock& block : blocks_) block.jacobian.setZero();
  // Column c of every block at once: coordinate c (then dof c) of every joint moved together.
  int widest_q = 0, widest_v = 0;
  for (const JointBlock& block : blocks_) {
    widest_q = std::max(widest_q, block.position_count);
    widest_v = std::max(widest_v, block.velocity_count);
  }
  for (int part = 0; part < 2; ++part) {
    const bool coordinates = part == 0;
    Eigen::VectorXd& moved = coordinates ? state.positions : state.velocities;
    const int widest = coordinates ? widest_q : widest_v;
    for (int c = 0; c < widest; ++c) {
      moved_.head(moved.size()) = moved;
      for (const JointBlock& block : blocks_) {
        const int count = coordinates ? block.position_count : block.velocity_count;
        if (c >= count) continue;
        double& value = moved[(coordinates ? block.position_offset : block.velocity_offset) + c];
        value += 1e-7 * std::max(1.0, std::abs(value));
      }
      forward_dynamics(model, state);
      for (std::size_t j = 0; j < blocks_.size(); ++j) {
        JointBlock& block = blocks_[j];
        const int count = coordinates ? block.position_count : block.velocity_count;
        if (c >= count) continue;
        const int at = (coordinates ? block.position_offset : block.velocity_offset) + c;
        const double step = moved[at] - moved_[at];
        const int column = (coordinates ? 0 : block.position_count) + c;
        block.jacobian.col(column).head(block.position_count) =
            (state.position_derivatives.segment(block.position_offset, block.position_count) -
             base_rates_.segment(block.position_offset, block.position_count)) / step;
        // The torque's change over the joint's articulated inertia, on its unlocked dofs.
        const JointWorkspace& work = state.joints[j];
        BlockVector change(block.velocity_count);
        for (int d = 0; d < block.velocity_count; ++d)
          change[d] = (work.generalized_force[d] - base_torques_[block.velocity_offset + d]) / step;
        for (int a = 0; a < work.active_count; ++a) {
          double acceleration = 0.0;
          for (int b = 0; b < work.active_count; ++b)
            acceleration += work.inverse_joint_inertia(a, b) * change[work.active_dofs[b]];
          block.jacobian(block.position_count + work.active_dofs[a], column) = acceleration;
        }
      }
      moved = moved_.head(moved.size());
    }
  }
  // The state is left where the last column moved it: every later use of it loads y first.
  refactor(gamma);
}

void JointBlockPreconditioner::refactor(double gamma) {
  for (JointBlock& block : blocks_) {
    const int size = block.position_count + block.velocity_count;
    const Block newton = Block::Identity(size, size) - gamma * block.jacobian;
    block.factor.compute(newton);
  }
}

void JointBlockPreconditioner::solve(const double* r, double* z) const {
  for (const JointBlock& block : blocks_) {
    BlockVector right(block.position_count + block.velocity_count);
    for (int i = 0; i < block.position_count; ++i) right[i] = r[block.position_offset + i];
    for (int i = 0; i < block.velocity_count; ++i) right[block.position_count + i] = r[position_size_ + block.velocity_offset + i];
    const BlockVector left = block.factor.solve(right);
    for (int i = 0; i < block.position_count; ++i) z[block.position_offset + i] = left[i];
    for (int i = 0; i < block.velocity_count; ++i) z[position_size_ + block.velocity_offset + i] = left[block.position_count + i];
  }
  z[position_size_ + velocity_size_] = r[position_size_ + velocity_size_];
}

} // namespace cvs
