#include "core/integrator_failure.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <vector>

namespace cvs {

std::string describe_state_component(const Model& model, const State& state, int index) {
  const bool velocity = index >= state.position_size;
  if (index >= state.position_size + state.velocity_size) return "the dissipated energy";
  const int offset = velocity ? index - state.position_size : index;
  for (std::size_t j = 0; j < state.layout.size(); ++j) {
    const JointLayout& layout = state.layout[j];
    const int start = velocity ? layout.velocity_offset : layout.position_offset;
    const int count = velocity ? layout.velocity_count : layout.position_count;
    if (offset < start || offset >= start + count) continue;
    const Joint& joint = model.joints[j];
    return std::string(velocity ? "velocity " : "position ") + std::to_string(offset - start + 1) + " of " +
           std::to_string(count) + " of joint " + joint.name + " (segment " + model.segments[joint.child].name + ")";
  }
  return "state " + std::to_string(index);
}

std::string describe_limiting_states(const Model& model, const State& state, const double* local_errors, const double* weights,
                                     int size) {
  std::vector<double> weighted(size);
  for (int i = 0; i < size; ++i) {
    const double value = std::abs(local_errors[i] * weights[i]);
    weighted[i] = std::isfinite(value) ? value : std::numeric_limits<double>::infinity();
  }
  std::vector<int> order(size);
  std::iota(order.begin(), order.end(), 0);
  const int shown = std::min(size, 3);
  std::partial_sort(order.begin(), order.begin() + shown, order.end(),
                    [&](int a, int b) { return weighted[a] > weighted[b]; });
  std::string text = "the largest weighted local errors are in ";
  for (int k = 0; k < shown; ++k) {
    char value[40];
    std::snprintf(value, sizeof value, std::isfinite(weighted[order[k]]) ? " (%.3g)" : " (not finite)", weighted[order[k]]);
    text += (k > 0 ? ", " : "") + describe_state_component(model, state, order[k]) + value;
  }
  return text;
}

std::string limiting_states_of_last_step(const Model& model, const State& state, void* cvode_memory, SUNContext context, int size) {
  std::vector<double> errors(size), weights(size);
  N_Vector errors_vector = N_VMake_Serial(size, errors.data(), context);
  N_Vector weights_vector = N_VMake_Serial(size, weights.data(), context);
  CVodeGetEstLocalErrors(cvode_memory, errors_vector);
  CVodeGetErrWeights(cvode_memory, weights_vector);
  N_VDestroy(errors_vector);
  N_VDestroy(weights_vector);
  return describe_limiting_states(model, state, errors.data(), weights.data(), size);
}

std::string describe_integrator_failure(const char* flag_name, double time, double last_step, const std::string& limiting_states) {
  char head[200];
  std::snprintf(head, sizeof head, "the integrator (CVODE) failed with %s at t = %.6g s after a step of %.3g s", flag_name,
                time, last_step);
  return std::string(head) + "; " + limiting_states +
         ". Check what acts on that segment at that time (a force function far beyond its table, a contact or belt "
         "too stiff for its mass), or try tighter tolerances or a smaller max_step";
}

} // namespace cvs
