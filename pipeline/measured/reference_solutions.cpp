#include "pipeline/measured/reference_solutions.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <numbers>

namespace cvs {

double jacobi_sn(double u, double modulus) {
  // Abramowitz & Stegun 16.4: AGM sequence, then phi_{n-1} = (phi_n + asin(c_n sin(phi_n)/a_n)) / 2.
  constexpr int depth = 16;
  double a[depth + 1], c[depth + 1];
  a[0] = 1.0;
  double b = std::sqrt(1.0 - modulus * modulus);
  c[0] = modulus;
  int n = 0;
  while (n < depth && std::abs(c[n]) > 1e-16) {
    const double next_a = 0.5 * (a[n] + b);
    c[n + 1] = 0.5 * (a[n] - b);
    b = std::sqrt(a[n] * b);
    a[n + 1] = next_a;
    ++n;
  }
  double phi = std::ldexp(1.0, n) * a[n] * u;
  for (int m = n; m > 0; --m) phi = 0.5 * (phi + std::asin(c[m] * std::sin(phi) / a[m]));
  return std::sin(phi);
}

Signal compound_pendulum_swing(double release, double omega, double end, double interval) {
  const double k = std::sin(0.5 * std::abs(release));
  // K(k) by the arithmetic-geometric mean.
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double mean = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = mean;
  }
  const double quarter = std::numbers::pi / (2.0 * a);
  Signal signal;
  const long count = static_cast<long>(std::floor(end / interval + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) {
    const double t = i * interval;
    signal.time.push_back(t);
    signal.values.push_back((release < 0.0 ? -2.0 : 2.0) * std::asin(k * jacobi_sn(quarter - omega * t, k)));
  }
  return signal;
}

std::vector<Eigen::VectorXd> linear_free_response(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                                  const Eigen::MatrixXd& stiffness, const Eigen::VectorXd& initial_position,
                                                  double end, double interval) {
  const Eigen::Index n = mass.rows();
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  system.topRightCorner(n, n).setIdentity();
  system.bottomLeftCorner(n, n) = -mass.ldlt().solve(stiffness);
  system.bottomRightCorner(n, n) = -mass.ldlt().solve(damping);
  // One exact step exp(A dt), applied repeatedly.
  const Eigen::MatrixXd step = (system * interval).exp();
  Eigen::VectorXd state = Eigen::VectorXd::Zero(2 * n);
  state.head(n) = initial_position;
  std::vector<Eigen::VectorXd> positions;
  const long count = static_cast<long>(std::floor(end / interval + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) {
    positions.push_back(state.head(n));
    state = step * state;
  }
  return positions;
}

} // namespace cvs
