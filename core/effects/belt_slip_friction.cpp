// belt_slip_friction: the coefficient of friction along the belt where the webbing slides over the
// body (ATB harness, card D4). Report Section 5.1 (L2349): with 0.1 along the belt "excessive
// slippage of the belt and erratic behavior of the tie point"; 0.5 gave the satisfactory run
// R2050G. The belt's points pass on to the body what the capstan law lets through: a point
// holds while |pull along the belt| <= mu N (N its pull into the surface), so over a wrap of
// angle theta the tensions on either side differ by at most a factor e^(mu theta). Sets
// friction_along of every body point of the belt; bounds 0.1-0.7 from the sled note, F.5.
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

std::string belt_has_body_points(const Model& model, int belt) {
  return harness_belt(model, belt).points.empty() ? "the belt lies on no body point" : "";
}

void enable_belt_slip_friction(Model& model, int belt, const EffectParameters& parameters) {
  for (BeltPoint& point : harness_belt(model, belt).points) point.friction_along = parameters[0];
}

} // namespace

EffectDescriptor belt_slip_friction_effect() {
  return {"belt_slip_friction",
          "The friction of the webbing sliding along the belt over the body: the coefficient along the "
          "belt at each of its body points. Lower, the webbing slips from the loaded stretch into the "
          "others and the body moves further into the belt.",
          "Report Section 5.1 (the along-belt friction raised from 0.1 to 0.5 for run R2050G; ATB harness "
          "card D4); bounds from the sled note F.5.",
          EffectTarget::belt,
          {{"friction_along", "dimensionless", "coefficient of friction along the belt at its body points", 0.5, 0.1, 0.7,
            true, false}},
          belt_has_body_points,
          enable_belt_slip_friction};
}

} // namespace cvs
