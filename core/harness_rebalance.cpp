#include "core/harness_rebalance.hpp"

#include "core/belt_geometry.hpp"
#include "core/harness_forces.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

// Passes allowed at the start, when the points settle on a belt that carries no load yet.
constexpr int settling_pass_factor = 20;
// A pass moves nothing by more than this part of a stretch (ATB's step scaling, HPTURB).
constexpr double largest_move_fraction = 0.25;
// Webbing every stretch keeps (m): beyond its function's end the webbing force is held, so a
// stretch past it no longer resists slip and could be drained to nothing (0/0 in its strain).
constexpr double least_reference_length = 1e-6;

// What a stretch may give up in one pass: its allowed part, but never below the least length.
double webbing_room(const BeltStretchWorkspace& stretch) {
  return std::min(largest_move_fraction * stretch.reference_length,
                  std::max(0.0, stretch.reference_length - least_reference_length));
}

// Ties move a quarter of the way their own balance asks for in a pass: the full move, taken after
// the points and slips of the same pass, overshoots and cycles with them. On the belted sled a
// full move gave the latch plate 5900 in of travel in 140 ms, half of it 127 in, a quarter 16 in,
// with fewer balances stopping short (414, 236, 148 of 1400).
constexpr double tie_relaxation = 0.25;
// A tie or point pulled by less than this (N) stays put: the balance is indeterminate as the belts
// go slack, and a slack belt's points, moved by its geometry alone, crowd together.
constexpr double smallest_belt_pull = 1.0;

const Ellipsoid& point_ellipsoid(const Model& model, const BeltPoint& point) {
  return model.segments[point.segment].ellipsoids[point.ellipsoid];
}

// Outward surface normal under a body point, reference axes.
Vec3 body_point_normal(const Model& model, const State& state, const BeltPoint& point, const Vec3& local) {
  return state.segments[point.segment].attitude.transpose() * ellipsoid_outward_normal(point_ellipsoid(model, point), local);
}

// How far the belt through P from A to B is from wrapping symmetrically: (u_in + u_out) . n over
// |u_in + u_out|; zero where its two stretches make equal angles with the surface.
double wrap_asymmetry(const Vec3& previous, const Vec3& point, const Vec3& next, const Vec3& normal) {
  const Vec3 through = (point - previous).normalized() + (next - point).normalized();
  const double norm = through.norm();
  return norm > 1e-12 ? through.dot(normal) / norm : 0.0;
}

// Tension stiffness of a stretch against its reference length, -dT/dL0 = T' L / L0^2.
double reference_stiffness(const BeltStretchWorkspace& stretch) {
  return stretch.force_slope * stretch.length / (stretch.reference_length * stretch.reference_length);
}

// Thomas's algorithm on rows 0..n-1; false if a pivot vanishes.
bool solve_tridiagonal(BeltWorkspace& work, int n) {
  std::vector<double>& a = work.lower;
  std::vector<double>& d = work.diagonal;
  std::vector<double>& c = work.upper;
  std::vector<double>& r = work.right;
  std::vector<double>& x = work.slip;
  for (int i = 1; i < n; ++i) {
    if (std::abs(d[i - 1]) < 1e-300) return false;
    const double factor = a[i] / d[i - 1];
    d[i] -= factor * c[i - 1];
    r[i] -= factor * r[i - 1];
  }
  if (std::abs(d[n - 1]) < 1e-300) return false;
  x[n - 1] = r[n - 1] / d[n - 1];
  for (int i = n - 2; i >= 0; --i) x[i] = (r[i] - c[i] * x[i + 1]) / d[i];
  return true;
}

