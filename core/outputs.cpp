#include "core/outputs.hpp"

#include "core/airbag_penetration.hpp"

#include "core/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace cvs {

Energies compute_energies(const Model& model, const State& state) {
  Energies energies;
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    const SegmentWorkspace& segment = state.segments[s];
    energies.kinetic += 0.5 * segment.velocity.dot(segment.spatial_inertia * segment.velocity);
    energies.potential -= model.segments[s].mass * model.gravity.dot(segment.position);
  }
  for (const auto& joint : state.joints) energies.spring += joint.spring_energy;
  energies.dissipated = state.dissipated_energy; // joints and contacts
  energies.external_work = state.external_work;
  return energies;
}

Vec3 point_acceleration(const State& state, int segment_index, const Vec3& point) {
  const SegmentWorkspace& segment = state.segments[segment_index];
  const Vec3 angular_velocity = segment.velocity.head<3>();
  const Vec3 point_velocity = segment.velocity.tail<3>() + angular_velocity.cross(point);
  // Classical acceleration from the spatial one: a_P = a_O + dw/dt x r + w x v_P.
  const Vec3 relative = segment.acceleration.tail<3>() + Vec3(segment.acceleration.head<3>()).cross(point) +
                        angular_velocity.cross(point_velocity);
  return relative + segment.attitude * state.vehicle_acceleration;
}

const std::vector<std::string>& output_components(OutputRequest::Kind kind, JointType joint_type) {
  static const std::vector<std::string> vector4{"x", "y", "z", "r"};
  static const std::vector<std::string> vector3{"x", "y", "z"};
  static const std::vector<std::string> orientation{"yaw", "pitch", "roll"};
  static const std::vector<std::string> ball{"flexure", "azimuth", "torsion", "flexure_rate", "torsion_rate"};
  static const std::vector<std::string> pin{"flexure", "flexure_rate"};
  static const std::vector<std::string> euler{"precession", "nutation", "spin", "precession_rate", "nutation_rate",
                                              "spin_rate"};
  static const std::vector<std::string> none{};
  static const std::vector<std::string> energy{"kinetic", "potential", "spring", "dissipated", "total", "external_work"};
  static const std::vector<std::string> contact{"force", "friction", "x", "y", "z", "deflection"};
  static const std::vector<std::string> potentiometers{"phi", "theta", "theta_plus_phi", "radius"};
  static const std::vector<std::string> airbag{"pressure",          "absolute_pressure", "volume",
                                               "volume_change",     "relative_volume_change", "penetration_volume",
                                               "travel",            "scale",                  "mass_in",
                                               "mass_out",          "full"};
  static const std::vector<std::string> airbag_contact{"force", "x", "y", "z", "area", "depth", "volume", "friction", "normal"};
  static const std::vector<std::string> prescribed_motion{"displacement"};
  static const std::vector<std::string> belt{"force", "force_first", "force_last", "strain", "slip", "slip_travel", "stroke", "points_in_play"};
  static const std::vector<std::string> tie_point{"x", "y", "z", "travel"};
  static const std::vector<std::string> standard_belt{"force", "force_a", "force_b", "strain", "length", "wrap_margin"};
  static const std::vector<std::string> plane_forces{"normal", "tangential", "total", "x", "y", "z"};
  using Kind = OutputRequest::Kind;
  switch (kind) {
    case Kind::segment_position:
    case Kind::segment_velocity:
    case Kind::segment_acceleration:
    case Kind::accelerometer: return vector4;
    case Kind::segment_orientation: return orientation;
    case Kind::segment_angular_velocity:
    case Kind::segment_angular_acceleration:
    case Kind::joint_force:
    case Kind::joint_torque: return vector3;
    case Kind::joint_angle:
      return joint_type == JointType::pin ? pin : joint_type == JointType::euler ? euler : joint_type == JointType::ball ? ball : none;
    case Kind::energy: return energy;
    case Kind::contact: return contact;
    case Kind::relative_orientation: return orientation;
    case Kind::potentiometers: return potentiometers;
    case Kind::airbag: return airbag;
    case Kind::airbag_contact: return airbag_contact;
    case Kind::prescribed_motion: return prescribed_motion;
    case Kind::belt: return belt;
    case Kind::tie_point: return tie_point;
    case Kind::standard_belt: return standard_belt;
    case Kind::plane_forces: return plane_forces;
  }
  return none;
}

