// The immutable description of a simulated system, in SI units (m, kg, s, N, rad).
// Everything a case file says is converted to this once, at load time (pipeline/case_loader).
// Axes follow CVS: X forward, Y right, Z down; gravity is (0, 0, +g) in the reference frame.
#pragma once

#include "core/airbag_gas_law.hpp"
#include "core/airbag_gas_supply.hpp"
#include "core/force_function.hpp"
#include "core/spatial.hpp"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace cvs {


// Standard gravity in the report's units, 386.088 in/s^2, here in m/s^2.
inline constexpr double standard_gravity = 9.80665;

// ---- Hooks of optional effects (core/effects/): off unless a case enables one -----------------

// Parameters of one enabled effect, SI, in the order of its descriptor.
using EffectParameters = std::array<double, 6>;

// What an effect's joint torque sees of one spring axis: the CVS angle (flexure, pin angle or
// Euler angle from its centre), its rate, the ball joint's flexure azimuth (0 otherwise) and the
// torque of the CVS characteristics (report Table 3-6) at this state.
struct JointAxisMotion {
  double angle = 0.0;         // rad
  double rate = 0.0;          // rad/s
  double azimuth = 0.0;       // rad, ball joints: direction of the flexure in the joint x-y plane
  double spring_torque = 0.0; // N m, resisting a positive angle
};
// An extra torque on one axis (same sign convention as the spring's), N m.
using JointTorqueFunction = double (*)(const EffectParameters&, const JointAxisMotion&);
struct JointTorqueTerm {
  int axis = 0; // ball: 0 flexure, 1 torsion; pin: 0; Euler: 0, 1, 2
  JointTorqueFunction torque = nullptr;
  EffectParameters parameters{};
};

// What an effect's contact force sees: deflection, its rate (> 0 while penetrating) and the
// CVS normal force (force-deflection with R/G memory) at this state.
struct ContactMotion {
  double deflection = 0.0;      // m
  double deflection_rate = 0.0; // m/s
  double normal_force = 0.0;    // N, pushing the segment out of the surface
};
// An extra normal force, N; the total normal force is kept from pulling (>= 0).
using ContactForceFunction = double (*)(const EffectParameters&, const ContactMotion&);
struct ContactForceTerm {
  ContactForceFunction force = nullptr;
  EffectParameters parameters{};
};

// A change of what an accelerometer reports, applied to its whole record after the run: the
// acceleration in sensor axes (m/s^2) at the output times (s), modified in place.
using SensorFunction = void (*)(const EffectParameters&, const std::vector<double>& time, std::vector<Vec3>& acceleration);
struct SensorTerm {
  SensorFunction apply = nullptr;
  EffectParameters parameters{};
};

// A contact ellipsoid fixed in a segment (report Table 3-3); data only in the engine so far.
struct Ellipsoid {
  std::string name;
  Vec3 semi_axes = Vec3::Zero();       // m
  Vec3 center = Vec3::Zero();          // m, from the segment CG, segment axes
  Mat3 orientation = Mat3::Identity(); // rows: ellipsoid axes in segment axes
};

// A named point of a segment (accelerometer mounts, belt anchors...), from the CG in segment axes.
struct NamedPoint {
  std::string name;
  Vec3 position = Vec3::Zero(); // m
};

// A rigid body. Its frame has the origin at the CG and the axes of the segment's geometric
// reference (report Figure 2-2); the principal axes may be rotated against it (Table 3-2).
struct Segment {
  std::string name;
  double mass = 0.0;                        // kg
  Vec3 principal_moments = Vec3::Zero();    // kg m^2
  Mat3 principal_axes = Mat3::Identity();   // rows: principal axes in segment axes
  Mat3 inertia = Mat3::Zero();              // kg m^2 about the CG in segment axes (derived)
  std::vector<Ellipsoid> ellipsoids;
  std::vector<NamedPoint> points;
};

