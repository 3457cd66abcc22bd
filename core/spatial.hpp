// Spatial (6-D) vector algebra after Featherstone, "Rigid Body Dynamics Algorithms" (2008).
// Motion vectors are [angular; linear at the frame origin], force vectors [moment at the origin;
// force]. A transform from frame A to frame B is a rotation E (x_B = E x_A) and the position r
// of B's origin in A coordinates.
#pragma once

#include "core/rotation.hpp"

#include <Eigen/Core>

namespace cvs {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct SpatialTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); // E: x_B = E x_A
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // origin of B in A coordinates

  // Motion vector from A to B.
  Vec6 apply_motion(const Vec6& m) const {
    Vec6 out;
    out.head<3>() = rotation * m.head<3>();
    out.tail<3>() = rotation * (m.tail<3>() - translation.cross(m.head<3>()));
    return out;
  }
  // Force vector from B back to A (the transpose of the motion transform).
  Vec6 apply_transpose_force(const Vec6& f) const {
    Vec6 out;
    const Eigen::Vector3d force = rotation.transpose() * f.tail<3>();
    out.head<3>() = rotation.transpose() * f.head<3>() + translation.cross(force);
    out.tail<3>() = force;
    return out;
  }
  // 6x6 matrix of the motion transform.
  Mat6 motion_matrix() const {
    Mat6 x;
    x.topLeftCorner<3, 3>() = rotation;
    x.topRightCorner<3, 3>().setZero();
    x.bottomLeftCorner<3, 3>() = -rotation * skew(translation);
    x.bottomRightCorner<3, 3>() = rotation;
    return x;
  }
};

// X^T I X: a spatial inertia given in frame B expressed in frame A, by 3x3 blocks. With
// I = [A B; B^T C], the rotated blocks A', B', C' and S = [r]x:
// [A' - B'S + S B'^T - S C' S, B' + S C'; (B' + S C')^T, C'].
inline Mat6 inertia_to_parent(const SpatialTransform& x, const Mat6& inertia) {
  // Fixed-size 3x3 products, evaluated lazily (coefficient-wise): no general product kernels.
  const Eigen::Matrix3d& e = x.rotation;
  auto rotated = [&e](const Eigen::Matrix3d& block) {
    Eigen::Matrix3d half, full;
    half.noalias() = block.lazyProduct(e);
    full.noalias() = e.transpose().lazyProduct(half);
    return full;
  };
  const Eigen::Matrix3d a = rotated(inertia.topLeftCorner<3, 3>());
  const Eigen::Matrix3d b = rotated(inertia.topRightCorner<3, 3>());
  const Eigen::Matrix3d c = rotated(inertia.bottomRightCorner<3, 3>());
  const Eigen::Matrix3d s = skew(x.translation);
  Eigen::Matrix3d s_c, top_right, b_s, s_b, s_c_s;
  s_c.noalias() = s.lazyProduct(c);
  top_right = b + s_c;
  b_s.noalias() = b.lazyProduct(s);
  s_b.noalias() = s.lazyProduct(b.transpose());
  s_c_s.noalias() = s_c.lazyProduct(s);
  Mat6 out;
  out.topLeftCorner<3, 3>() = a - b_s + s_b - s_c_s;
  out.topRightCorner<3, 3>() = top_right;
  out.bottomLeftCorner<3, 3>() = top_right.transpose();
  out.bottomRightCorner<3, 3>() = c;
  return out;
}

// v x m for motion vectors.
inline Vec6 cross_motion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

// v x* f for force vectors.
inline Vec6 cross_force(const Vec6& v, const Vec6& f) {
  Vec6 out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// Spatial inertia at the CG (frame origin at the CG): diag blocks I_c and m*1.
inline Mat6 spatial_inertia_at_cg(double mass, const Eigen::Matrix3d& inertia) {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = inertia;
  m.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  return m;
}

} // namespace cvs