namespace {

// The named components of contact, potentiometer and air bag channels, and what each holds.
struct ComponentDescription {
  OutputRequest::Kind kind;
  std::string_view component, text;
};
constexpr ComponentDescription component_descriptions[] = {
    {OutputRequest::Kind::contact, "force", "normal contact force on the segment"},
    {OutputRequest::Kind::contact, "friction", "friction force on the segment, magnitude"},
    {OutputRequest::Kind::contact, "deflection", "deflection of the ellipsoid into the plane"},
    {OutputRequest::Kind::potentiometers, "phi", "angle of the line from the point to the base point, about the base frame's y axis from its z axis"},
    {OutputRequest::Kind::potentiometers, "theta", "theta_plus_phi less phi"},
    {OutputRequest::Kind::potentiometers, "theta_plus_phi", "angle of the segment's z axis about the base frame's y axis from its z axis"},
    {OutputRequest::Kind::airbag, "pressure", "gauge pressure of the bag's gas"},
    {OutputRequest::Kind::airbag, "absolute_pressure", "absolute pressure of the bag's gas"},
    {OutputRequest::Kind::airbag, "volume", "gas volume: the bag ellipsoid's less the bodies pressed into it"},
    {OutputRequest::Kind::airbag, "volume_change", "gas volume less its value at the start"},
    {OutputRequest::Kind::airbag, "relative_volume_change", "gas volume change over the gas volume at the start (an inflating bag: over its full volume)"},
    {OutputRequest::Kind::airbag, "penetration_volume", "volume of the bodies inside the bag ellipsoid"},
    {OutputRequest::Kind::airbag, "scale", "the deploying bag's semi-axes over the full bag's (1 once full)"},
    {OutputRequest::Kind::airbag, "mass_in", "gas delivered by the supply (an inflating bag)"},
    {OutputRequest::Kind::airbag, "mass_out", "gas let out by the vent since full inflation"},
    {OutputRequest::Kind::airbag, "full", "the bag's state: 0 deploying, 1 full"},
    {OutputRequest::Kind::airbag_contact, "force", "pressure force on the body: gauge pressure times contact area"},
    {OutputRequest::Kind::airbag_contact, "area", "contact area of the body on the bag"},
    {OutputRequest::Kind::airbag_contact, "depth", "penetration of the body into the bag"},
    {OutputRequest::Kind::airbag_contact, "volume", "volume of the body inside the bag ellipsoid"},
    {OutputRequest::Kind::airbag_contact, "friction", "friction force of the bag on the body, magnitude"},
    {OutputRequest::Kind::airbag_contact, "normal", "the pressure force (as force): the normal load of a panel or body (Figure 5-4)"},
    {OutputRequest::Kind::belt, "force", "webbing tension at the belt's anchor (its load cell)"},
    {OutputRequest::Kind::belt, "force_first", "webbing tension at the belt's first end"},
    {OutputRequest::Kind::belt, "force_last", "webbing tension at the belt's last end"},
    {OutputRequest::Kind::belt, "strain", "largest strain of the belt's stretches"},
    {OutputRequest::Kind::belt, "slip", "webbing slipped through the belt's points since the start, summed over the points"},
    {OutputRequest::Kind::belt, "slip_travel", "webbing slipped through the belt's points either way since the start (every slip counted), summed over the points"},
    {OutputRequest::Kind::belt, "stroke", "stroke of the belt's force limiters"},
    {OutputRequest::Kind::belt, "points_in_play", "points of the belt lying on their surfaces"},
    {OutputRequest::Kind::plane_forces, "normal", "sum of the contacts' normal forces on the segments, along the plane's normal"},
    {OutputRequest::Kind::plane_forces, "tangential", "magnitude of the contacts' summed force along the plane"},
    {OutputRequest::Kind::plane_forces, "total", "magnitude of the contacts' summed force on the segments"},
    {OutputRequest::Kind::tie_point, "travel", "path the tie point has slid on its segment's surface since the start"},
    {OutputRequest::Kind::energy, "external_work", "work of the vehicle on the segments since the start, which the total's change equals (core/external_work)"},
    {OutputRequest::Kind::standard_belt, "force", "webbing tension at anchor A (its load cell)"},
    {OutputRequest::Kind::standard_belt, "force_a", "webbing tension of side A"},
    {OutputRequest::Kind::standard_belt, "force_b", "webbing tension of side B"},
    {OutputRequest::Kind::standard_belt, "strain", "largest strain of the belt's sides"},
    {OutputRequest::Kind::standard_belt, "length", "length of the belt from anchor A over the body to anchor B"},
    {OutputRequest::Kind::standard_belt, "wrap_margin", "how far the fixed point lies inside the arc between the tangent points, angle on the section's unit circle (negative: the belt has lost its path)"},
};

std::string describe(const OutputRequest& request, const std::string& component) {
  using Kind = OutputRequest::Kind;
  for (const auto& entry : component_descriptions)
    if (entry.kind == request.kind && entry.component == component) return std::string(entry.text);
  switch (request.kind) {
    case Kind::segment_position: return "position " + component + ", reference axes";
    case Kind::segment_velocity: return "velocity " + component + " relative to the reference, reference axes";
    case Kind::segment_acceleration:
      return "inertial acceleration " + component + (request.in_segment_axes ? ", segment axes" : ", reference axes");
    case Kind::accelerometer: return "accelerometer " + component + ", sensor axes";
    case Kind::segment_orientation: return component + " of the segment axes";
    case Kind::segment_angular_velocity: return "angular velocity " + component;
    case Kind::segment_angular_acceleration: return "angular acceleration " + component;
    case Kind::joint_angle:
      return component.ends_with("_rate") ? "joint angle rate, " + component : "joint angle, " + component;
    case Kind::joint_force: return "force of the proximal segment on the distal one, reference axes, " + component;
    case Kind::joint_torque: return "torque on the proximal segment about the joint, reference axes, " + component;
    case Kind::energy: return component + " energy";
    case Kind::contact: return "contact force on the segment, reference axes, " + component;
    case Kind::relative_orientation: return component + " of the segment axes against a frame of another segment";
    case Kind::potentiometers: return "distance from the base point to the point";
    case Kind::airbag: return "translation of the bag along its travel line from the start";
    case Kind::airbag_contact: return "pressure and friction force on the body, reference axes, " + component;
    case Kind::prescribed_motion: return "prescribed displacement along the motion's direction";
    case Kind::belt: return "belt " + component;
    case Kind::tie_point: return "tie point position " + component + ", reference axes";
    case Kind::standard_belt: return "standard belt " + component;
    case Kind::plane_forces: return "summed contact force on the segments, reference axes, " + component;
  }
  return component;
}

double component_of(const Vec3& v, int component) { return component == 3 ? v.norm() : v[component]; }

// Attitude of the frame a relative output is measured against: F D_other (D = I for the reference).
Mat3 base_attitude(const State& state, const OutputRequest& request) {
  if (request.relative_segment == reference_frame) return request.relative_frame;
  return request.relative_frame * state.segments[request.relative_segment].attitude;
}

Vec3 base_position(const State& state, const OutputRequest& request) {
  if (request.relative_segment == reference_frame) return request.relative_point;
  const SegmentWorkspace& base = state.segments[request.relative_segment];
  return base.position + base.attitude.transpose() * request.relative_point;
}

// x_segment = C x_base: the segment's attitude against the base frame.
Mat3 relative_attitude(const State& state, const OutputRequest& request) {
  return state.segments[request.segment].attitude * base_attitude(state, request).transpose();
}

} // namespace

