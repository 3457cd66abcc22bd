#include "core/airbag_body.hpp"

#include "core/airbag_penetration.hpp"

namespace cvs {

namespace {

constexpr double air_gas_constant = 287.05; // J/(kg K)
constexpr double room_temperature = 293.15; // K

} // namespace

double airbag_gas_mass(const Airbag& bag) {
  if (bag.inflating) {
    const GasSupply& supply = bag.supply;
    return (supply.ambient_pressure + supply.supply_gauge_pressure) * supply.cylinder_volume /
           (supply.gas_constant * supply.temperature);
  }
  return (bag.ambient_pressure + bag.initial_gauge_pressure) * ellipsoid_volume(bag.semi_axes) /
         (air_gas_constant * room_temperature);
}

void add_airbag_body(Model& model, int b) {
  Airbag& bag = model.airbags[b];
  const double gas = airbag_gas_mass(bag), fabric = bag.mass;
  const Vec3& axes = bag.semi_axes;
  const Vec3 squares = axes.cwiseProduct(axes);
  const double per_mass = (gas + 5.0 / 3.0 * fabric) / 5.0;
  Segment body;
  body.name = bag.name + "_body";
  body.mass = gas + fabric;
  body.principal_moments = per_mass * Vec3(squares.y() + squares.z(), squares.x() + squares.z(), squares.x() + squares.y());
  Joint joint;
  joint.name = bag.name + "_free";
  joint.type = JointType::free;
  joint.parent = reference_frame;
  joint.child = static_cast<int>(model.segments.size());
  JointInitialState start;
  start.position = full_bag_start_center(bag);
  start.relative_rotation = bag.orientation;
  bag.body_segment = joint.child;
  model.segments.push_back(body);
  model.joints.push_back(joint);
  model.initial_state.push_back(start);
}

} // namespace cvs