// Spring of one joint axis (report Table 3-6): linear from zero, quadratic and cubic terms on
// (|angle| - stop) beyond the stop; the energy dissipation coefficient scales the stop torque
// while the joint unloads (1: no loss, 0: all lost).
struct JointSpring {
  double linear = 0.0;             // N m / rad
  double quadratic = 0.0;          // N m / rad^2
  double cubic = 0.0;              // N m / rad^3
  double energy_dissipation = 1.0; // 1 = elastic, 0 = the stop returns nothing
  double stop = 0.0;               // rad, from the centre of symmetry
};

// Viscous, Coulomb and lock behaviour of one joint axis (report Table 3-7).
struct JointDamping {
  double viscous = 0.0;              // N m s / rad
  double coulomb = 0.0;              // N m
  double full_coulomb_speed = 0.0;   // rad/s: the Coulomb torque ramps (parabolically) to full here
  double locked_max_torque = 0.0;    // N m: a locked joint unlocks above it (0: never unlocks)
  double unlocked_min_torque = 0.0;  // N m: an unlocked joint locks below it (0: test unused)
  double unlocked_min_speed = 0.0;   // rad/s: else it locks below this relative speed (0: unused)
  double restitution = 0.0;          // CVS CREST = (1 + e)/2 of the impulse at a stop; 0: none
};

struct JointAxis {
  JointSpring spring;
  JointDamping damping;
};

// Kinds of joint. Ball, pin and Euler joints keep their CVS meaning (report Section 3.2);
// `free` is the six-dof joint of a segment with no joint to the reference.
enum class JointType { free, ball, pin, euler };

// How many axes of a joint type carry a spring (Joint::axes, JointTorqueTerm::axis): pin 1
// (flexure), ball 2 (flexure, torsion), Euler 3 (precession, nutation, spin); a free joint none.
int spring_axis_count(JointType type);

// Reference segment index: a joint whose parent is this connects to the reference frame
// (the inertial frame, or the vehicle when the case prescribes vehicle motion).
inline constexpr int reference_frame = -1;

// A joint between a parent (proximal) segment, or the reference, and a child (distal) one.
// Its frames (YPR1 in the parent, YPR2 in the child) are given as rows of joint axes in the
// segment's axes. The pin turns about the joint y axis; the ball's flexure is the angle between
// the two z axes and its torsion the twist about them; the Euler joint is precession about the
// parent z, nutation about the line of nodes (x, as ATB EULRAD), spin about the child z.
struct Joint {
  std::string name;
  JointType type = JointType::ball;
  int parent = reference_frame;
  int child = 0;
  Vec3 location_in_parent = Vec3::Zero(); // m, from the parent's CG, parent axes
  Vec3 location_in_child = Vec3::Zero();  // m, from the child's CG, child axes
  Mat3 frame_in_parent = Mat3::Identity();
  Mat3 frame_in_child = Mat3::Identity();
  // Ball: [flexure, torsion]; pin: [flexure]; Euler: [precession, nutation, spin].
  std::array<JointAxis, 3> axes{};
  // Euler joints: the centre of symmetry of each axis (report Table 3-5, YPR3), rad.
  Vec3 symmetry_center = Vec3::Zero();
  // Initially locked: the whole joint (ball, pin) or each Euler axis.
  std::array<bool, 3> initially_locked{false, false, false};
  // Euler axes that never move (the report's "spin axis permanently locked").
  std::array<bool, 3> permanently_locked{false, false, false};
  // CVS lists a joint to the inertial reference with the segment as its proximal side (report
  // Appendix B, joint PT). The engine always makes the reference the parent; this flag keeps the
  // case's sense for outputs: pin angle sign, and force/torque printed as the CVS proximal's.
  bool proximal_is_child = false;
  // Torques of enabled effects on its axes.
  std::vector<JointTorqueTerm> torque_terms;
};

