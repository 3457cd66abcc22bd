// load_limiter_level: the plateau force of the rigid-plastic force limiters at a belt's anchors
// (report Section 5.1, L2314: "a force limiting device at each of the three anchor points"; its
// level is not in the report). While the webbing would pull harder the limiter strokes and the
// anchor's load stays at the level (core/model.hpp: ForceLimiter). Sets the level of every
// limiter at the belt's anchors; bounds 1000-2500 lb from the sled note, F.5.
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

bool anchored_limiter(const BeltEnd& end) { return end.kind == BeltEnd::Kind::anchor && end.limiter.present(); }

std::string belt_has_limiter(const Model& model, int belt) {
  const HarnessBelt& target = harness_belt(model, belt);
  return anchored_limiter(target.first) || anchored_limiter(target.last) ? "" : "no force limiter at the belt's anchors";
}

void enable_limiter_level(Model& model, int belt, const EffectParameters& parameters) {
  HarnessBelt& target = harness_belt(model, belt);
  for (BeltEnd* end : {&target.first, &target.last})
    if (anchored_limiter(*end)) end->limiter.force = parameters[0];
}

} // namespace

EffectDescriptor load_limiter_level_effect() {
  return {"load_limiter_level",
          "The level of the force limiters at the belt's anchors: the load at which they stroke, so the "
          "belt's anchor force plateaus there.",
          "Report Section 5.1 (force-limiting devices at the three anchors, level lost); bounds from the sled "
          "note F.5.",
          EffectTarget::belt,
          {{"force", "force", "limiter plateau force", 1500.0 * pound_in_newtons, 1000.0 * pound_in_newtons,
            2500.0 * pound_in_newtons, true, false}},
          belt_has_limiter,
          enable_limiter_level};
}

} // namespace cvs