// The webbing slips through the points of one belt, solved together. Returns the largest slip over
// the reference lengths it moves between.
double slip_belt(const Model& model, State& state, const HarnessBelt& belt, BeltWorkspace& work) {
  const int count = static_cast<int>(work.play.size());
  const int n = count - 2;
  if (n <= 0) return 0.0;
  // Row i is the point play[i + 1]: g = F . e2 - s mu N (s the sign of F . e2) to zero while it
  // slides, its slip s_i (webbing from the stretch before it into the one after) zero while it holds.
  auto build_row = [&](int i) {
    const int v = work.play[i + 1];
    const BeltStretchWorkspace& in = work.stretches[work.play[i]];
    const BeltStretchWorkspace& out = work.stretches[v];
    const BeltPoint& point = belt.points[v - 1];
    const Vec3 normal = body_point_normal(model, state, point, work.vertices[v].local);
    const BeltPointFrame frame = belt_point_frame(normal, in.direction, out.direction);
    const Vec3 pull = out.force * out.direction - in.force * in.direction;
    const double along = pull.dot(frame.along);
    const double pressing = std::max(0.0, -pull.dot(frame.normal));
    const double sign = along >= 0.0 ? 1.0 : -1.0;
    const double excess = std::abs(along) - point.friction_along * pressing;
    const double scale = in.force + out.force;
    // g = T_out a - T_in b, with dT = -K dL0 and dL0_in = -s_i, dL0_out = +s_i (less the next slip).
    const Vec3 limit_direction = frame.along + sign * point.friction_along * frame.normal;
    const double a = limit_direction.dot(out.direction), b = limit_direction.dot(in.direction);
    const double k_in = reference_stiffness(in), k_out = reference_stiffness(out);
    const double diagonal = -(a * k_out + b * k_in);
    work.lower[i] = work.upper[i] = 0.0;
    if (work.sliding[i] == 0 || scale <= 0.0 || excess <= 1e-9 * scale || std::abs(diagonal) <= 1e-12 * (k_in + k_out)) {
      work.sliding[i] = 0;
      work.diagonal[i] = 1.0;
      work.right[i] = 0.0;
      return;
    }
    work.sliding[i] = sign > 0.0 ? 1 : -1;
    work.lower[i] = i > 0 ? b * k_in : 0.0;
    work.upper[i] = i + 1 < n ? a * k_out : 0.0;
    work.diagonal[i] = diagonal;
    work.right[i] = -(along - sign * point.friction_along * pressing);
  };
  for (int i = 0; i < n; ++i) work.sliding[i] = 1;
  for (int attempt = 0; attempt <= n; ++attempt) {
    for (int i = 0; i < n; ++i) build_row(i);
    if (!solve_tridiagonal(work, n)) return 0.0;
    // A point whose slip would run against its pull holds instead; solve again without it.
    bool reversed = false;
    for (int i = 0; i < n; ++i)
      if (work.slip[i] * work.sliding[i] < 0.0) {
        work.sliding[i] = 0;
        reversed = true;
      }
    if (!reversed) break;
  }
  // One factor for the whole belt, so that no stretch gives up more than the allowed part of its
  // reference length to the slips on either side of it in one pass.
  double factor = 1.0;
  for (int j = 0; j <= n; ++j) {
    const double gained = (j > 0 && work.sliding[j - 1] ? work.slip[j - 1] : 0.0) - (j < n && work.sliding[j] ? work.slip[j] : 0.0);
    const double room = webbing_room(work.stretches[work.play[j]]);
    if (gained < -room) factor = std::min(factor, room / -gained);
  }
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!work.sliding[i]) continue;
    BeltStretchWorkspace& in = work.stretches[work.play[i]];
    BeltStretchWorkspace& out = work.stretches[work.play[i + 1]];
    const double slip = factor * work.slip[i];
    in.reference_length -= slip;
    out.reference_length += slip;
    work.vertices[work.play[i + 1]].net_slip += slip;
    work.vertices[work.play[i + 1]].slip_travel += std::abs(slip);
    largest = std::max(largest, std::abs(slip) / std::min(in.reference_length, out.reference_length));
  }
  return largest;
}