// A finite plane fixed in the reference frame (report cards D.2): a parallelogram from three
// corners, its normal (P2 - P1) x (P3 - P1) facing the bodies that may strike it.
struct Plane {
  std::string name;
  Vec3 corner_1 = Vec3::Zero(); // m, reference axes
  Vec3 corner_2 = Vec3::Zero();
  Vec3 corner_3 = Vec3::Zero();
};

// A contact of a segment's ellipsoid with a plane (report cards F.1; ATB PLSEGF) or with another
// segment's ellipsoid (ATB SEGSEG), with the CVS function set: force against deflection, optional R (energy absorption) and G (permanent
// set) factors as functions of the maximum deflection, and a friction coefficient as a function
// of the deflection. A constant force function gives a constant normal force while in contact
// (the friction panel of the report's runs 24 and 25: 0.01 lb with a coefficient of 10000).
struct Contact {
  enum class Target { plane, ellipsoid };
  std::string name;
  Target target = Target::plane;
  int plane = 0;           // Target::plane
  int segment = 0;
  int ellipsoid = 0;
  int other_segment = 0;   // Target::ellipsoid: the ellipsoid it strikes
  int other_ellipsoid = 0;
  ForceFunction force_deflection;       // N against m
  bool has_energy_absorption = false;   // R factor given (else R = 1: elastic)
  ForceFunction energy_absorption;      // R against m
  bool has_permanent_set = false;       // G factor given (else G = 0)
  ForceFunction permanent_set;          // G against m
  ForceFunction friction = constant_function(0.0); // coefficient against m
  double contact_point_factor = 0.0;    // rho (card E D4): 0 deepest point, 1 contact ellipse centre
  // Normal forces of enabled effects.
  std::vector<ContactForceTerm> force_terms;
};

// ---- Harness belts (report L99, L2349; ATB's harness, cards F.8: INPUT_HARNESS, HBELT, HPTURB) ----

// A rigid-plastic force limiter in series with the webbing at a belt's anchor (the report's
// "force-limiting device at each of the three anchor points", L2314): while the webbing force
// would exceed `force` the limiter strokes and holds it there; the stroke is kept on unloading,
// and at `max_stroke` the limiter bottoms out. Infinite force: no limiter.
struct ForceLimiter {
  double force = std::numeric_limits<double>::infinity();      // N
  double max_stroke = std::numeric_limits<double>::infinity(); // m
  bool present() const { return force < std::numeric_limits<double>::infinity(); }
};

// One end of a belt: an anchor fixed in the vehicle (the reference frame) or in a segment, or a
// tie point of its harness (where belts meet: the latch plate).
struct BeltEnd {
  enum class Kind { anchor, tie };
  Kind kind = Kind::anchor;
  int segment = reference_frame; // anchor: its segment, or reference_frame for the vehicle
  Vec3 position = Vec3::Zero();  // anchor: m, from the segment's CG in its axes, or reference axes
  ForceLimiter limiter;          // anchor
  int tie = -1;                  // tie: index into Harness::ties
};

// A point where a belt lies on a segment's ellipsoid (ATB card F.8.d). The webbing slides through
// it along the belt against `friction_along` (ATB D4) and the point slides across the surface
// against `friction_across` (D2); along the belt the point settles where the belt's two stretches
// make equal angles with the surface, as a taut belt wraps. A `keep` point (a ring, ATB KEEP)
// never leaves the surface; the others leave it when the belt pulls away and return when the
// belt's line passes into the ellipsoid again.
struct BeltPoint {
  int segment = 0;
  int ellipsoid = 0;
  Vec3 position = Vec3::Zero(); // m, segment axes: projected onto the ellipsoid at the start
  double friction_along = 0.0;
  double friction_across = 0.0;
  bool keep = false;
};

// Where belts meet, on a segment's ellipsoid (ATB tie point, segment code 100 k + seg): it slides
// on the surface when the belts' pull along it exceeds `friction` times their pull into it. With
// `directional`, ATB's two coefficients of a belt point instead: `friction_along` (D4) along the
// belt pulling the tie hardest, `friction_across` (D2) across it (core/belt_geometry).
struct TiePoint {
  std::string name;
  int segment = 0;
  int ellipsoid = 0;
  Vec3 position = Vec3::Zero(); // m, segment axes: projected onto the ellipsoid at the start
  double friction = 0.0;
  bool directional = false;
  double friction_along = 0.0;
  double friction_across = 0.0;
};

