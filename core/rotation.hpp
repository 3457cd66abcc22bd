// Orientation conventions of CVS (report Section 3; ATB DRCYPR): angles yaw, pitch, roll give
// D = Rx(roll) * Ry(pitch) * Rz(yaw), whose rows are the rotated frame's axes in the reference
// frame's coordinates, so x_local = D * x_reference.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace cvs {

// Passive (coordinate) rotations about one axis: x_new = R * x_old for axes turned by `angle`.
inline Eigen::Matrix3d passive_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, s, 0, -s, c;
  return r;
}
inline Eigen::Matrix3d passive_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  r << c, 0, -s, 0, 1, 0, s, 0, c;
  return r;
}
inline Eigen::Matrix3d passive_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  r << c, s, 0, -s, c, 0, 0, 0, 1;
  return r;
}

// D from yaw, pitch, roll in radians.
inline Eigen::Matrix3d ypr_matrix(double yaw, double pitch, double roll) {
  return passive_x(roll) * passive_y(pitch) * passive_z(yaw);
}
inline Eigen::Matrix3d ypr_matrix(const Eigen::Vector3d& ypr) { return ypr_matrix(ypr[0], ypr[1], ypr[2]); }

// Inverse of ypr_matrix: (yaw, pitch, roll) in radians, pitch in [-pi/2, pi/2].
inline Eigen::Vector3d ypr_angles(const Eigen::Matrix3d& d) {
  // D = Rx(r) Ry(p) Rz(y): D(0,2) = -sin p, D(0,0) = cos p cos y, D(0,1) = cos p sin y,
  // D(1,2) = sin r cos p, D(2,2) = cos r cos p.
  const double pitch = std::asin(std::clamp(-d(0, 2), -1.0, 1.0));
  const double yaw = std::atan2(d(0, 1), d(0, 0));
  const double roll = std::atan2(d(1, 2), d(2, 2));
  return {yaw, pitch, roll};
}

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

inline constexpr double degree = 3.14159265358979323846 / 180.0;

} // namespace cvs
