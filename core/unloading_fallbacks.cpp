#include "core/unloading_fallbacks.hpp"

#include <cstdio>

namespace cvs {

void track_unloading(const State& state, std::vector<UnloadingAtMaximum>& tracked) {
  for (std::size_t c = 0; c < tracked.size(); ++c) {
    const ForceDeflectionHistory& history = state.contact_histories[c];
    if (history.d_ref > tracked[c].deflection)
      tracked[c] = {history.d_ref, history.unloading, history.r, history.g, history.obtained_r};
  }
}

void report_unloading_fallbacks(const Model& model, const std::vector<UnloadingAtMaximum>& tracked, Results& results) {
  using Unloading = ForceDeflectionHistory::Unloading;
  for (std::size_t c = 0; c < tracked.size(); ++c) {
    const UnloadingAtMaximum& at = tracked[c];
    if (at.unloading != Unloading::zero_slope && at.unloading != Unloading::straight_line) continue;
    char text[400];
    std::snprintf(text, sizeof text,
                  "contact %s: R = %.4g and G = %.4g are inconsistent at its maximum deflection, %.4g m; the unloading "
                  "fell back to a %s, so it returns R = %.4g of the loading energy, not %.4g",
                  model.contacts[c].name.c_str(), at.requested_r, at.g, at.deflection,
                  at.unloading == Unloading::zero_slope ? "zero-slope quadratic" : "straight line", at.obtained_r,
                  at.requested_r);
    results.messages.push_back(text);
  }
}


} // namespace cvs