// The points of one belt slide on their surfaces: across the belt against friction, along it to
// where the belt wraps symmetrically. Returns the largest move over its stretches' lengths.
// While `settling` (at the start, the belt put on taut and frictionless) the pull across is that of
// unit tensions and no friction holds it.
double move_belt_points(const Model& model, State& state, const HarnessBelt& belt, BeltWorkspace& work, bool settling) {
  const int count = static_cast<int>(work.play.size());
  double largest = 0.0;
  for (int k = 1; k + 1 < count; ++k) {
    const int v = work.play[k];
    BeltVertexWorkspace& vertex = work.vertices[v];
    const BeltStretchWorkspace& in = work.stretches[work.play[k - 1]];
    const BeltStretchWorkspace& out = work.stretches[v];
    const BeltPoint& point = belt.points[v - 1];
    const Ellipsoid& ellipsoid = point_ellipsoid(model, point);
    const SegmentWorkspace& segment = state.segments[point.segment];
    const Vec3 normal = body_point_normal(model, state, point, vertex.local);
    const BeltPointFrame frame = belt_point_frame(normal, in.direction, out.direction);
    const Vec3& previous = work.vertices[work.play[k - 1]].position;
    const Vec3& next = work.vertices[work.play[k + 1]].position;
    const double shortest = std::min(in.length, out.length);
    if (shortest <= 0.0) continue;
    // A slack belt lies where it lies: nothing pulls its points along or across.
    if (!settling && in.force + out.force < smallest_belt_pull) continue;
    // Along: Newton on the wrap asymmetry, its slope by a small trial move.
    double along_move = 0.0;
    const double asymmetry = wrap_asymmetry(previous, vertex.position, next, normal);
    const double trial = 1e-3 * shortest;
    const Vec3 trial_local = project_onto_ellipsoid(ellipsoid, vertex.local + segment.attitude * (trial * frame.along));
    const Vec3 trial_position = segment.position + segment.attitude.transpose() * trial_local;
    const double trial_asymmetry = wrap_asymmetry(
        previous, trial_position, next, segment.attitude.transpose() * ellipsoid_outward_normal(ellipsoid, trial_local));
    const double asymmetry_slope = (trial_asymmetry - asymmetry) / trial;
    if (std::abs(asymmetry_slope) > 1e-9 / shortest) along_move = -asymmetry / asymmetry_slope;
    // Across: onto the friction limit, with the belt's geometric stiffness T / L.
    double across_move = 0.0;
    const double tension_in = settling ? 1.0 : in.force, tension_out = settling ? 1.0 : out.force;
    const Vec3 pull = tension_out * out.direction - tension_in * in.direction;
    const double across = pull.dot(frame.across);
    const double pressing = std::max(0.0, -pull.dot(frame.normal));
    const double limit = settling ? 0.0 : point.friction_across * pressing;
    if (std::abs(across) > limit) {
      const double u_out = out.direction.dot(frame.across), u_in = in.direction.dot(frame.across);
      const double stiffness =
          tension_out * (1.0 - u_out * u_out) / out.length + tension_in * (1.0 - u_in * u_in) / in.length;
      if (stiffness > 0.0) across_move = (across - (across > 0.0 ? limit : -limit)) / stiffness;
    }
    Vec3 move = along_move * frame.along + across_move * frame.across;
    const double size = move.norm();
    if (size <= 0.0) continue;
    if (size > largest_move_fraction * shortest) move *= largest_move_fraction * shortest / size;
    // The point is where the belt touches, not a mark on the webbing: moving it along the belt
    // takes the webbing's reference length with it, so the strains stay and only slip (below)
    // moves webbing between stretches.
    if (!settling) {
      BeltStretchWorkspace& before = work.stretches[work.play[k - 1]];
      BeltStretchWorkspace& after = work.stretches[v];
      const double shifted = move.dot(frame.along) / (1.0 + 0.5 * (before.strain + after.strain));
      const double room = std::min(webbing_room(before), webbing_room(after));
      const double transfer = std::clamp(shifted, -room, room);
      before.reference_length += transfer;
      after.reference_length -= transfer;
    }
    vertex.local = project_onto_ellipsoid(ellipsoid, vertex.local + segment.attitude * move);
    largest = std::max(largest, std::min(size, largest_move_fraction * shortest) / shortest);
  }
  return largest;
}

