#include "core/effects/bag_effect_support.hpp"

namespace cvs {

EffectParameter fabric_compliance_parameter(const std::string& meaning) {
  return {"compliance", "volume_compliance", meaning, 100.0 * cubic_inch_per_psi, 1.0 * cubic_inch_per_psi,
          5000.0 * cubic_inch_per_psi, true, true};
}

std::string quasi_static_bag_only(const Model& model, int) {
  return model.solver.analysis == Analysis::quasi_static
             ? ""
             : "the fabric's volume terms act in the quasi-static analysis only so far (a dynamic run's bag keeps its size once full)";
}

} // namespace cvs
