// panel_edge_droop: the bag droops over the edge of a short reaction panel, so part of the area
// the model's undeformed bag presses on the panel carries no load: the panel's load is
// (1 - d) p A instead of p A. Report Section 5.2 (L2688): the windshield's load was predicted much
// better than the dash panel's; high-speed film showed the bag fully supported by the windshield
// but drooping over the forward edge of the short dash panel, an edge effect not in the model.
// While the bag is fixed in the vehicle the panel's load is a reaction only: the effect changes
// what the panel's load cell reads, not the occupant's motion.
#include "core/effects/effect_library.hpp"

namespace cvs {

namespace {

// Reaction surfaces only: a body's contact area has no edge the bag droops over.
std::string check_reaction_surface(const Model& model, int element) {
  const AirbagContact& contact = airbag_contact(model, element);
  return contact.target == AirbagContact::Target::ellipsoid
             ? "a body's contact, not a reaction panel or plane the bag could droop past"
             : "";
}

void enable_droop(Model& model, int element, const EffectParameters& parameters) {
  airbag_contact(model, element).area_factor = 1.0 - parameters[0];
}

} // namespace

EffectDescriptor panel_edge_droop_effect() {
  return {"panel_edge_droop",
          "The bag droops over the edge of a short reaction panel: a share d of the contact area the model gives "
          "the panel carries no load, so the panel reads (1 - d) p A.",
          "Report Section 5.2, L2688 (dash-panel load over-predicted, windshield well predicted; film shows the "
          "bag drooping over the dash panel's forward edge).",
          EffectTarget::airbag_contact,
          {{"droop", "dimensionless", "share of the panel's contact area past its edge", 0.3, 0.0, 0.7, true, false}},
          check_reaction_surface,
          enable_droop};
}

} // namespace cvs
