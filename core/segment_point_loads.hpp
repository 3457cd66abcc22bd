// A point fixed in a segment (`local`: m, from its CG, segment axes): where it is and how fast it
// moves in reference axes, and a force acting there added to the segment's external force (its
// moment about the CG with it). Shared by every force stage that pushes on segments at points:
// contacts, harness and standard belts, air bags.
#pragma once

#include "core/state.hpp"

namespace cvs {

inline Vec3 segment_point_position(const SegmentWorkspace& segment, const Vec3& local) {
  return segment.position + segment.attitude.transpose() * local;
}

inline Vec3 segment_point_velocity(const SegmentWorkspace& segment, const Vec3& local) {
  return segment.attitude.transpose() * (Vec3(segment.velocity.tail<3>()) + Vec3(segment.velocity.head<3>()).cross(local));
}

// `force` in reference axes, N.
inline void add_point_force(SegmentWorkspace& segment, const Vec3& local, const Vec3& force) {
  const Vec3 force_in_segment = segment.attitude * force;
  segment.external_force.head<3>() += local.cross(force_in_segment);
  segment.external_force.tail<3>() += force_in_segment;
}

} // namespace cvs
