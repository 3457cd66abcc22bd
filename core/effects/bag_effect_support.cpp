#include "core/effects/bag_effect_support.hpp"

namespace cvs {

EffectParameter fabric_compliance_parameter(const std::string& meaning) {
  return {"compliance", "volume_compliance", meaning, 100.0 * cubic_inch_per_psi, 1.0 * cubic_inch_per_psi,
          5000.0 * cubic_inch_per_psi, true, true};
}

} // namespace cvs
