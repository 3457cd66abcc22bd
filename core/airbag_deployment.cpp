#include "core/airbag_deployment.hpp"

#include "core/airbag_penetration.hpp"

#include <algorithm>
#include <cmath>

namespace cvs {

DeploymentGeometry deployment_geometry(const Eigen::Vector3d& full_semi_axes, const Eigen::Vector3d& x_axis, const Eigen::Vector3d& deployment_point,
                                       double volume) {
  DeploymentGeometry geometry;
  const double ratio = std::max(0.0, volume) / ellipsoid_volume(full_semi_axes);
  geometry.full = ratio >= 1.0;
  geometry.scale = geometry.full ? 1.0 : std::cbrt(ratio);
  geometry.semi_axes = geometry.scale * full_semi_axes;
  geometry.center = deployment_point + geometry.semi_axes.x() * x_axis;
  return geometry;
}

} // namespace cvs