// A compliance of what a belt presses on, in series with its webbing (an effect, core/effects/:
// the chest under a shoulder belt, report Section 2.4): the extra length it gives the whole belt
// at tension `tension` (N), m, and its slope d(length)/d(tension), m/N. Each stretch takes the share
// of it its reference length has of the belt's (core/harness_forces: stretch_force).
using BeltComplianceFunction = double (*)(const EffectParameters&, double tension, double& slope);
struct BeltComplianceTerm {
  BeltComplianceFunction extra_length = nullptr;
  EffectParameters parameters{};
};

// A belt from `first` over its points to `last`. Each stretch between neighbouring points in play
// carries the webbing force of its strain e = L / L0 - 1 (L0 its reference length), with its own
// R/G memory (ATB FRCDFL per belt segment), or the rate-dependent form
// F = F1(e) + F2(e) F3(de/dt) + F4(de/dt) (ATB FUNC_RATE_DEP; no R/G with it).
// At the start the reference lengths are the lengths stretched by `slack` over the whole belt,
// L0 = L (1 + slack / sum L) (ATB HBPLAY); a negative slack pretensions the belt.
struct HarnessBelt {
  std::string name;
  BeltEnd first, last;
  std::vector<BeltPoint> points;
  ForceFunction webbing;              // N against strain (F1)
  bool has_energy_absorption = false; // R against strain
  ForceFunction energy_absorption;
  bool has_permanent_set = false;     // G against strain
  ForceFunction permanent_set;
  bool rate_dependent = false;
  ForceFunction rate_factor;          // F2: dimensionless against strain
  ForceFunction rate_function;        // F3: N against strain rate (1/s)
  ForceFunction rate_force;           // F4: N against strain rate (1/s)
  double slack = 0.0;                 // m
  std::vector<BeltComplianceTerm> compliance_terms; // enabled series compliances (effects)
};

// Belts joined at tie points, balanced quasi-statically once per accepted integrator step (ATB
// HPTURB): the webbing slips through the points and the points and ties slide on the surfaces
// until every point's pull lies inside its friction limits, in at most `max_iterations` passes or
// until the largest relative move is below `tolerance`. ATB's default 15 / 0.001; CVS-IV's
// hard-coded 10 / 0.01 (the values of 1980) are the case's option.
struct Harness {
  std::string name;
  std::vector<HarnessBelt> belts;
  std::vector<TiePoint> ties;
  int max_iterations = 15;
  double tolerance = 0.001;
  // The belts are rebalanced every this many seconds, and the integrator restarts there; between
  // updates the points hold in their segments and the reference lengths are fixed, so the forces
  // are smooth functions of the bodies' motion (a rebalance at every accepted step instead
  // changes the right-hand side under the integrator at every step and stalls it). With several
  // harnesses, all rebalance together at the smallest of their intervals.
  double update_interval = 1e-4;
};

// ---- Standard two-point belt (CVS-IV's older belt, run R2049K; ATB BELTRT/BELTG) ----------

