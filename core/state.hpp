// The mutable workspace of a simulation (the Data of Pinocchio/MuJoCo): generalized coordinates,
// lock states, and every intermediate the algorithms fill. Sized once by make_state; the
// algorithms that run inside the integrator's right-hand side never allocate.
#pragma once

#include "core/force_deflection_history.hpp"
#include "core/airbag_penetration.hpp"
#include "core/model.hpp"
#include "core/plane_geometry.hpp"
#include "core/spatial.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <vector>

namespace cvs {

// Where a joint's coordinates sit in q (positions) and v (velocities).
// Free: q = [CG position (3), quaternion w,x,y,z (4)], v = [angular, CG linear] in segment axes.
// Ball: q = quaternion of the child joint frame against the parent's, v = relative angular
// velocity in child joint axes. Pin: angle and rate about the joint y axis. Euler: precession,
// nutation, spin and their rates.
struct JointLayout {
  int position_offset = 0, position_count = 0; // in q
  int velocity_offset = 0, velocity_count = 0; // in v
};

int position_count_of(JointType type);
int velocity_count_of(JointType type);

using MotionSubspace = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

struct JointWorkspace {
  // Kinematics.
  Mat3 relative_rotation = Mat3::Identity(); // x_child_joint = R x_parent_joint
  SpatialTransform parent_to_child;           // parent segment frame to child segment frame
  Eigen::Matrix<double, 6, 6> full_subspace = Eigen::Matrix<double, 6, 6>::Zero(); // all dofs
  Vec6 subspace_derivative_product = Vec6::Zero(); // c_J = dS/dt * qdot, child frame
  std::array<int, 6> active_dofs{};           // unlocked dofs (indices into this joint's v)
  int active_count = 0;
  Vec6 joint_velocity = Vec6::Zero();         // S * qdot, child frame
  // Joint angles as CVS reports them: ball [flexure, azimuth, torsion], pin [flexure],
  // Euler [precession, nutation, spin]; rates of the spring axes.
  Vec3 angles = Vec3::Zero();
  Vec3 spring_rates = Vec3::Zero();
  // Torque of the joint on the child segment, child segment axes (pure couple), and its
  // generalized force on each of the joint's dofs.
  Vec3 torque_on_child = Vec3::Zero();
  Vec6 generalized_force = Vec6::Zero();
  double spring_energy = 0.0;       // J, loading-curve potential of its springs
  double dissipation_power = 0.0;   // W, rate at which the joint removes mechanical energy
  // Articulated-body algorithm.
  Mat6 articulated_inertia = Mat6::Zero();
  Vec6 articulated_bias = Vec6::Zero();
  Vec6 velocity_product = Vec6::Zero(); // c = c_J + v x (S qdot)
  MotionSubspace subspace;               // active columns of full_subspace
  MotionSubspace inertia_times_subspace; // U = I^A S
  SmallMatrix inverse_joint_inertia;     // D^-1 = (S^T U)^-1
  SmallVector bias_force;                // u = tau - S^T p^A
  Eigen::LLT<Mat6> free_joint_factor;     // Cholesky factor of D for a six-dof (free) joint
  // Force of the parent on the child across the joint, child segment axes, at the child CG.
  Vec6 reaction = Vec6::Zero();
};

struct SegmentWorkspace {
  Mat3 attitude = Mat3::Identity();   // D: rows = segment axes in reference axes
  Vec3 position = Vec3::Zero();       // CG in reference axes, m
  Vec6 velocity = Vec6::Zero();       // [angular; CG linear] in segment axes
  Vec6 acceleration = Vec6::Zero();   // spatial acceleration in segment axes
  Mat6 spatial_inertia = Mat6::Zero();
  Vec6 external_force = Vec6::Zero(); // [moment about CG; force] in segment axes
};

// One ellipsoid-plane contact now: its geometry and the force it puts on the segment.
struct ContactWorkspace {
  double deflection = 0.0;     // m, signed (negative: apart)
  bool in_contact = false;
  double contact_measure = 0.0; // m, positive exactly while in contact (EllipsoidPlaneDeflection)
  double normal_force = 0.0;   // N, along the plane normal
  double friction_force = 0.0; // N, magnitude
  Vec3 force = Vec3::Zero();   // N, on the segment, reference axes
  Vec3 point = Vec3::Zero();   // contact point, reference axes
};

// One point of a belt now: the first end, the belt's points, the last end (core/harness_forces).
struct BeltVertexWorkspace {
  Vec3 local = Vec3::Zero();    // body point: on its ellipsoid, m, segment axes (moved by the rebalance)
  bool in_play = true;          // lies on its surface (ends always)
  Vec3 position = Vec3::Zero(); // m, reference axes
  Vec3 velocity = Vec3::Zero(); // m/s, reference axes (of the material point under it)
  Vec3 force = Vec3::Zero();    // N, of the belt on the segment under it (friction-limited), reference axes
  double net_slip = 0.0;        // m of webbing passed through it towards the last end since the start
  double slip_travel = 0.0;     // m of webbing passed through it either way since the start
};

// One stretch of a belt, from a point in play to the next one in play (indexed by the first).
struct BeltStretchWorkspace {
  double reference_length = 0.0; // L0, m
  double reference_rate = 0.0;   // dL0/dt over the last belt update interval (slip, limiter), m/s
  ForceDeflectionHistory history; // R/G memory, strain as its deflection
  double length = 0.0;            // m
  double length_rate = 0.0;       // m/s
  double strain = 0.0;
  double webbing_strain = 0.0;    // the webbing's own, less a series compliance's share (= strain without)
  double strain_rate = 0.0;       // 1/s
  double force = 0.0;             // N, tension
  double force_slope = 0.0;       // dF/d(strain) on the branch in use (0 on a limiter's plateau)
  Vec3 direction = Vec3::UnitX(); // unit, from its first point to its second
};

struct BeltWorkspace {
  std::vector<BeltVertexWorkspace> vertices;  // first end, the belt's points, last end
  std::vector<BeltStretchWorkspace> stretches; // one per vertex (the last unused)
  std::vector<int> play;                       // indices of the vertices in play, in order
  std::array<double, 2> stroke{0.0, 0.0};      // limiter stroke at the first and last end, m
  std::array<double, 2> end_force{0.0, 0.0};   // tension at the first and last end, N
  // Scratch of the rebalance, sized once: a tridiagonal system in the slips at the points.
  std::vector<double> lower, diagonal, upper, right, slip;
  std::vector<signed char> sliding;          // per row: +1 or -1 sliding that way, 0 holding
  std::vector<double> previous_reference;    // per vertex: L0 before the step's rebalance
};

struct TieWorkspace {
  Vec3 local = Vec3::Zero();         // on its ellipsoid, m, segment axes
  Vec3 initial_local = Vec3::Zero(); // at the start
  Vec3 position = Vec3::Zero();      // m, reference axes
  Vec3 velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();         // N, on its segment (friction-limited), reference axes
  Vec3 pull = Vec3::Zero();          // N, the belts' pull before the friction limit
  Vec3 strongest = Vec3::Zero();     // N, the pull of the belt pulling hardest
  double travel = 0.0;               // m, path length slid on its segment's surface
};

struct HarnessWorkspace {
  std::vector<BeltWorkspace> belts;
  std::vector<TieWorkspace> ties;
  int last_iterations = 0;        // passes of the last rebalance
  long iteration_limit_hits = 0;  // rebalances that stopped at the iteration limit
  long rebalances = 0;            // rebalances since the start (one per belt update)
  double last_relative_move = 0.0;
};

// An air bag in a dynamic run now (core/airbag_forces).
struct AirbagWorkspace {
  bool full = false;                // deployed: its gas carries pressure
  double full_time = -1.0;          // s, when it became full (-1: not yet)
  double specific_volume = 0.0;     // v_s, m^3/kg at ambient pressure, fixed at full inflation
  double vented_mass = 0.0;         // m_out, kg (advanced at accepted steps, ATB's explicit update)
  double accommodated_volume = 0.0; // V_pen of the last accepted step while deploying, m^3
  double scale = 0.0;               // of the semi-axes
  Vec3 semi_axes = Vec3::Zero();    // m
  Vec3 center = Vec3::Zero();       // m, reference axes
  Mat3 orientation = Mat3::Identity(); // rows: the bag's axes in reference axes now
  double delivered_volume = 0.0;    // V_g, m^3 at ambient pressure
  double delivered_mass = 0.0;      // m_in, kg
  double penetration_volume = 0.0;  // m^3
  double gas_volume = 0.0;          // m^3: the bag's less what of penetration_volume compresses the gas
  double gauge_pressure = 0.0;      // Pa
  double absolute_pressure = 0.0;   // Pa
  double start_gas_volume = 0.0;    // m^3, at t = 0
  Vec3 start_center = Vec3::Zero(); // m, at t = 0
  std::vector<BagPenetration> contacts; // one per Airbag::contacts, sized once
  std::vector<Vec3> contact_forces;      // N, pressure force on each body, reference axes
  std::vector<Vec3> friction_forces;     // N, fabric friction on each body, reference axes
};

// A standard belt now (core/standard_belt_forces).
struct StandardBeltWorkspace {
  Vec3 fixed_point = Vec3::Zero();      // C on the ellipsoid, m, ellipsoid axes
  double reference_length = 0.0;        // L0 of the whole belt, m
  std::array<double, 2> side_reference{0.0, 0.0}; // L0 of side A and B once friction holds, m
  bool taken_up = false;                // friction: the slack is taken up and the sides are apart
  std::array<ForceDeflectionHistory, 2> history; // R/G memory of side A (the whole belt unless friction) and B
  // The last path found (kept while a trial state has none).
  std::array<Vec3, 2> tangent_local{Vec3::Zero(), Vec3::Zero()}; // m, segment axes
  std::array<Vec3, 2> tangent_point{Vec3::Zero(), Vec3::Zero()}; // m, reference axes
  std::array<Vec3, 2> anchor_point{Vec3::Zero(), Vec3::Zero()};  // m, reference axes
  std::array<double, 2> side_length{0.0, 0.0}; // arc + straight, m
  std::array<double, 2> strain{0.0, 0.0};
  std::array<double, 2> force{0.0, 0.0};       // N, tension of side A and B
  Vec3 fixed_point_position = Vec3::Zero();    // m, reference axes
  double wrap_margin = 0.0;                    // rad (StandardBeltPath::wrap_margin)
  // The geometry failed at the last evaluation: 0 no, 1 C outside the tangent points, 2 anchor A
  // inside the ellipsoid, 3 anchor B inside, 4 anchors and C in line.
  int failure = 0;
};

struct State {
  double time = 0.0;
  Eigen::VectorXd positions;            // q
  Eigen::VectorXd velocities;           // v
  Eigen::VectorXd position_derivatives; // dq/dt
  Eigen::VectorXd accelerations;        // dv/dt
  double dissipated_energy = 0.0;       // J, integrated alongside q and v
  double dissipation_power = 0.0;       // W, total of the joints
  double external_work = 0.0;           // J, the vehicle's work on the segments since t = 0 (core/external_work)
  std::vector<JointLayout> layout;
  // Locked dofs of each joint: ball and pin use [0] for the whole joint.
  std::vector<std::array<bool, 3>> locked;
  std::vector<JointWorkspace> joints;
  std::vector<SegmentWorkspace> segments;
  Vec3 vehicle_acceleration = Vec3::Zero(); // m/s^2, reference axes, inertial
  std::vector<PlaneGeometry> planes;         // derived from Model::planes
  std::vector<ContactWorkspace> contacts;    // one per Model::contacts
  // Loading memory of each contact, changed only at accepted integrator steps.
  std::vector<ForceDeflectionHistory> contact_histories;
  // Belts' points, stretches and memory (core/harness_forces, core/harness_rebalance).
  std::vector<HarnessWorkspace> harnesses;
  std::vector<StandardBeltWorkspace> standard_belts; // one per Model::standard_belts
  std::vector<AirbagWorkspace> airbags;              // dynamic runs: one per Model::airbags
  int position_size = 0;
  int velocity_size = 0;
};

// Sizes the workspace for a model and sets q, v and the lock states from its initial state.
State make_state(const Model& model);

// Whether a dof of a joint is locked now (ball and pin joints lock as a whole; Euler axes one by
// one, some permanently).
inline bool dof_locked(const Model& model, const State& state, int joint, int dof) {
  const Joint& j = model.joints[joint];
  switch (j.type) {
    case JointType::free: return false;
    case JointType::ball:
    case JointType::pin: return state.locked[joint][0];
    case JointType::euler: return state.locked[joint][dof] || j.permanently_locked[dof];
  }
  return false;
}

} // namespace cvs
