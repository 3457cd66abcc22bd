// The Jacobian of a fit's residuals from the integrator: one run with CVODES forward
// sensitivities (core/forward_sensitivities) to every fitted coordinate instead of one run per
// coordinate. A coordinate may be any effect parameter or parameter correction: each is handed
// to the engine as the model rebuilt at the coordinate moved by a small step, so a weight or a
// stiffness scale, an initial velocity or a record's time offset are differentiated alike.
#pragma once

#include "core/effects/effect.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"

#include <Eigen/Dense>

#include <functional>
#include <vector>

namespace cvs {

// Step of the sensitivities' directional differences in the unit coordinates: far below the
// resolution of a fit, far above the rounding of one right-hand side.
inline constexpr double sensitivity_step = 1e-6;

struct ResidualJacobian {
  Eigen::MatrixXd jacobian;       // d residual / d coordinate
  std::vector<double> residuals;  // at the point (the nominal run of the same runs)
};

// The residuals' Jacobian (fit_effects's channel_residuals) with respect to the unit coordinates
// z at `point`: `adjustments_at(z)` gives the effects and corrections to apply to `base` at z
// (each coordinate in [0, 1]; a coordinate at its upper end is differenced backwards). The
// coordinates are spread over up to `threads` runs. Throws when a run fails or the analysis has
// no time integration (quasi-static).
ResidualJacobian sensitivity_jacobian(const Model& base, const std::vector<DiagnosisChannel>& channels,
                                      const std::function<std::vector<EnabledEffect>(const std::vector<double>&)>& adjustments_at,
                                      const std::vector<double>& point, int threads);

} // namespace cvs