// A belt from anchor A over one ellipsoid, through its fixed point C, to anchor B, in the plane
// of the three (core/standard_belt_geometry). It cannot model a three-point belt: the report's
// R2049K failed when C fell outside the tangent points (L2343), and the run stops there.
// Frictionless, one strain e = (L_A + L_B) / L0 - 1 pulls both sides, F_A = F_B = f(max(e, 0));
// with full friction (C holds the webbing) each side keeps its own reference length once the
// slack is taken up. Forces act from the tangent points towards the anchors; no rate effect.
struct StandardBelt {
  struct Anchor {
    int segment = reference_frame; // or the vehicle (reference_frame)
    Vec3 position = Vec3::Zero();  // m, from the segment's CG in its axes, or reference axes
  };
  std::string name;
  int segment = 0;
  int ellipsoid = 0;
  Vec3 fixed_point = Vec3::Zero(); // C, m, segment axes: projected onto the ellipsoid at the start
  Anchor anchor_a, anchor_b;
  ForceFunction webbing;              // N against strain
  bool has_energy_absorption = false; // R against strain
  ForceFunction energy_absorption;
  bool has_permanent_set = false;     // G against strain
  ForceFunction permanent_set;
  bool friction = false;              // full friction at C (ATB's friction function non-zero)
  // ATB BELT(11): slack >= 0, m; or a total belt length (slack = length - L at t = 0, at least 0).
  double slack = 0.0;
  double total_length = -1.0;         // m; negative: slack given
};

// ---- Air bags (report Section 4.3; ATB card D.4, a pre-inflated bag) ----------------------

// What an effect on a bag's fabric sees: the rise of the gauge pressure above the initial one
// and the effect's own state (e.g. a creep volume); what it returns: an extra free volume of the
// bag, m^3 (the bag's semi-axes grow with it, as ATB scales them during inflation).
using AirbagVolumeFunction = double (*)(const EffectParameters&, double pressure_rise, double state);
// Advances the effect's state over `interval` s at `pressure_rise` Pa (nullptr: no state).
using AirbagStateFunction = double (*)(const EffectParameters&, double pressure_rise, double state, double interval);
struct AirbagVolumeTerm {
  AirbagVolumeFunction volume = nullptr;
  AirbagStateFunction advance = nullptr;
  EffectParameters parameters{};
};

// What an effect on the space between a bag's liner and its fabric sees: the volume the bodies
// press into the bag and the full bag's volume (m^3); what it returns: the part of that volume
// which compresses the gas (the rest fills voids). nullptr: all of it.
using AirbagPenetrationFunction = double (*)(const EffectParameters&, double penetration_volume, double full_volume);
struct AirbagPenetrationTerm {
  AirbagPenetrationFunction compressing = nullptr;
  EffectParameters parameters{};
};

// A body pressing into a bag: a plane of the model (its half-space behind the normal), a
// segment's ellipsoid (a hemispherical penetrator is a sphere), or a reaction panel fixed in the
// vehicle (ATB card D.4.g/h: "these panels are approximated by ellipsoids"; the windshield and
// dash panel of the report's Section 5.2).
struct AirbagContact {
  enum class Target { plane, ellipsoid, panel };
  std::string name;
  Target target = Target::plane;
  int plane = 0;     // Target::plane
  int segment = 0;   // Target::ellipsoid
  int ellipsoid = 0;
  // Target::panel: its ellipsoid in reference (vehicle) axes.
  Vec3 panel_center = Vec3::Zero();         // m
  Mat3 panel_axes = Mat3::Identity();       // rows: panel axes in reference axes
  Vec3 panel_semi_axes = Vec3::Zero();      // m
  // The share of the contact area that carries the bag's pressure (a reaction surface the bag
  // droops past: core/effects/panel_edge_droop).
  double area_factor = 1.0;
};

// Which lens volume each principal plane takes. `atb`: BGG as written, the exact two-sphere lens
// when the body's radius exceeds the bag's, ATB's equal-relative-height caps otherwise (for the
// report's hemispheres along the minor semi-axis 1.9 to 2.7 times the exact intersection volume at
// 0.5 to 3 in).
// `two_spheres`: the exact two-sphere lens in both cases (ATB's first branch throughout; within
// 1 % of the exact sphere-ellipsoid intersection for the report's hemispheres).
enum class LensFormula { atb, two_spheres };

// ATB BGG's ramp of the fabric's friction on a body: full above a slip of 10 in/s (m/s).
inline constexpr double airbag_friction_ramp_speed = 10.0 * 0.0254;

