// chest_belt_compliance: the dummy's chest gives under a shoulder belt, which CVS models as an
// effective stretch of the belt in series with its webbing (report Section 2.4: a static test
// "provides data for estimating how the force-strain properties of belt webbing might be modified
// to account for the effects of dummy compliance"; Figure 2-31, lost, shows the effective belt
// stretch against the upper anchor's load, with "reduced stiffness ... beginning at about 2 inches
// of effective belt elongation"). A bilinear chest spring: the belt's tension T against the chest's
// extra stretch d is T = k1 d up to the knee d_k, then k1 d_k + k2 (d - d_k), k2 = r k1; as extra
// length, c(T) = T / k1 below the knee force k1 d_k and d_k + (T - k1 d_k) / (r k1) above it. The
// belt's webbing and this spring carry the same tension (core/harness_forces: stretch_force).
// Bounds of k1 (400-1500 lb/in) and r (0.3-0.8): the project's sled note, F.5.
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

// Parameters: k1 (N/m), r = k2 / k1, knee d_k (m).
double chest_extra_length(const EffectParameters& parameters, double tension, double& slope) {
  const double k1 = parameters[0], k2 = parameters[1] * parameters[0], knee = parameters[2];
  const double knee_force = k1 * knee;
  if (tension <= knee_force) {
    slope = 1.0 / k1;
    return tension / k1;
  }
  slope = 1.0 / k2;
  return knee + (tension - knee_force) / k2;
}

void enable_chest_compliance(Model& model, int belt, const EffectParameters& parameters) {
  harness_belt(model, belt).compliance_terms.push_back({chest_extra_length, parameters});
}

} // namespace

EffectDescriptor chest_belt_compliance_effect() {
  return {"chest_belt_compliance",
          "The chest's compliance under the belt as an effective stretch in series with the webbing: a "
          "bilinear spring, stiffness k1 up to the knee (2 in of effective stretch) and k2 = ratio x k1 "
          "beyond it, carrying the belt's tension. The belt loads more slowly and the chest moves further "
          "into it.",
          "Report Section 2.4 and Figure 2-31 (upper torso compliance under a shoulder belt: effective belt "
          "stretch, softer past about 2 in); bounds from the sled note F.5.",
          EffectTarget::belt,
          {{"stiffness", "linear_stiffness", "chest stiffness k1 below the knee", 1000.0 * pound_per_inch,
            400.0 * pound_per_inch, 1500.0 * pound_per_inch, true, false},
           {"softening_ratio", "dimensionless", "stiffness beyond the knee over k1 (k2 / k1)", 0.5, 0.3, 0.8, true, false},
           {"knee", "length", "effective stretch at which the chest softens", 2.0 * inch_in_meters, 1.0 * inch_in_meters,
            3.0 * inch_in_meters, false, false}},
          attaches_to_any,
          enable_chest_compliance};
}

} // namespace cvs
