#include "core/contact_forces.hpp"

#include "core/ellipsoid_pair_geometry.hpp"
#include "core/segment_point_loads.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

Vec3 friction_direction_factor(const Vec3& sliding_velocity, double ramp_speed) {
  const double speed = sliding_velocity.norm();
  if (speed >= ramp_speed) return -sliding_velocity / speed;
  // v_t / v* = v_t (2 - |v_t|/V) / V below the ramp speed.
  return -sliding_velocity * (2.0 - speed / ramp_speed) / ramp_speed;
}

namespace {

// The geometry of one contact now, whichever its target: deflection, point, normal (towards the
// segment: the direction of the force on it), whether it touches, and a root measure.
struct ContactGeometry {
  double deflection = 0.0;
  double measure = 0.0;
  bool in_contact = false;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

ContactGeometry contact_geometry(const Model& model, const State& state, int c) {
  const Contact& contact = model.contacts[c];
  const SegmentWorkspace& segment = state.segments[contact.segment];
  const Ellipsoid& ellipsoid = model.segments[contact.segment].ellipsoids[contact.ellipsoid];
  ContactGeometry geometry;
  if (contact.target == Contact::Target::plane) {
    const EllipsoidPlaneDeflection plane = ellipsoid_plane_deflection(state.planes[contact.plane], ellipsoid, segment.attitude,
                                                                      segment.position, contact.contact_point_factor);
    geometry = {plane.deflection, plane.contact_measure, plane.in_contact(), plane.point, state.planes[contact.plane].normal};
    return geometry;
  }
  const SegmentWorkspace& other = state.segments[contact.other_segment];
  const Ellipsoid& other_ellipsoid = model.segments[contact.other_segment].ellipsoids[contact.other_ellipsoid];
  const EllipsoidPairDeflection pair = ellipsoid_pair_deflection(
      segment.position + segment.attitude.transpose() * ellipsoid.center, ellipsoid.orientation * segment.attitude,
      ellipsoid.semi_axes, other.position + other.attitude.transpose() * other_ellipsoid.center,
      other_ellipsoid.orientation * other.attitude, other_ellipsoid.semi_axes);
  // The pair's normal points from this ellipsoid to the other: the force on this one is opposite.
  geometry = {pair.deflection, pair.deflection, pair.in_contact(), pair.point, -pair.normal};
  return geometry;
}

// Velocity of a segment's material point at `point` (reference axes), and the arm from its CG.
Vec3 point_velocity(const SegmentWorkspace& segment, const Vec3& point, Vec3& arm_in_segment) {
  arm_in_segment = segment.attitude * (point - segment.position);
  return segment_point_velocity(segment, arm_in_segment);
}

// The geometry of contact c into its workspace, which it returns.
ContactGeometry store_geometry(const Model& model, State& state, std::size_t c) {
  const ContactGeometry geometry = contact_geometry(model, state, static_cast<int>(c));
  ContactWorkspace& work = state.contacts[c];
  work.deflection = geometry.deflection;
  work.in_contact = geometry.in_contact;
  work.contact_measure = geometry.measure;
  work.point = geometry.point;
  return geometry;
}

} // namespace

void compute_contact_deflections(const Model& model, State& state) {
  for (std::size_t c = 0; c < model.contacts.size(); ++c) store_geometry(model, state, c);
}

void apply_contact_forces(const Model& model, State& state) {
  for (std::size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& contact = model.contacts[c];
    const ContactGeometry geometry = store_geometry(model, state, c);
    ContactWorkspace& work = state.contacts[c];
    work.normal_force = 0.0;
    work.friction_force = 0.0;
    work.force.setZero();
    if (!work.in_contact) continue;
    SegmentWorkspace& segment = state.segments[contact.segment];
    Vec3 arm = Vec3::Zero(), other_arm = Vec3::Zero();
    Vec3 velocity = point_velocity(segment, geometry.point, arm);
    const bool pair = contact.target == Contact::Target::ellipsoid;
    if (pair) velocity -= point_velocity(state.segments[contact.other_segment], geometry.point, other_arm);
    const Vec3& normal = geometry.normal;
    const Vec3 sliding = velocity - velocity.dot(normal) * normal;
    work.normal_force = contact_force(contact.force_deflection, state.contact_histories[c], work.deflection);
    // Surface friction goes with the CVS normal force; the effects' normal forces add after it.
    const double coefficient = evaluate(contact.friction, work.deflection);
    const Vec3 friction = std::abs(work.normal_force) * coefficient * friction_direction_factor(sliding);
    if (!contact.force_terms.empty()) {
      const ContactMotion motion{work.deflection, -velocity.dot(normal), work.normal_force};
      double extra = 0.0;
      for (const ContactForceTerm& term : contact.force_terms) extra += term.force(term.parameters, motion);
      work.normal_force = std::max(0.0, work.normal_force + extra);
    }
    work.friction_force = friction.norm();
    work.force = work.normal_force * normal + friction;
    add_point_force(segment, arm, work.force);
    if (pair) add_point_force(state.segments[contact.other_segment], other_arm, -work.force);
    state.dissipation_power -= work.force.dot(velocity);
  }
}

void accept_contact_step(const Model& model, State& state) {
  compute_contact_deflections(model, state);
  for (std::size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& contact = model.contacts[c];
    const ContactWorkspace& work = state.contacts[c];
    accept_step(state.contact_histories[c], contact.force_deflection,
                contact.has_energy_absorption ? &contact.energy_absorption : nullptr,
                contact.has_permanent_set ? &contact.permanent_set : nullptr,
                work.in_contact ? work.deflection : 0.0);
  }
}

} // namespace cvs