// A closed, pre-inflated ellipsoidal bag whose gas follows a polytropic law p V^n = constant
// (isothermal n = 1 as the report's comparisons assume; adiabatic n = 1.4), V the bag's volume
// less what the bodies press in. The pressure acts on each body over its contact area along
// the penetration direction (ATB AIRBAG/BGG).
struct Airbag {
  std::string name;
  Vec3 semi_axes = Vec3::Zero();       // m, inflated, at the initial gauge pressure
  Vec3 center = Vec3::Zero();          // m, reference axes, at the start
  Mat3 orientation = Mat3::Identity(); // rows: bag axes in reference axes
  double mass = 0.0;                   // kg (its weight is carried by the bodies it rests on)
  double ambient_pressure = 101325.0;  // Pa, absolute
  double initial_gauge_pressure = 0.0; // Pa, at the start (bodies in place)
  double polytropic_exponent = 1.0;
  // Quasi-static analysis: the bag translates along this unit line only (reference axes), the
  // loading axis of a test symmetric about it (Section 4.3), so the lateral forces vanish.
  Vec3 travel_direction = Vec3::UnitZ();
  LensFormula lens = LensFormula::atb; // penetration volume and area (core/airbag_penetration)
  // Friction of the fabric on the bodies (ATB VSCS): mu p A against the bag-minus-body slip,
  // ramped up to full at 10 in/s as ATB BGG does.
  double friction = 0.0;
  std::vector<AirbagContact> contacts;
  std::vector<AirbagVolumeTerm> volume_terms; // enabled fabric effects
  AirbagPenetrationTerm penetration_term;     // an enabled liner effect (core/effects/bag_liner_voids)
  // Inflating from a gas supply in a dynamic run (ATB's bag; report Section 5.2), else
  // pre-inflated. It grows from `deployment_point` along its x axis (orientation row 0) with zero
  // gauge pressure until full (core/airbag_deployment), then its gas follows core/airbag_gas_law.
  bool inflating = false;
  GasSupply supply;
  Vec3 deployment_point = Vec3::Zero(); // m, reference (vehicle) axes
  // ATB V.3 counts what the bodies press into the deploying bag as volume it fills (the pressure
  // then rises gradually from full); CVS-IV of 1980 did not, and its bag's pressure stepped (the
  // report's 0 to 1.3 psi in 2 ms, L2590).
  bool accommodate_penetration_during_deployment = true;
  BagVent vent;
  // The bag as a rigid body integrated with the occupant (ATB's bag; report L102: "the main
  // program integrator for computing vehicle and air bag motions"): the segment carrying it, free
  // to the reference, its CG the bag's centre and its axes the bag's (-1: fixed in the vehicle).
  // While the bag deploys the vehicle holds it where the full bag will be (ATB places it); once
  // full the pressure on its contacts and the fabric's friction move it, with a tie spring
  // (ATB SPRK) from its -x end to the deployment point while it touches none of its panels.
  int body_segment = -1;
  double tie_stiffness = 0.0; // N/m
};

// A segment moved along a straight line by a table of displacement against time (the
// penetrator's stroke of the static bag tests), from its initial position; linear in between.
struct PrescribedMotion {
  int segment = 0;
  Vec3 direction = Vec3::UnitZ();   // unit, reference axes
  std::vector<double> time;         // s, increasing
  std::vector<double> displacement; // m
};

// How a model is solved: in time (CVODE), or as a sequence of equilibria at the output times
// of the prescribed motions (KINSOL), e.g. the static air-bag tests.
enum class Analysis { dynamic, quasi_static };

// Prescribed translational motion of the reference frame (report cards C): none, a half-sine
// deceleration from a speed over a duration, or a table of deceleration in g.
struct VehicleMotion {
  enum class Kind { none, half_sine, table };
  Kind kind = Kind::none;
  Vec3 direction = Vec3::UnitX();   // unit vector of travel; deceleration acts against it
  double initial_speed = 0.0;       // m/s (half_sine)
  double duration = 0.0;            // s (half_sine)
  std::vector<double> table_time;   // s (table)
  std::vector<double> table_deceleration; // m/s^2 along -direction (table)
};

