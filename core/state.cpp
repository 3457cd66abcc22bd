#include "core/state.hpp"

#include "core/belt_geometry.hpp"

#include <Eigen/Geometry>

namespace cvs {

int position_count_of(JointType type) {
  switch (type) {
    case JointType::free: return 7;
    case JointType::ball: return 4;
    case JointType::pin: return 1;
    case JointType::euler: return 3;
  }
  return 0;
}

int velocity_count_of(JointType type) {
  switch (type) {
    case JointType::free: return 6;
    case JointType::ball: return 3;
    case JointType::pin: return 1;
    case JointType::euler: return 3;
  }
  return 0;
}

namespace {
// Quaternion (w, x, y, z) of the rotation whose matrix has the child axes as columns.
Eigen::Vector4d quaternion_of_axes(const Mat3& columns_are_child_axes) {
  const Eigen::Quaterniond q(columns_are_child_axes);
  return {q.w(), q.x(), q.y(), q.z()};
}
} // namespace

State make_state(const Model& model) {
  State state;
  const int joint_count = static_cast<int>(model.joints.size());
  state.layout.resize(joint_count);
  int position_offset = 0, velocity_offset = 0;
  for (int j = 0; j < joint_count; ++j) {
    JointLayout& layout = state.layout[j];
    layout.position_offset = position_offset;
    layout.position_count = position_count_of(model.joints[j].type);
    layout.velocity_offset = velocity_offset;
    layout.velocity_count = velocity_count_of(model.joints[j].type);
    position_offset += layout.position_count;
    velocity_offset += layout.velocity_count;
  }
  state.position_size = position_offset;
  state.velocity_size = velocity_offset;
  state.positions = Eigen::VectorXd::Zero(position_offset);
  state.velocities = Eigen::VectorXd::Zero(velocity_offset);
  state.position_derivatives = Eigen::VectorXd::Zero(position_offset);
  state.accelerations = Eigen::VectorXd::Zero(velocity_offset);
  state.locked.assign(joint_count, {false, false, false});
  state.joints.resize(joint_count);
  state.segments.resize(model.segments.size());
  for (std::size_t s = 0; s < model.segments.size(); ++s)
    state.segments[s].spatial_inertia = spatial_inertia_at_cg(model.segments[s].mass, model.segments[s].inertia);

  for (const Plane& plane : model.planes)
    state.planes.push_back(plane_from_points(plane.corner_1, plane.corner_2, plane.corner_3));
  state.contacts.resize(model.contacts.size());
  state.contact_histories.resize(model.contacts.size());
  state.harnesses.resize(model.harnesses.size());
  for (std::size_t h = 0; h < model.harnesses.size(); ++h) {
    const Harness& harness = model.harnesses[h];
    HarnessWorkspace& work = state.harnesses[h];
    // Points and ties start on their surfaces; core/harness_rebalance settles them at t = 0.
    work.ties.resize(harness.ties.size());
    for (std::size_t t = 0; t < harness.ties.size(); ++t) {
      const TiePoint& tie = harness.ties[t];
      work.ties[t].local = project_onto_ellipsoid(model.segments[tie.segment].ellipsoids[tie.ellipsoid], tie.position);
      work.ties[t].initial_local = work.ties[t].local;
    }
    work.belts.resize(harness.belts.size());
    for (std::size_t b = 0; b < harness.belts.size(); ++b) {
      const HarnessBelt& belt = harness.belts[b];
      BeltWorkspace& belt_work = work.belts[b];
      const std::size_t count = belt.points.size() + 2;
      belt_work.vertices.resize(count);
      belt_work.stretches.resize(count);
      belt_work.vertices.front().local = belt.first.position;
      belt_work.vertices.back().local = belt.last.position;
      for (std::size_t p = 0; p < belt.points.size(); ++p) {
        const BeltPoint& point = belt.points[p];
        belt_work.vertices[p + 1].local =
            project_onto_ellipsoid(model.segments[point.segment].ellipsoids[point.ellipsoid], point.position);
      }
      belt_work.play.reserve(count);
      for (std::size_t v = 0; v < count; ++v) belt_work.play.push_back(static_cast<int>(v));
      for (auto* scratch : {&belt_work.lower, &belt_work.diagonal, &belt_work.upper, &belt_work.right, &belt_work.slip,
                            &belt_work.previous_reference})
        scratch->assign(count, 0.0);
      belt_work.sliding.assign(count, 0);
    }
  }
  // Air bags of a dynamic run (core/airbag_forces): their contacts' workspaces, sized once.
  state.airbags.resize(model.airbags.size());
  for (std::size_t b = 0; b < model.airbags.size(); ++b) {
    state.airbags[b].contacts.resize(model.airbags[b].contacts.size());
    state.airbags[b].contact_forces.assign(model.airbags[b].contacts.size(), Vec3::Zero());
    state.airbags[b].friction_forces.assign(model.airbags[b].contacts.size(), Vec3::Zero());
  }
  // Standard belts: C on its ellipsoid, in the ellipsoid's axes; the reference lengths at t = 0
  // (core/standard_belt_forces).
  state.standard_belts.resize(model.standard_belts.size());
  for (std::size_t b = 0; b < model.standard_belts.size(); ++b) {
    const StandardBelt& belt = model.standard_belts[b];
    const Ellipsoid& ellipsoid = model.segments[belt.segment].ellipsoids[belt.ellipsoid];
    state.standard_belts[b].fixed_point =
        ellipsoid.orientation * (project_onto_ellipsoid(ellipsoid, belt.fixed_point) - ellipsoid.center);
  }

  for (int j = 0; j < joint_count; ++j) {
    const Joint& joint = model.joints[j];
    const JointInitialState& initial = model.initial_state[j];
    const JointLayout& layout = state.layout[j];
    auto q = state.positions.segment(layout.position_offset, layout.position_count);
    auto v = state.velocities.segment(layout.velocity_offset, layout.velocity_count);
    switch (joint.type) {
      case JointType::free: {
        q.head<3>() = initial.position;
        q.tail<4>() = quaternion_of_axes(initial.relative_rotation.transpose());
        v.head<3>() = initial.relative_rotation * initial.angular_velocity;
        v.tail<3>() = initial.relative_rotation * initial.linear_velocity;
        break;
      }
      case JointType::ball:
        q = quaternion_of_axes(initial.relative_rotation.transpose());
        v = initial.rates;
        state.locked[j][0] = joint.initially_locked[0];
        break;
      case JointType::pin:
        q[0] = initial.angles[0];
        v[0] = initial.rates[0];
        state.locked[j][0] = joint.initially_locked[0];
        break;
      case JointType::euler:
        q = initial.angles;
        v = initial.rates;
        state.locked[j] = joint.initially_locked;
        break;
    }
    // A locked dof does not move relative to its parent.
    for (int d = 0; d < layout.velocity_count; ++d)
      if (dof_locked(model, state, j, d)) v[d] = 0.0;
  }
  return state;
}

} // namespace cvs