OutputRecorder::OutputRecorder(const Model& model, Results& results)
    : results_(results), sensor_record_of_request_(model.outputs.size(), -1) {
  for (int r = 0; r < static_cast<int>(model.outputs.size()); ++r) {
    const OutputRequest& request = model.outputs[r];
    const JointType joint_type = request.joint >= 0 ? model.joints[request.joint].type : JointType::ball;
    const auto& names = output_components(request.kind, joint_type);
    if (!request.channel_names.empty() && request.channel_names.size() != request.components.size())
      throw std::invalid_argument("output " + request.name + ": one channel name per component is needed");
    for (std::size_t k = 0; k < request.components.size(); ++k) {
      const std::string& component = request.components[k];
      const auto found = std::find(names.begin(), names.end(), component);
      if (found == names.end()) throw std::invalid_argument("output " + request.name + ": no component " + component);
      Channel channel;
      channel.name = request.channel_names.empty() ? request.name + "." + component : request.channel_names[k];
      channel.unit = request.unit;
      channel.description = describe(request, component);
      if (request.segment >= 0) channel.source = "segment " + model.segments[request.segment].name;
      if (request.joint >= 0) channel.source = "joint " + model.joints[request.joint].name;
      if (request.kind == OutputRequest::Kind::energy) channel.source = "system";
      if (request.contact >= 0 && request.kind == OutputRequest::Kind::contact)
        channel.source = "contact " + model.contacts[request.contact].name;
      if (request.airbag >= 0) {
        const Airbag& bag = model.airbags[request.airbag];
        channel.source = "air bag " + bag.name;
        if (request.contact >= 0) channel.source += ", contact " + bag.contacts[request.contact].name;
      }
      if (request.plane >= 0) channel.source = "plane " + model.planes[request.plane].name;
      if (request.harness >= 0) {
        const Harness& harness = model.harnesses[request.harness];
        channel.source = "harness " + harness.name;
        if (request.belt >= 0) channel.source += ", belt " + harness.belts[request.belt].name;
        if (request.tie >= 0) channel.source += ", tie point " + harness.ties[request.tie].name;
      }
      if (request.standard_belt >= 0) channel.source = "standard belt " + model.standard_belts[request.standard_belt].name;
      if (request.motion >= 0)
        channel.source = "segment " + model.segments[model.prescribed_motions[request.motion].segment].name;
      sources_.push_back({r, static_cast<int>(found - names.begin()), static_cast<int>(results.channels.size())});
      if (request.kind == OutputRequest::Kind::accelerometer) {
        if (sensor_record_of_request_[r] < 0) {
          sensor_record_of_request_[r] = static_cast<int>(results.sensor_records.size());
          results.sensor_records.push_back({r, {}, {}, {}});
        }
        SensorRecord& record = results.sensor_records[sensor_record_of_request_[r]];
        record.channels.push_back(static_cast<int>(results.channels.size()));
        record.components.push_back(static_cast<int>(found - names.begin()));
      }
      results.channels.push_back(std::move(channel));
    }
  }
}

