// The inflating bag's size and place while it deploys (ATB AIRBG3): the bag keeps its shape and
// grows with the gas it holds, each semi-axis scaled by s = (V / V_full)^(1/3), V the volume it
// must enclose (the gas delivered, and with ATB V.3 what the bodies press into it); its surface
// stays on the deployment point, the bag's x axis running from there through its centre, so the
// centre lies s a along that axis. The bag is full, and its gas starts to carry pressure, when s
// reaches 1.
#pragma once

#include <Eigen/Core>

namespace cvs {

struct DeploymentGeometry {
  double scale = 0.0;            // s, at most 1
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero(); // s (a, b, c), m
  Eigen::Vector3d center = Eigen::Vector3d::Zero();    // m, the frame of `deployment_point`
  bool full = false;             // s reached 1
};

// `full_semi_axes` (a, b, c) in m; `x_axis` the bag's x axis (unit); `volume` >= 0, m^3.
DeploymentGeometry deployment_geometry(const Eigen::Vector3d& full_semi_axes, const Eigen::Vector3d& x_axis, const Eigen::Vector3d& deployment_point,
                                       double volume);

} // namespace cvs
