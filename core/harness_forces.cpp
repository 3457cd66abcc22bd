#include "core/harness_forces.hpp"

#include "core/belt_geometry.hpp"
#include "core/segment_point_loads.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

double webbing_force(const HarnessBelt& belt, const ForceDeflectionHistory& history, double strain, double strain_rate,
                     double& slope) {
  slope = 0.0;
  if (strain <= 0.0) return 0.0;
  if (belt.rate_dependent) {
    const double rate_term = evaluate(belt.rate_function, strain_rate);
    const double force = evaluate(belt.webbing, strain) + evaluate(belt.rate_factor, strain) * rate_term +
                         evaluate(belt.rate_force, strain_rate);
    if (force <= 0.0) return 0.0;
    slope = cvs::slope(belt.webbing, strain) + cvs::slope(belt.rate_factor, strain) * rate_term;
    return force;
  }
  slope = contact_force_slope(belt.webbing, history, strain);
  return contact_force(belt.webbing, history, strain);
}

namespace {

// The series compliances' extra length at `tension`, m, and its slope, m/N.
double compliance_length(const HarnessBelt& belt, double tension, double& slope) {
  double length = 0.0;
  slope = 0.0;
  for (const BeltComplianceTerm& term : belt.compliance_terms) {
    double term_slope = 0.0;
    length += term.extra_length(term.parameters, tension, term_slope);
    slope += term_slope;
  }
  return length;
}

} // namespace

double stretch_force(const HarnessBelt& belt, const ForceDeflectionHistory& history, double strain, double strain_rate,
                     double belt_reference, double& slope, double& webbing_strain) {
  webbing_strain = strain;
  if (belt.compliance_terms.empty() || strain <= 0.0 || belt_reference <= 0.0)
    return webbing_force(belt, history, strain, strain_rate, slope);
  // g(e_w) = e_w + c(T(e_w)) / L_b - strain rises from -strain at 0 to >= 0 at strain: Newton's
  // steps kept inside the bracket, bisection where a step leaves it.
  double low = 0.0, high = strain, e = strain, rate_factor = 1.0;
  double tension = 0.0, webbing_slope = 0.0, compliance_slope = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    webbing_strain = e;
    tension = webbing_force(belt, history, e, strain_rate * rate_factor, webbing_slope);
    const double g = e + compliance_length(belt, tension, compliance_slope) / belt_reference - strain;
    const double g_slope = 1.0 + compliance_slope * webbing_slope / belt_reference;
    rate_factor = 1.0 / g_slope; // de_w/d(strain): the webbing's share of the strain rate
    (g > 0.0 ? high : low) = e;
    if (std::abs(g) <= 1e-14 * strain || high - low <= 1e-15 * strain) break;
    const double next = e - g / g_slope;
    e = next > low && next < high ? next : 0.5 * (low + high);
  }
  slope = webbing_slope * rate_factor;
  return tension;
}

namespace {

// The segment a belt's anchor or body point is fixed in (reference_frame: a vehicle anchor); tie
// ends take their tie's.
int belt_vertex_segment(const HarnessBelt& belt, int vertex) {
  const int last = static_cast<int>(belt.points.size()) + 1;
  if (vertex > 0 && vertex < last) return belt.points[vertex - 1].segment;
  return (vertex == 0 ? belt.first : belt.last).segment;
}

// Reference-axes position and velocity of a point fixed in a segment at `local` (CG, segment axes).
void place_segment_point(const SegmentWorkspace& segment, const Vec3& local, Vec3& position, Vec3& velocity) {
  position = segment_point_position(segment, local);
  velocity = segment_point_velocity(segment, local);
}

void place_harness_points(const Model& model, State& state, int h) {
  const Harness& harness = model.harnesses[h];
  HarnessWorkspace& work = state.harnesses[h];
  for (std::size_t t = 0; t < harness.ties.size(); ++t) {
    TieWorkspace& tie = work.ties[t];
    place_segment_point(state.segments[harness.ties[t].segment], tie.local, tie.position, tie.velocity);
  }
  for (std::size_t b = 0; b < harness.belts.size(); ++b) {
    const HarnessBelt& belt = harness.belts[b];
    BeltWorkspace& belt_work = work.belts[b];
    const int last = static_cast<int>(belt_work.vertices.size()) - 1;
    for (int v = 0; v <= last; ++v) {
      BeltVertexWorkspace& vertex = belt_work.vertices[v];
      if (!vertex.in_play) continue;
      const BeltEnd* end = v == 0 ? &belt.first : v == last ? &belt.last : nullptr;
      if (end && end->kind == BeltEnd::Kind::tie) {
        vertex.position = work.ties[end->tie].position;
        vertex.velocity = work.ties[end->tie].velocity;
      } else if (const int segment = belt_vertex_segment(belt, v); segment == reference_frame) {
        vertex.position = end->position;
        vertex.velocity.setZero();
      } else {
        place_segment_point(state.segments[segment], vertex.local, vertex.position, vertex.velocity);
      }
    }
  }
}

// Tension, length, strain and direction of every stretch in play of a belt.
void compute_belt_stretches(const HarnessBelt& belt, BeltWorkspace& work) {
  const int count = static_cast<int>(work.play.size());
  // The belt's reference length, over which its series compliances (effects) spread.
  double belt_reference = 0.0;
  if (!belt.compliance_terms.empty())
    for (int k = 0; k + 1 < count; ++k) belt_reference += work.stretches[work.play[k]].reference_length;
  for (int k = 0; k + 1 < count; ++k) {
    const BeltVertexWorkspace& from = work.vertices[work.play[k]];
    const BeltVertexWorkspace& to = work.vertices[work.play[k + 1]];
    BeltStretchWorkspace& stretch = work.stretches[work.play[k]];
    const Vec3 chord = to.position - from.position;
    stretch.length = chord.norm();
    stretch.direction = stretch.length > 0.0 ? Vec3(chord / stretch.length) : Vec3::UnitX();
    stretch.length_rate = stretch.direction.dot(to.velocity - from.velocity);
    const double reference = stretch.reference_length;
    stretch.strain = stretch.length / reference - 1.0;
    stretch.strain_rate =
        (reference * stretch.length_rate - stretch.length * stretch.reference_rate) / (reference * reference);
    stretch.force = stretch_force(belt, stretch.history, stretch.strain, stretch.strain_rate, belt_reference,
                                  stretch.force_slope, stretch.webbing_strain);
    // A limiter that can still stroke holds the stretch at its force.
    const bool at_first = k == 0, at_last = k + 2 == count;
    for (int side = 0; side < 2; ++side) {
      if (!(side == 0 ? at_first : at_last)) continue;
      const BeltEnd& end = side == 0 ? belt.first : belt.last;
      if (end.kind != BeltEnd::Kind::anchor || !end.limiter.present()) continue;
      if (work.stroke[side] >= end.limiter.max_stroke) continue;
      if (stretch.force > end.limiter.force) {
        stretch.force = end.limiter.force;
        stretch.force_slope = 0.0;
      }
    }
  }
  if (count >= 2) {
    work.end_force[0] = work.stretches[work.play[0]].force;
    work.end_force[1] = work.stretches[work.play[count - 2]].force;
  } else {
    work.end_force = {0.0, 0.0};
  }
}

} // namespace