void OutputRecorder::record(const Model& model, const State& state, double time) {
  using Kind = OutputRequest::Kind;
  results_.time.push_back(time);
  for (std::size_t r = 0; r < model.outputs.size(); ++r) {
    const OutputRequest& request = model.outputs[r];
    if (const int index = sensor_record_of_request_[r]; index >= 0) {
      const Vec3 acceleration = point_acceleration(state, request.segment, request.point);
      results_.sensor_records[index].rigid_acceleration.push_back({acceleration.x(), acceleration.y(), acceleration.z()});
    }
  }
  Energies energies;
  bool energies_ready = false;
  for (const Source& source : sources_) {
    const OutputRequest& request = model.outputs[source.request];
    double value = 0.0;
    const int c = source.component;
    switch (request.kind) {
      case Kind::segment_position: {
        const SegmentWorkspace& segment = state.segments[request.segment];
        value = component_of(segment.position + segment.attitude.transpose() * request.point, c);
        break;
      }
      case Kind::segment_velocity: {
        const SegmentWorkspace& segment = state.segments[request.segment];
        const Vec3 velocity = segment.velocity.tail<3>() + Vec3(segment.velocity.head<3>()).cross(request.point);
        value = component_of(segment.attitude.transpose() * velocity, c);
        break;
      }
      case Kind::segment_acceleration: {
        const Vec3 acceleration = point_acceleration(state, request.segment, request.point);
        value = component_of(request.in_segment_axes ? acceleration : Vec3(state.segments[request.segment].attitude.transpose() * acceleration), c);
        break;
      }
      case Kind::accelerometer:
        value = component_of(request.sensor_axes * point_acceleration(state, request.segment, request.point), c);
        break;
      case Kind::segment_orientation:
        value = ypr_angles(state.segments[request.segment].attitude)[c];
        break;
      case Kind::segment_angular_velocity:
      case Kind::segment_angular_acceleration: {
        const SegmentWorkspace& segment = state.segments[request.segment];
        const Vec3 body = request.kind == Kind::segment_angular_velocity ? Vec3(segment.velocity.head<3>())
                                                                         : Vec3(segment.acceleration.head<3>());
        value = component_of(request.in_segment_axes ? body : Vec3(segment.attitude.transpose() * body), c);
        break;
      }
      case Kind::joint_angle: {
        const Joint& joint = model.joints[request.joint];
        const JointWorkspace& work = state.joints[request.joint];
        // Angles first, then the rates of the spring axes (ball: flexure and CVS torsion rate).
        const int angle_count = joint.type == JointType::pin ? 1 : 3;
        if (c < angle_count)
          value = work.angles[c];
        else
          value = work.spring_rates[joint.type == JointType::ball ? 2 * (c - angle_count) : c - angle_count];
        if (joint.type == JointType::pin && joint.proximal_is_child) value = -value;
        break;
      }
      case Kind::joint_force:
      case Kind::joint_torque: {
        const Joint& joint = model.joints[request.joint];
        const JointWorkspace& work = state.joints[request.joint];
        const Mat3& to_reference = state.segments[joint.child].attitude;
        const Vec3 force_on_child = work.reaction.tail<3>();
        // CVS prints the force of the proximal segment on the distal one and the torque on the
        // proximal one about the joint point (report Appendix B).
        Vec3 vector;
        if (request.kind == Kind::joint_force) {
          vector = to_reference.transpose() * force_on_child;
        } else {
          const Vec3 moment_on_child = work.reaction.head<3>() - joint.location_in_child.cross(force_on_child);
          vector = -(to_reference.transpose() * moment_on_child);
        }
        if (joint.proximal_is_child) vector = -vector;
        value = vector[c];
        break;
      }
      case Kind::contact: {
        const ContactWorkspace& contact = state.contacts[request.contact];
        const double values[] = {contact.normal_force, contact.friction_force, contact.force.x(),
                                 contact.force.y(), contact.force.z(), contact.deflection};
        value = values[c];
        break;
      }
      case Kind::relative_orientation:
        value = ypr_angles(relative_attitude(state, request))[c];
        break;
      case Kind::potentiometers: {
        // Report Figure 2-23: rotary potentiometers at a base point on the pendulum and at the
        // head CG joined by a telescoping radius; theta + phi is the head's rotation.
        const Mat3 base = base_attitude(state, request);
        const Vec3 base_point = base_position(state, request);
        const SegmentWorkspace& segment = state.segments[request.segment];
        // The line from the point back to the base point, so that at rest it runs along the
        // segment's z axis (the neck axis, towards the torso) as theta + phi's reference does.
        const Vec3 line = base * (base_point - (segment.position + segment.attitude.transpose() * request.point));
        const double phi = std::atan2(line.x(), line.z());
        // The segment's z axis (the neck axis) in the base frame, its angle about the base y
        // axis: the rotation in the rig's plane whatever the segment's yaw about its own axis.
        const Vec3 axis = relative_attitude(state, request).row(2).transpose();
        const double rotation = std::atan2(axis.x(), axis.z());
        const double values[] = {phi, rotation - phi, rotation, line.norm()};
        value = values[c];
        break;
      }
      // Air bags in a dynamic run (core/airbag_forces); the quasi-static analysis records its own.
      case Kind::airbag: {
        const AirbagWorkspace& bag = state.airbags[request.airbag];
        const double gas_volume = bag.gas_volume;
        const Vec3 axis = model.airbags[request.airbag].orientation.row(0).transpose();
        // An inflating bag starts with no gas: its change is taken over the full bag's volume.
        const double start_volume = bag.start_gas_volume > 0.0 ? bag.start_gas_volume
                                                               : ellipsoid_volume(model.airbags[request.airbag].semi_axes);
        const double values[] = {bag.gauge_pressure,
                                 bag.absolute_pressure,
                                 gas_volume,
                                 gas_volume - bag.start_gas_volume,
                                 (gas_volume - bag.start_gas_volume) / start_volume,
                                 bag.penetration_volume,
                                 (bag.center - bag.start_center).dot(axis),
                                 bag.scale,
                                 model.airbags[request.airbag].inflating ? bag.delivered_mass : 0.0,
                                 bag.vented_mass,
                                 bag.full ? 1.0 : 0.0};
        value = values[c];
        break;
      }
      case Kind::airbag_contact: {
        const AirbagWorkspace& bag = state.airbags[request.airbag];
        const BagPenetration& penetration = bag.contacts[request.contact];
        const Vec3& pressure_force = bag.contact_forces[request.contact];
        const Vec3 force = pressure_force + bag.friction_forces[request.contact];
        const bool touching = penetration.in_contact();
        const double values[] = {pressure_force.norm(),
                                 force.x(),
                                 force.y(),
                                 force.z(),
                                 touching ? penetration.area : 0.0,
                                 penetration.depth,
                                 touching ? penetration.volume : 0.0,
                                 bag.friction_forces[request.contact].norm(),
                                 pressure_force.norm()};
        value = values[c];
        break;
      }
      // Prescribed motions drive the quasi-static analysis only (the loader refuses them in a dynamic one).
      case Kind::prescribed_motion: value = std::numeric_limits<double>::quiet_NaN(); break;
      case Kind::belt: {
        const HarnessBelt& belt = model.harnesses[request.harness].belts[request.belt];
        const BeltWorkspace& work = state.harnesses[request.harness].belts[request.belt];
        double strain = 0.0, slip = 0.0, slip_travel = 0.0;
        for (std::size_t k = 0; k + 1 < work.play.size(); ++k) strain = std::max(strain, work.stretches[work.play[k]].strain);
        for (std::size_t v = 1; v + 1 < work.vertices.size(); ++v) {
          slip += std::abs(work.vertices[v].net_slip);
          slip_travel += work.vertices[v].slip_travel;
        }
        const bool first_is_anchor = belt.first.kind == BeltEnd::Kind::anchor;
        const double values[] = {first_is_anchor ? work.end_force[0] : work.end_force[1],
                                 work.end_force[0],
                                 work.end_force[1],
                                 strain,
                                 slip,
                                 slip_travel,
                                 work.stroke[0] + work.stroke[1],
                                 static_cast<double>(work.play.size()) - 2.0};
        value = values[c];
        break;
      }
      case Kind::plane_forces: {
        // Sums the contacts with this plane: their forces on the segments, split on its normal.
        Vec3 total = Vec3::Zero();
        for (std::size_t k = 0; k < model.contacts.size(); ++k)
          if (model.contacts[k].target == Contact::Target::plane && model.contacts[k].plane == request.plane)
            total += state.contacts[k].force;
        const Vec3& normal = state.planes[request.plane].normal;
        const double normal_part = total.dot(normal);
        const double values[] = {normal_part, (total - normal_part * normal).norm(), total.norm(),
                                 total.x(), total.y(), total.z()};
        value = values[c];
        break;
      }
      case Kind::tie_point: {
        const TieWorkspace& tie = state.harnesses[request.harness].ties[request.tie];
        value = c < 3 ? tie.position[c] : tie.travel;
        break;
      }
      case Kind::standard_belt: {
        const StandardBeltWorkspace& belt = state.standard_belts[request.standard_belt];
        const double values[] = {belt.force[0], belt.force[0], belt.force[1], std::max(belt.strain[0], belt.strain[1]),
                                 belt.side_length[0] + belt.side_length[1], belt.wrap_margin};
        value = values[c];
        break;
      }
      case Kind::energy: {
        if (!energies_ready) {
          energies = compute_energies(model, state);
          energies_ready = true;
        }
        const double values[] = {energies.kinetic, energies.potential, energies.spring, energies.dissipated, energies.total(),
                                 energies.external_work};
        value = values[c];
        break;
      }
    }
    results_.channels[source.channel].values.push_back(value * request.scale);
  }
}