// Each tie slides within its friction cone: the tangential pull beyond mu N moved away with the
// belts' stiffness at the tie, sum of k u u^T + (T / L)(I - u u^T) over the stretches meeting there.
double move_ties(const Model& model, State& state, int h) {
  const Harness& harness = model.harnesses[h];
  HarnessWorkspace& work = state.harnesses[h];
  double largest = 0.0;
  for (std::size_t t = 0; t < harness.ties.size(); ++t) {
    const TiePoint& tie = harness.ties[t];
    TieWorkspace& tie_work = work.ties[t];
    Vec3 pull = Vec3::Zero(), strongest = Vec3::Zero();
    Mat3 stiffness = Mat3::Zero();
    double shortest = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < harness.belts.size(); ++b) {
      const HarnessBelt& belt = harness.belts[b];
      const BeltWorkspace& belt_work = work.belts[b];
      const int count = static_cast<int>(belt_work.play.size());
      if (count < 2) continue;
      for (int side = 0; side < 2; ++side) {
        const BeltEnd& end = side == 0 ? belt.first : belt.last;
        if (end.kind != BeltEnd::Kind::tie || end.tie != static_cast<int>(t)) continue;
        const BeltStretchWorkspace& stretch = belt_work.stretches[belt_work.play[side == 0 ? 0 : count - 2]];
        const Vec3 towards_tie = side == 0 ? Vec3(-stretch.direction) : stretch.direction;
        pull -= stretch.force * towards_tie;
        if (stretch.force > strongest.norm()) strongest = -stretch.force * towards_tie;
        const double axial = stretch.force_slope / stretch.reference_length;
        const Mat3 line = towards_tie * towards_tie.transpose();
        stiffness += axial * line + (stretch.force / std::max(stretch.length, 1e-12)) * (Mat3::Identity() - line);
        shortest = std::min(shortest, stretch.length);
      }
    }
    if (!std::isfinite(shortest) || shortest <= 0.0) continue;
    // Belts all but slack hold the tie where it is: nothing worth a move pulls it.
    if (pull.norm() < smallest_belt_pull) continue;
    const Ellipsoid& ellipsoid = model.segments[tie.segment].ellipsoids[tie.ellipsoid];
    const SegmentWorkspace& segment = state.segments[tie.segment];
    const Vec3 normal = segment.attitude.transpose() * ellipsoid_outward_normal(ellipsoid, tie_work.local);
    const Vec3 excess = tie_friction_excess(tie, normal, pull, strongest);
    if (!(excess.squaredNorm() > 0.0)) continue;
    const Vec3 first = normal.unitOrthogonal(), second = normal.cross(first);
    Eigen::Matrix<double, 3, 2> basis;
    basis << first, second;
    const Eigen::Matrix2d tangent_stiffness = basis.transpose() * stiffness * basis;
    if (std::abs(tangent_stiffness.determinant()) < 1e-300) continue;
    Vec3 move = tie_relaxation * (basis * tangent_stiffness.inverse() * (basis.transpose() * excess));
    const double size = move.norm();
    if (size > largest_move_fraction * shortest) move *= largest_move_fraction * shortest / size;
    const Vec3 before = tie_work.local;
    tie_work.local = project_onto_ellipsoid(ellipsoid, tie_work.local + segment.attitude * move);
    tie_work.travel += (tie_work.local - before).norm();
    largest = std::max(largest, std::min(size, largest_move_fraction * shortest) / shortest);
  }
  return largest;
}

// Points leave their surfaces where the belt pulls away ((u_out - u_in) . n > 0, ATB HBPLAY) and
// come back where the belt's straight line between its neighbours passes into the ellipsoid.
void update_points_in_play(const Model& model, State& state, int h) {
  const Harness& harness = model.harnesses[h];
  HarnessWorkspace& work = state.harnesses[h];
  for (std::size_t b = 0; b < harness.belts.size(); ++b) {
    const HarnessBelt& belt = harness.belts[b];
    BeltWorkspace& belt_work = work.belts[b];
    // Leaving: at most one point per pass, the geometry recomputed after each.
    for (bool dropped = true; dropped;) {
      dropped = false;
      compute_harness_geometry(model, state, h);
      const int count = static_cast<int>(belt_work.play.size());
      for (int k = 1; k + 1 < count && !dropped; ++k) {
        const int v = belt_work.play[k];
        const BeltPoint& point = belt.points[v - 1];
        if (point.keep) continue;
        const BeltStretchWorkspace& in = belt_work.stretches[belt_work.play[k - 1]];
        const BeltStretchWorkspace& out = belt_work.stretches[v];
        const Vec3 normal = body_point_normal(model, state, point, belt_work.vertices[v].local);
        if ((out.direction - in.direction).dot(normal) <= 1e-9) continue;
        BeltStretchWorkspace& merged = belt_work.stretches[belt_work.play[k - 1]];
        merged.reference_length += out.reference_length;
        belt_work.vertices[v].in_play = false;
        belt_work.play.erase(belt_work.play.begin() + k);
        dropped = true;
      }
    }
    // Returning: the first point whose neighbours' line passes inside its ellipsoid.
    const int count = static_cast<int>(belt_work.play.size());
    for (int k = 0; k + 1 < count; ++k) {
      const int from = belt_work.play[k], to = belt_work.play[k + 1];
      for (int v = from + 1; v < to; ++v) {
        const BeltPoint& point = belt.points[v - 1];
        const SegmentWorkspace& segment = state.segments[point.segment];
        const Vec3 a = segment.attitude * (belt_work.vertices[from].position - segment.position);
        const Vec3 c = segment.attitude * (belt_work.vertices[to].position - segment.position);
        const DeepestChordPoint deepest = deepest_chord_point(point_ellipsoid(model, point), a, c);
        if (deepest.level >= 1.0 - 1e-9) continue;
        const Vec3 local = project_onto_ellipsoid(point_ellipsoid(model, point), deepest.point);
        const Vec3 position = segment.position + segment.attitude.transpose() * local;
        const double first_part = (position - belt_work.vertices[from].position).norm();
        const double second_part = (belt_work.vertices[to].position - position).norm();
        const double share = first_part / std::max(first_part + second_part, 1e-300);
        // A point coming back onto a neighbour would split off a stretch of no length (and no
        // reference length: 0/0 in its strain); it waits until it comes back between them.
        if (share < 1e-6 || share > 1.0 - 1e-6) continue;
        BeltVertexWorkspace& vertex = belt_work.vertices[v];
        vertex.local = local;
        vertex.in_play = true;
        BeltStretchWorkspace& split = belt_work.stretches[from];
        const double whole = split.reference_length;
        belt_work.stretches[v] = split;
        split.reference_length = whole * share;
        belt_work.stretches[v].reference_length = whole * (1.0 - share);
        belt_work.play.insert(belt_work.play.begin() + k + 1, v);
        break;
      }
      if (static_cast<int>(belt_work.play.size()) != count) break;
    }
  }
}