void compute_harness_geometry(const Model& model, State& state, int harness) {
  place_harness_points(model, state, harness);
  for (std::size_t b = 0; b < model.harnesses[harness].belts.size(); ++b)
    compute_belt_stretches(model.harnesses[harness].belts[b], state.harnesses[harness].belts[b]);
}

void compute_harness_geometry(const Model& model, State& state) {
  for (std::size_t h = 0; h < model.harnesses.size(); ++h) compute_harness_geometry(model, state, static_cast<int>(h));
}

void apply_harness_forces(const Model& model, State& state) {
  compute_harness_geometry(model, state);
  for (std::size_t h = 0; h < model.harnesses.size(); ++h) {
    const Harness& harness = model.harnesses[h];
    HarnessWorkspace& work = state.harnesses[h];
    for (TieWorkspace& tie : work.ties) {
      tie.pull.setZero();
      tie.strongest.setZero();
    }
    for (std::size_t b = 0; b < harness.belts.size(); ++b) {
      const HarnessBelt& belt = harness.belts[b];
      BeltWorkspace& belt_work = work.belts[b];
      const int count = static_cast<int>(belt_work.play.size());
      for (int k = 0; k < count; ++k) {
        const int v = belt_work.play[k];
        BeltVertexWorkspace& vertex = belt_work.vertices[v];
        const bool has_in = k > 0, has_out = k + 1 < count;
        const BeltStretchWorkspace* in = has_in ? &belt_work.stretches[belt_work.play[k - 1]] : nullptr;
        const BeltStretchWorkspace* out = has_out ? &belt_work.stretches[v] : nullptr;
        Vec3 pull = Vec3::Zero();
        if (out) pull += out->force * out->direction;
        if (in) pull -= in->force * in->direction;
        vertex.force.setZero();
        if (has_in && has_out) {
          // A point on a surface: what friction lets through.
          const BeltPoint& point = belt.points[v - 1];
          const Ellipsoid& ellipsoid = model.segments[point.segment].ellipsoids[point.ellipsoid];
          const SegmentWorkspace& segment = state.segments[point.segment];
          const Vec3 normal = segment.attitude.transpose() * ellipsoid_outward_normal(ellipsoid, vertex.local);
          const BeltPointFrame frame = belt_point_frame(normal, in->direction, out->direction);
          vertex.force = friction_limited_point_force(frame, pull, point.friction_along, point.friction_across);
        } else {
          const BeltEnd& end = k == 0 ? belt.first : belt.last;
          if (end.kind == BeltEnd::Kind::tie) {
            TieWorkspace& tie_work = work.ties[end.tie];
            tie_work.pull += pull;
            if (pull.squaredNorm() > tie_work.strongest.squaredNorm()) tie_work.strongest = pull;
            continue;
          }
          vertex.force = pull; // an anchor takes the whole pull
        }
        const int segment = belt_vertex_segment(belt, v);
        if (segment == reference_frame) continue;
        add_point_force(state.segments[segment], vertex.local, vertex.force);
        state.dissipation_power -= vertex.force.dot(vertex.velocity);
      }
    }
    for (std::size_t t = 0; t < harness.ties.size(); ++t) {
      const TiePoint& tie = harness.ties[t];
      TieWorkspace& tie_work = work.ties[t];
      const SegmentWorkspace& segment = state.segments[tie.segment];
      const Vec3 normal =
          segment.attitude.transpose() * ellipsoid_outward_normal(model.segments[tie.segment].ellipsoids[tie.ellipsoid], tie_work.local);
      tie_work.force = tie_friction_limited_force(tie, normal, tie_work.pull, tie_work.strongest);
      add_point_force(state.segments[tie.segment], tie_work.local, tie_work.force);
      state.dissipation_power -= tie_work.force.dot(tie_work.velocity);
    }
  }
}

} // namespace cvs