void OutputRecorder::finish(const Model& model) { apply_sensor_terms(model, results_); }

bool any_output_needs_dynamics(const Model& model) {
  return std::any_of(model.outputs.begin(), model.outputs.end(),
                     [](const OutputRequest& request) { return output_needs_dynamics(request.kind); });
}

bool output_needs_dynamics(OutputRequest::Kind kind) {
  using Kind = OutputRequest::Kind;
  switch (kind) {
    case Kind::segment_position:
    case Kind::segment_velocity:
    case Kind::segment_orientation:
    case Kind::segment_angular_velocity:
    case Kind::relative_orientation:
    case Kind::potentiometers: return false;
    default: return true;
  }
}

void apply_sensor_terms(const Model& model, Results& results) {
  std::vector<Vec3> record;
  for (const SensorRecord& sensor : results.sensor_records) {
    const OutputRequest& request = model.outputs.at(sensor.request);
    record.assign(sensor.rigid_acceleration.size(), Vec3::Zero());
    for (std::size_t k = 0; k < record.size(); ++k)
      record[k] = request.sensor_axes *
                  Vec3(sensor.rigid_acceleration[k][0], sensor.rigid_acceleration[k][1], sensor.rigid_acceleration[k][2]);
    for (const SensorTerm& term : request.sensor_terms) term.apply(term.parameters, results.time, record);
    for (std::size_t i = 0; i < sensor.channels.size(); ++i) {
      Channel& channel = results.channels[sensor.channels[i]];
      for (std::size_t k = 0; k < record.size() && k < channel.values.size(); ++k)
        channel.values[k] = component_of(record[k], sensor.components[i]) * request.scale;
    }
  }
}

} // namespace cvs
