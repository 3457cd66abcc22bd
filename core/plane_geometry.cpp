#include "core/plane_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cvs {

PlaneGeometry plane_from_points(const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  const Vec3 edge_12 = p2 - p1, edge_13 = p3 - p1;
  const Vec3 cross = edge_12.cross(edge_13);
  if (cross.norm() <= 1e-12 * edge_12.norm() * edge_13.norm() || cross.norm() == 0.0)
    throw std::invalid_argument("plane points are collinear");
  PlaneGeometry plane;
  plane.origin = p1;
  plane.normal = cross.normalized();
  // In-plane normals of the two edges, each towards the opposite edge.
  plane.edge_normal_1 = plane.normal.cross(edge_13).normalized();
  if (plane.edge_normal_1.dot(edge_12) < 0.0) plane.edge_normal_1 = -plane.edge_normal_1;
  plane.edge_normal_2 = plane.normal.cross(edge_12).normalized();
  if (plane.edge_normal_2.dot(edge_13) < 0.0) plane.edge_normal_2 = -plane.edge_normal_2;
  plane.width_1 = edge_12.dot(plane.edge_normal_1);
  plane.width_2 = edge_13.dot(plane.edge_normal_2);
  return plane;
}

bool face_contains(const PlaneGeometry& plane, const Vec3& point) {
  const Vec3 from_origin = point - plane.origin;
  const double along_1 = from_origin.dot(plane.edge_normal_1), along_2 = from_origin.dot(plane.edge_normal_2);
  return along_1 > 0.0 && along_1 <= plane.width_1 && along_2 > 0.0 && along_2 <= plane.width_2;
}

EllipsoidPlaneDeflection ellipsoid_plane_deflection(const PlaneGeometry& plane, const Ellipsoid& ellipsoid,
                                                    const Mat3& attitude, const Vec3& position,
                                                    double contact_point_factor) {
  EllipsoidPlaneDeflection result;
  // Ellipsoid axes against the reference: x_ellipsoid = O D x_reference.
  const Mat3 to_ellipsoid = ellipsoid.orientation * attitude;
  const Vec3 centre = position + attitude.transpose() * ellipsoid.center;
  const Vec3 normal = to_ellipsoid * plane.normal;
  const Vec3 squared_axes = ellipsoid.semi_axes.cwiseProduct(ellipsoid.semi_axes);
  const double support = std::sqrt(normal.dot(squared_axes.cwiseProduct(normal)));
  const double behind = -plane.normal.dot(centre - plane.origin);
  result.deflection = behind + support;
  result.centre_through_plane = std::abs(behind) >= support;
  const Vec3 offset = -(squared_axes.cwiseProduct(normal) / support) * (1.0 - contact_point_factor * result.deflection / support);
  result.point_in_segment = ellipsoid.center + ellipsoid.orientation.transpose() * offset;
  result.point = centre + to_ellipsoid.transpose() * offset;
  const Vec3 from_origin = result.point - plane.origin;
  const double along_1 = from_origin.dot(plane.edge_normal_1);
  const double along_2 = from_origin.dot(plane.edge_normal_2);
  result.on_face = along_1 > 0.0 && along_1 <= plane.width_1 && along_2 > 0.0 && along_2 <= plane.width_2;
  const double inside_face =
      std::min(std::min(along_1, plane.width_1 - along_1), std::min(along_2, plane.width_2 - along_2));
  result.contact_measure = std::min(std::min(result.deflection, inside_face), support - std::abs(behind));
  return result;
}

} // namespace cvs
