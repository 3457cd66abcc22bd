#include "core/plane_contact.hpp"

#include <cmath>

namespace cvs {

Vec3 friction_direction_factor(const Vec3& sliding_velocity) {
  const double speed = sliding_velocity.norm();
  if (speed >= friction_ramp_speed) return -sliding_velocity / speed;
  // v_t / v* = v_t (2 - |v_t|/V) / V below the ramp speed.
  return -sliding_velocity * (2.0 - speed / friction_ramp_speed) / friction_ramp_speed;
}

namespace {

EllipsoidPlaneDeflection contact_geometry(const Model& model, const State& state, int c) {
  const PlaneContact& contact = model.plane_contacts[c];
  const SegmentWorkspace& segment = state.segments[contact.segment];
  return ellipsoid_plane_deflection(state.planes[contact.plane], model.segments[contact.segment].ellipsoids[contact.ellipsoid],
                                    segment.attitude, segment.position, contact.contact_point_factor);
}

} // namespace

void compute_contact_deflections(const Model& model, State& state) {
  for (std::size_t c = 0; c < model.plane_contacts.size(); ++c) {
    const EllipsoidPlaneDeflection geometry = contact_geometry(model, state, static_cast<int>(c));
    state.contacts[c].deflection = geometry.deflection;
    state.contacts[c].in_contact = geometry.in_contact();
    state.contacts[c].contact_measure = geometry.contact_measure;
    state.contacts[c].point = geometry.point;
  }
}

void apply_plane_contact_forces(const Model& model, State& state) {
  for (std::size_t c = 0; c < model.plane_contacts.size(); ++c) {
    const PlaneContact& contact = model.plane_contacts[c];
    ContactWorkspace& work = state.contacts[c];
    const EllipsoidPlaneDeflection geometry = contact_geometry(model, state, static_cast<int>(c));
    work.deflection = geometry.deflection;
    work.in_contact = geometry.in_contact();
    work.contact_measure = geometry.contact_measure;
    work.point = geometry.point;
    work.normal_force = 0.0;
    work.friction_force = 0.0;
    work.force.setZero();
    if (!work.in_contact) continue;
    SegmentWorkspace& segment = state.segments[contact.segment];
    const Vec3& normal = state.planes[contact.plane].normal;
    // Velocity of the segment's material point at the contact, reference axes.
    const Vec3 arm = geometry.point_in_segment;
    const Vec3 velocity = segment.attitude.transpose() *
                          (Vec3(segment.velocity.tail<3>()) + Vec3(segment.velocity.head<3>()).cross(arm));
    const Vec3 sliding = velocity - velocity.dot(normal) * normal;
    work.normal_force = contact_force(contact.force_deflection, state.contact_histories[c], work.deflection);
    const double coefficient = evaluate(contact.friction, work.deflection);
    const Vec3 friction = std::abs(work.normal_force) * coefficient * friction_direction_factor(sliding);
    work.friction_force = friction.norm();
    work.force = work.normal_force * normal + friction;
    const Vec3 force_in_segment = segment.attitude * work.force;
    segment.external_force.head<3>() += arm.cross(force_in_segment);
    segment.external_force.tail<3>() += force_in_segment;
    state.dissipation_power -= work.force.dot(velocity);
  }
}

void accept_contact_step(const Model& model, State& state) {
  compute_contact_deflections(model, state);
  for (std::size_t c = 0; c < model.plane_contacts.size(); ++c) {
    const PlaneContact& contact = model.plane_contacts[c];
    const ContactWorkspace& work = state.contacts[c];
    accept_step(state.contact_histories[c], contact.force_deflection,
                contact.has_energy_absorption ? &contact.energy_absorption : nullptr,
                contact.has_permanent_set ? &contact.permanent_set : nullptr,
                work.in_contact ? work.deflection : 0.0);
  }
}

} // namespace cvs
