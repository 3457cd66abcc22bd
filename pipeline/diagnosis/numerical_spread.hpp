// How finely the model's own runs resolve what the fits compare. The same model is run at half its
// numerical tolerances: CVODE's relative and absolute tolerances, and each harness's belt-balance
// tolerance (with twice its iteration limit). Its curves are compared with the nominal run's on
// the measured samples, as a sum of squares in the objective's units (the normalised residuals
// of pipeline/diagnosis/effect_fit). A converged model moves far less than the data's noise: the
// pendulums by about 1e-9 of the noise's residual, the air-bag sled by 1.5e-4. A run can also
// amplify its own integration error. The belted sled does: where its latch plate slides up the
// pelvis (about 50 ms in; 42 ms with a softer chest), no equilibrium of the tie is near, and there
// a change of 1e-7 in one parameter can move the curves as much as a change of 1 %. Balanced to 1e-3 in 60 passes its
// belts stopped short of equilibrium and the model as given moved by 44 times the noise's
// residual; balanced to 1e-6 it moves by less than a tenth of it, but a fitted chest or limiter
// still moves it by up to 90 times. Then the fits resolve parameters no more finely than this
// spread, the diagnosis cautions, and a search whose best fit stops short of the noise floor
// there fits its leading candidates again from coarse starts (pipeline/diagnosis/diagnose).
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"

#include <string>
#include <vector>

namespace cvs {

// Above this fraction of the noise's residual, the runs' spread limits the fits.
constexpr double numerical_spread_caution_fraction = 0.1;

// The model at half its tolerances: solver relative and absolute tolerances halved, every
// harness's balance tolerance halved and its iteration limit doubled.
Model with_halved_tolerances(const Model& model);

// Sum of squares of the difference of two runs' normalised residuals (channel_residuals of each).
double residual_spread(const std::vector<double>& nominal, const std::vector<double>& finer);

// The caution the diagnosis gives when `spread` exceeds numerical_spread_caution_fraction of the
// noise's residual `noise_objective`; empty otherwise.
std::string numerical_spread_caution(double spread, double noise_objective);

} // namespace cvs
