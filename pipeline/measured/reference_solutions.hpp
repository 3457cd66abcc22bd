// Exact reference curves for the verification cases, written as measured data under
// measured/verification/ by `cvs reference`: the compound pendulum's elliptic-function swing and
// the linear two-degree-of-freedom responses of the report's neck models (Sections 3.3, 3.5).
#pragma once

#include "pipeline/signal/signal.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cvs {

// Jacobi elliptic function sn(u | k) by the descending Landen (AGM) transformation.
double jacobi_sn(double u, double modulus);

// A compound pendulum released at rest at `release` (rad) with Omega^2 = m g r / I_pivot:
// theta(t) = 2 asin(k sn(K - Omega t, k)) with k = sin(|release|/2), times the sign of release
// (Landau & Lifshitz, Mechanics, section 11; report Section 4.2.2).
Signal compound_pendulum_swing(double release, double omega, double end, double interval);

// The response x(t) = [I 0] exp(A t) [x0; v0] of M x'' + C x' + K x = 0, A = [0 I; -M^-1 K -M^-1 C].
std::vector<Eigen::VectorXd> linear_free_response(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                                  const Eigen::MatrixXd& stiffness, const Eigen::VectorXd& initial_position,
                                                  double end, double interval);

} // namespace cvs