// A limiter strokes until its stretch's webbing force is down to its level (never back).
void stroke_limiters(const Model& model, State& state, int h) {
  const Harness& harness = model.harnesses[h];
  for (std::size_t b = 0; b < harness.belts.size(); ++b) {
    const HarnessBelt& belt = harness.belts[b];
    BeltWorkspace& work = state.harnesses[h].belts[b];
    const int count = static_cast<int>(work.play.size());
    if (count < 2) continue;
    for (int side = 0; side < 2; ++side) {
      const BeltEnd& end = side == 0 ? belt.first : belt.last;
      if (end.kind != BeltEnd::Kind::anchor || !end.limiter.present()) continue;
      double& stroke = work.stroke[side];
      if (stroke >= end.limiter.max_stroke) continue;
      BeltStretchWorkspace& stretch = work.stretches[work.play[side == 0 ? 0 : count - 2]];
      const double level = end.limiter.force;
      const double start = stretch.reference_length;
      // The belt's other stretches' reference length, for a series compliance's share (effects).
      double others = 0.0;
      if (!belt.compliance_terms.empty())
        for (int k = 0; k + 1 < count; ++k) others += work.stretches[work.play[k]].reference_length;
      others -= start;
      // The reference length at which the webbing force falls to the level: bisection on a bracket
      // widened from the present length (the force falls as the reference length grows).
      auto force_at = [&](double reference) {
        double slope = 0.0, webbing_strain = 0.0;
        return stretch_force(belt, stretch.history, stretch.length / reference - 1.0, 0.0, others + reference, slope,
                             webbing_strain);
      };
      if (force_at(start) <= level) continue;
      double low = start, high = std::max(start, stretch.length);
      while (force_at(high) > level) high *= 1.01;
      for (int i = 0; i < 60; ++i) {
        const double middle = 0.5 * (low + high);
        (force_at(middle) > level ? low : high) = middle;
      }
      const double paid_out = std::min(high - start, end.limiter.max_stroke - stroke);
      stretch.reference_length += paid_out;
      stroke += paid_out;
    }
  }
}

} // namespace

namespace {

int balance_passes(const Model& model, State& state, int h, int max_iterations, double tolerance, bool settling,
                   double& relative_move) {
  const Harness& harness = model.harnesses[h];
  HarnessWorkspace& work = state.harnesses[h];
  relative_move = 0.0;
  int pass = 0;
  while (pass < max_iterations) {
    ++pass;
    compute_harness_geometry(model, state, h);
    // Block by block, each on the geometry the one before left (Gauss-Seidel): the points, the
    // slips of each belt, the ties.
    double largest = 0.0;
    for (std::size_t b = 0; b < harness.belts.size(); ++b) {
      const double moved = move_belt_points(model, state, harness.belts[b], work.belts[b], settling);
      compute_harness_geometry(model, state, h);
      const double slipped = slip_belt(model, state, harness.belts[b], work.belts[b]);
      compute_harness_geometry(model, state, h);
      largest = std::max({largest, moved, slipped});
    }
    if (!settling) largest = std::max(largest, move_ties(model, state, h));
    relative_move = largest;
    if (largest <= tolerance) break;
  }
  compute_harness_geometry(model, state, h);
  return pass;
}

} // namespace