// Initial state of one joint in its own coordinates. Ball: the child joint frame's rotation
// relative to the parent joint frame and the relative angular velocity in child joint axes.
// Pin: angle and rate in [0]. Euler: precession, nutation, spin and their rates.
// Free: position of the child CG and its rotation in reference axes, velocities in reference axes.
struct JointInitialState {
  Mat3 relative_rotation = Mat3::Identity(); // ball/free: rows = child axes in parent axes
  Vec3 angles = Vec3::Zero();                // pin/euler, rad
  Vec3 rates = Vec3::Zero();                 // pin/euler rad/s; ball: rel. angular velocity
  Vec3 position = Vec3::Zero();              // free: m
  Vec3 linear_velocity = Vec3::Zero();       // free: m/s, reference axes
  Vec3 angular_velocity = Vec3::Zero();      // free: rad/s, reference axes
};

enum class IntegrationMethod { adams, bdf };

// The linear algebra of BDF's Newton iterations: a dense Jacobian by differences and its LU
// (SUNDIALS dense; cost per Jacobian grows with the square of the states, its LU with the cube),
// or GMRES without a matrix (SUNDIALS SPGMR: Jacobian-vector products by differences of the
// right-hand side) preconditioned by each joint's own block (core/joint_block_preconditioner),
// whose cost grows with the states.
enum class LinearSolver { dense, krylov };

struct SolverSettings {
  Analysis analysis = Analysis::dynamic;
  // BDF by default: the dummy's Coulomb ramps (2 F_c / full speed, e.g. 468 in-lb-s/rad at the
  // spine against a 0.02 lb-in-s^2 segment) make it stiff; on the 0.2 s dummy fall BDF takes
  // 219 steps where Adams takes 40,247. Smooth cases (pendulums, verification) choose Adams.
  IntegrationMethod method = IntegrationMethod::bdf;
  LinearSolver linear_solver = LinearSolver::dense;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double initial_step = 0.0; // s; 0 lets CVODE choose
  double max_step = 0.0;     // s; 0: no limit
  double end_time = 0.0;     // s
  double output_interval = 1e-3; // s
  // Budgets against a run that cannot make progress (core/progress_watch): it stops, saying why,
  // after max_steps accepted steps (0: no limit; the committed cases take at most about 7,000),
  // after max_wall_seconds of wall time (0: no limit), or after 100 accepted steps in a row
  // shorter than min_step (s; 0: 1e-12 of the end time).
  long max_steps = 500000;
  double max_wall_seconds = 0.0;
  double min_step = 0.0;
};

