#include "core/airbag_forces.hpp"

#include "core/airbag_deployment.hpp"
#include "core/airbag_penetration.hpp"
#include "core/contact_forces.hpp"
#include "core/segment_point_loads.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

namespace {

// A segment's ellipsoid where it is now.
PlacedEllipsoid placed_body(const Model& model, const State& state, const AirbagContact& contact) {
  const SegmentWorkspace& segment = state.segments[contact.segment];
  return placed_ellipsoid(model.segments[contact.segment].ellipsoids[contact.ellipsoid], segment.position, segment.attitude);
}

// The gas at ambient pressure and the supply's temperature, kg/m^3 (the vent's orifice density).
double ambient_density(const Airbag& bag) {
  return bag.supply.ambient_pressure / (bag.supply.gas_constant * bag.supply.temperature);
}


// How fast a point of a contact's body moves (planes and panels are fixed in the vehicle).
Vec3 contact_point_velocity(const State& state, const AirbagContact& contact, const Vec3& point) {
  if (contact.target != AirbagContact::Target::ellipsoid) return Vec3::Zero();
  const SegmentWorkspace& segment = state.segments[contact.segment];
  return segment_point_velocity(segment, segment.attitude * (point - segment.position));
}

// How fast a point of the bag moves: with its body, or not at all.
Vec3 bag_point_velocity(const State& state, const Airbag& bag, const Vec3& point) {
  if (bag.body_segment < 0) return Vec3::Zero();
  const SegmentWorkspace& body = state.segments[bag.body_segment];
  return segment_point_velocity(body, body.attitude * (point - body.position));
}

// The bag's size and place for `volume` (deploying) or full, and what the bodies press into it.
void place_bag(const Model& model, State& state, const Airbag& bag, AirbagWorkspace& work, bool deploying, double volume) {
  if (deploying) {
    const DeploymentGeometry geometry =
        deployment_geometry(bag.semi_axes, bag.orientation.row(0).transpose(), bag.deployment_point, volume);
    work.scale = geometry.scale;
    work.semi_axes = geometry.semi_axes;
    work.center = geometry.center;
    work.orientation = bag.orientation;
  } else if (bag.body_segment >= 0 && work.full) {
    // The full bag goes where its body is.
    const SegmentWorkspace& body = state.segments[bag.body_segment];
    work.scale = 1.0;
    work.semi_axes = bag.semi_axes;
    work.center = body.position;
    work.orientation = body.attitude;
  } else {
    work.scale = 1.0;
    work.semi_axes = bag.semi_axes;
    work.center = full_bag_start_center(bag);
    work.orientation = bag.orientation;
  }
  const PlacedEllipsoid placed{work.center, work.orientation, work.semi_axes};
  work.penetration_volume = 0.0;
  // Before any gas arrives the bag is a point: nothing presses into it (depth 0).
  if (!(work.scale > 0.0)) {
    for (BagPenetration& penetration : work.contacts) penetration = BagPenetration{};
    return;
  }
  for (std::size_t c = 0; c < bag.contacts.size(); ++c) {
    const AirbagContact& contact = bag.contacts[c];
    if (contact.target == AirbagContact::Target::plane) {
      const PlaneGeometry& plane = state.planes[contact.plane];
      work.contacts[c] = plane_bag_penetration(placed, plane.origin, plane.normal, bag.lens);
    } else if (contact.target == AirbagContact::Target::panel) {
      work.contacts[c] = ellipsoid_bag_penetration(placed, placed_panel(contact), bag.lens);
    } else {
      work.contacts[c] = ellipsoid_bag_penetration(placed, placed_body(model, state, contact), bag.lens);
    }
    if (work.contacts[c].in_contact()) work.penetration_volume += work.contacts[c].volume;
  }
}

} // namespace

void compute_airbags(const Model& model, State& state) {
  for (std::size_t b = 0; b < model.airbags.size(); ++b) {
    const Airbag& bag = model.airbags[b];
    AirbagWorkspace& work = state.airbags[b];
    if (bag.inflating) {
      const GasSupplyState gas = gas_supply_state(bag.supply, state.time);
      work.delivered_volume = gas.delivered_volume;
      work.delivered_mass = gas.delivered_mass;
    }
    const bool deploying = bag.inflating && !work.full;
    if (deploying && bag.accommodate_penetration_during_deployment) {
      // ATB V.3: the bag encloses its gas and what the bodies press in at its own size, a fixed
      // point in that volume (ATB lags it by a step), from the last accepted step's.
      double pressed = work.accommodated_volume;
      const double tolerance = 1e-12 * ellipsoid_volume(bag.semi_axes);
      for (int iteration = 0; iteration < 50; ++iteration) {
        place_bag(model, state, bag, work, true, work.delivered_volume + pressed);
        const bool settled = std::abs(work.penetration_volume - pressed) <= tolerance;
        pressed = work.penetration_volume;
        if (settled) break;
      }
    } else {
      place_bag(model, state, bag, work, deploying, work.delivered_volume);
    }
    // The pressure: none while deploying; the full bag's gas compressed into what is left.
    const double volume = ellipsoid_volume(work.semi_axes);
    work.gas_volume = volume - gas_compressing_volume(bag, work.penetration_volume, volume);
    work.absolute_pressure = bag.ambient_pressure;
    if (work.full) {
      const double gas = work.delivered_mass - work.vented_mass;
      work.absolute_pressure = full_bag_pressure(bag.ambient_pressure, std::max(gas, 0.0), work.specific_volume,
                                                 std::max(work.gas_volume, 1e-12), bag.polytropic_exponent);
    }
    work.gauge_pressure = std::max(0.0, work.absolute_pressure - bag.ambient_pressure);
    for (std::size_t c = 0; c < bag.contacts.size(); ++c) {
      const BagPenetration& penetration = work.contacts[c];
      const bool pressed = penetration.in_contact() && work.gauge_pressure > 0.0;
      const double area = bag.contacts[c].area_factor * penetration.area;
      work.contact_forces[c] = pressed ? Vec3(work.gauge_pressure * area * penetration.direction) : Vec3::Zero();
      work.friction_forces[c] = Vec3::Zero();
      if (!pressed || bag.friction <= 0.0) continue;
      // The fabric's friction (ATB VSCS) against the slip of the body over the bag at its
      // deepest point: mu p A, ramped to full at 10 in/s (ATB BGG). Planes and panels do not move.
      Vec3 slip = contact_point_velocity(state, bag.contacts[c], penetration.body_point) -
                  bag_point_velocity(state, bag, penetration.bag_point);
      slip -= slip.dot(penetration.direction) * penetration.direction;
      work.friction_forces[c] =
          bag.friction * work.gauge_pressure * area * friction_direction_factor(slip, airbag_friction_ramp_speed);
    }
  }
}