int rebalance_harness(const Model& model, State& state, int h, int max_iterations, double tolerance,
                      double& relative_move) {
  return balance_passes(model, state, h, max_iterations, tolerance, false, relative_move);
}

void initialize_harnesses(const Model& model, State& state) {
  for (std::size_t h = 0; h < model.harnesses.size(); ++h) {
    const Harness& harness = model.harnesses[h];
    HarnessWorkspace& work = state.harnesses[h];
    // Unloaded (reference lengths huge), the points settle where a taut frictionless belt lies
    // (the lengths set first: a stretch of no reference length has no strain, 0/0).
    for (BeltWorkspace& belt : work.belts)
      for (BeltStretchWorkspace& stretch : belt.stretches) stretch.reference_length = 1e30;
    compute_harness_geometry(model, state, static_cast<int>(h));
    // Settled with every point on its surface first, so that a point placed badly is not lost.
    const int settling_passes = settling_pass_factor * std::max(harness.max_iterations, 10);
    double move = 0.0;
    balance_passes(model, state, static_cast<int>(h), settling_passes, harness.tolerance, true, move);
    update_points_in_play(model, state, static_cast<int>(h));
    balance_passes(model, state, static_cast<int>(h), settling_passes, harness.tolerance, true, move);
    // L0 = L (1 + slack / sum L) (ATB HBPLAY).
    for (std::size_t b = 0; b < harness.belts.size(); ++b) {
      BeltWorkspace& belt = work.belts[b];
      double total = 0.0;
      for (std::size_t k = 0; k + 1 < belt.play.size(); ++k) total += belt.stretches[belt.play[k]].length;
      for (std::size_t k = 0; k + 1 < belt.play.size(); ++k) {
        BeltStretchWorkspace& stretch = belt.stretches[belt.play[k]];
        stretch.reference_length = stretch.length * (1.0 + harness.belts[b].slack / total);
      }
    }
    work.last_iterations =
        rebalance_harness(model, state, static_cast<int>(h), settling_passes, harness.tolerance, work.last_relative_move);
    for (TieWorkspace& tie : work.ties) {
      tie.initial_local = tie.local;
      tie.travel = 0.0;
    }
    for (BeltWorkspace& belt : work.belts)
      for (BeltVertexWorkspace& vertex : belt.vertices) vertex.net_slip = vertex.slip_travel = 0.0;
  }
}

void accept_harness_step(const Model& model, State& state, double interval) {
  for (std::size_t h = 0; h < model.harnesses.size(); ++h) {
    const Harness& harness = model.harnesses[h];
    HarnessWorkspace& work = state.harnesses[h];
    update_points_in_play(model, state, static_cast<int>(h));
    for (BeltWorkspace& belt : work.belts)
      for (std::size_t k = 0; k + 1 < belt.play.size(); ++k) {
        BeltStretchWorkspace& stretch = belt.stretches[belt.play[k]];
        belt.previous_reference[belt.play[k]] = stretch.reference_length;
      }
    work.last_iterations = rebalance_harness(model, state, static_cast<int>(h), harness.max_iterations,
                                             harness.tolerance, work.last_relative_move);
    ++work.rebalances;
    if (work.last_relative_move > harness.tolerance) ++work.iteration_limit_hits;
    stroke_limiters(model, state, static_cast<int>(h));
    compute_harness_geometry(model, state, static_cast<int>(h));
    for (std::size_t b = 0; b < harness.belts.size(); ++b) {
      const HarnessBelt& belt = harness.belts[b];
      BeltWorkspace& belt_work = work.belts[b];
      for (std::size_t k = 0; k + 1 < belt_work.play.size(); ++k) {
        BeltStretchWorkspace& stretch = belt_work.stretches[belt_work.play[k]];
        stretch.reference_rate =
            interval > 0.0 ? (stretch.reference_length - belt_work.previous_reference[belt_work.play[k]]) / interval : 0.0;
        if (!belt.rate_dependent)
          accept_step(stretch.history, belt.webbing, belt.has_energy_absorption ? &belt.energy_absorption : nullptr,
                      belt.has_permanent_set ? &belt.permanent_set : nullptr, std::max(stretch.webbing_strain, 0.0));
      }
    }
  }
}

} // namespace cvs