// What a result channel measures. Each request expands into one channel per component.
struct OutputRequest {
  enum class Kind {
    segment_position,             // point (or CG) position, reference axes
    segment_velocity,             // point velocity, reference axes
    segment_acceleration,         // point acceleration, reference or segment axes
    accelerometer,                // point acceleration along sensor axes fixed in the segment
    segment_orientation,          // yaw, pitch, roll of the segment axes
    segment_angular_velocity,     // reference or segment axes
    segment_angular_acceleration, // reference or segment axes
    joint_angle,                  // flexure/azimuth/torsion, or precession/nutation/spin
    joint_force,                  // force of the parent on the child, reference axes
    joint_torque,                 // torque on the parent (CVS print convention), reference axes
    energy,                       // kinetic, potential, spring, dissipated, total, external_work
    contact,                      // force (normal), friction, x, y, z (on the segment), deflection
    relative_orientation,         // yaw, pitch, roll of the segment against a frame in another
    potentiometers,               // phi, theta, theta_plus_phi, radius (report Figure 2-23)
    airbag,                       // pressure, absolute_pressure, volume, volume_change, relative_volume_change, penetration_volume
    airbag_contact,               // force, x, y, z (on the body, reference axes), area, depth, volume
    prescribed_motion,            // displacement along the motion's direction
    plane_forces,                 // normal, tangential, total, x, y, z: every contact's force on the segments, one plane
    belt,                         // force (at the anchor), force_first, force_last, strain, slip, stroke, points_in_play
    tie_point,                    // x, y, z (reference axes), travel (on its segment's surface)
    standard_belt                 // force (at A), force_a, force_b, strain, length, wrap_margin
  };
  std::string name;
  Kind kind = Kind::segment_position;
  int segment = -1;
  int joint = -1;
  int contact = -1;                         // contact, or the airbag's contact (airbag_contact)
  int airbag = -1;
  int motion = -1;                          // prescribed_motion
  int plane = -1;                           // plane_forces
  int harness = -1;                         // belt, tie_point
  int belt = -1;                            // belt
  int tie = -1;                             // tie_point
  int standard_belt = -1;                   // standard_belt
  Vec3 point = Vec3::Zero();                // m, from the CG, segment axes
  bool in_segment_axes = false;
  Mat3 sensor_axes = Mat3::Identity();      // accelerometer: rows are sensor axes in segment axes
  // relative_orientation and potentiometers: the other segment (reference_frame for the
  // reference), a frame fixed in it (rows: frame axes in its segment axes) and, for the
  // potentiometers, the base point in it (from its CG, its axes).
  int relative_segment = reference_frame;
  Mat3 relative_frame = Mat3::Identity();
  Vec3 relative_point = Vec3::Zero();
  std::vector<std::string> components;      // e.g. {"x","z"}, {"pitch"}, {"flexure"}
  // Channel names, one per component, instead of "<name>.<component>" (e.g. the report's
  // "chest.angle_rel_pendulum" for a relative pitch); empty: the default names.
  std::vector<std::string> channel_names;
  std::string unit = "SI";                  // unit the channel is written in (see units.hpp)
  double scale = 1.0;                       // SI value times scale = value in `unit`
  // Accelerometers: changes of enabled effects to what the sensor reports, in order.
  std::vector<SensorTerm> sensor_terms;
};

// Seating an occupant before t = 0 (CVS-IV's positioning routine; ATB EQUILB): the root segment
// (on its free joint) moves along x and z and pitches, and every unlocked pin or Euler axis turns,
// until the accelerations of those dofs vanish at rest under gravity and the contacts (KINSOL on
// the static balance). Then each locked axis whose maximum torque is unset (0), or every locked
// axis with `all_locked_joints`, gets `locked_torque_factor` times its static holding torque as
// its maximum (the report's 150 % rule, L1260; ATB EQUILB sets VISC(4) = 1.5 |T|).
// Belts are put on after: the balance leaves them out.
struct SeatingEquilibrium {
  bool enabled = false;
  int segment = 0;            // the root segment moved (a free joint)
  std::array<bool, 3> move{true, true, true}; // x, z, pitch
  double locked_torque_factor = 1.5;
  bool all_locked_joints = false;
};

// The whole system. Joints are stored so that every parent precedes its child (tree order).
struct Model {
  std::string name;
  std::vector<Segment> segments;
  std::vector<Joint> joints;
  std::vector<JointInitialState> initial_state; // one per joint
  Vec3 gravity = Vec3(0.0, 0.0, standard_gravity); // m/s^2 in reference axes (Z down)
  VehicleMotion vehicle;
  SolverSettings solver;
  std::vector<Plane> planes;
  std::vector<Contact> contacts;
  std::vector<Airbag> airbags;
  std::vector<Harness> harnesses;
  std::vector<StandardBelt> standard_belts;
  SeatingEquilibrium seating;
  std::vector<PrescribedMotion> prescribed_motions;
  std::vector<OutputRequest> outputs;
  // Index of the joint whose child is each segment (every segment has exactly one).
  std::vector<int> joint_of_segment;
};

// Fills the derived members (inertia tensors, joint_of_segment) and checks the tree:
// one joint per segment, parents before children. Throws std::invalid_argument on error.
void finalize_model(Model& model);

} // namespace cvs