void apply_airbag_forces(const Model& model, State& state) {
  if (model.airbags.empty()) return;
  compute_airbags(model, state);
  for (std::size_t b = 0; b < model.airbags.size(); ++b) {
    const Airbag& bag = model.airbags[b];
    const AirbagWorkspace& work = state.airbags[b];
    SegmentWorkspace* body = bag.body_segment >= 0 ? &state.segments[bag.body_segment] : nullptr;
    if (body && !work.full) {
      // Deploying: the vehicle holds the bag's body where the full bag will be, against its
      // weight and the vehicle's deceleration (its net force zero, at rest in the vehicle).
      const Vec3 apparent_gravity = model.gravity - state.vehicle_acceleration;
      body->external_force.tail<3>() -= model.segments[bag.body_segment].mass * (body->attitude * apparent_gravity);
      continue;
    }
    bool touches_panel = false;
    for (std::size_t c = 0; c < bag.contacts.size(); ++c) {
      const AirbagContact& contact = bag.contacts[c];
      const BagPenetration& penetration = work.contacts[c];
      if (contact.target == AirbagContact::Target::panel && penetration.in_contact()) touches_panel = true;
      if (work.gauge_pressure <= 0.0 || !penetration.in_contact()) continue;
      // On the body at its point deepest in the bag; the bag's body (or the vehicle) takes the
      // reaction at the bag's point deepest in the body.
      const Vec3 force = work.contact_forces[c] + work.friction_forces[c];
      Vec3 velocity = Vec3::Zero();
      if (contact.target == AirbagContact::Target::ellipsoid) {
        SegmentWorkspace& segment = state.segments[contact.segment];
        const Vec3 local = segment.attitude * (penetration.body_point - segment.position);
        add_point_force(segment, local, force);
        velocity = segment_point_velocity(segment, local);
      }
      if (body) {
        const Vec3 local = body->attitude * (penetration.bag_point - body->position);
        add_point_force(*body, local, -force);
        velocity -= segment_point_velocity(*body, local);
      }
      state.dissipation_power -= force.dot(velocity);
    }
    // The tie spring pulls the bag's -x end back to its anchor while no panel holds the bag.
    if (body && bag.tie_stiffness > 0.0 && !touches_panel) {
      const Vec3 end(-bag.semi_axes.x(), 0.0, 0.0);
      add_point_force(*body, end, -bag.tie_stiffness * (segment_point_position(*body, end) - tie_anchor(bag)));
    }
  }
}

double airbag_inflation_root(const Model& model, const State& state, int b) {
  const Airbag& bag = model.airbags[b];
  const AirbagWorkspace& work = state.airbags[b];
  if (!bag.inflating || work.full) return -1.0;
  const double pressed = bag.accommodate_penetration_during_deployment ? work.penetration_volume : 0.0;
  return (work.delivered_volume + pressed) / ellipsoid_volume(bag.semi_axes) - 1.0;
}

void fill_airbag(const Model& model, State& state, int b, double time) {
  AirbagWorkspace& work = state.airbags[b];
  const GasSupplyState gas = gas_supply_state(model.airbags[b].supply, time);
  work.full = true;
  work.full_time = time;
  work.specific_volume = gas.delivered_volume / gas.delivered_mass;
  work.vented_mass = 0.0;
}

void initialize_airbags(const Model& model, State& state) {
  compute_airbags(model, state);
  for (std::size_t b = 0; b < model.airbags.size(); ++b) {
    const Airbag& bag = model.airbags[b];
    if (bag.inflating) continue;
    // A pre-inflated bag is full from the start at its initial pressure: a unit of gas whose
    // ambient volume makes it so.
    AirbagWorkspace& work = state.airbags[b];
    const double free_volume = work.gas_volume;
    work.full = true;
    work.full_time = 0.0;
    work.delivered_mass = 1.0;
    work.specific_volume = free_volume * std::pow((bag.ambient_pressure + bag.initial_gauge_pressure) / bag.ambient_pressure,
                                                  1.0 / bag.polytropic_exponent);
  }
  compute_airbags(model, state);
  for (AirbagWorkspace& work : state.airbags) {
    work.start_gas_volume = work.gas_volume;
    work.start_center = work.center;
  }
}

void accept_airbag_step(const Model& model, State& state, double interval) {
  for (std::size_t b = 0; b < model.airbags.size(); ++b) {
    const Airbag& bag = model.airbags[b];
    AirbagWorkspace& work = state.airbags[b];
    if (!work.full) {
      work.accommodated_volume = work.penetration_volume;
      continue;
    }
    if (bag.inflating) work.vented_mass += interval * vent_mass_rate(bag.vent, work.gauge_pressure, ambient_density(bag));
  }
}

} // namespace cvs
