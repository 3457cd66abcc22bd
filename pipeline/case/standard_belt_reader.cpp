#include "pipeline/case/standard_belt_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/case/contact_reader.hpp"
#include "pipeline/units/units.hpp"

#include <set>
#include <string>
#include <tuple>

namespace cvs {

namespace {

// {"anchor": "vehicle" or a segment, "position": [x, y, z]}.
StandardBelt::Anchor read_standard_anchor(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "anchor", "position"});
  StandardBelt::Anchor anchor;
  const JsonValue where = object.at("anchor");
  if (where.text() != "vehicle") anchor.segment = read_segment_name(where, model);
  anchor.position = object.vector("position", Dimension::length);
  return anchor;
}

StandardBelt read_standard_belt(const JsonValue& value, const Model& model, const NamedFunctions& functions) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "segment", "ellipsoid", "fixed_point", "anchor_a", "anchor_b", "webbing",
                                "energy_absorption", "permanent_set", "friction", "slack", "total_length"});
  StandardBelt belt;
  belt.name = object.text("name");
  if (belt.name.empty()) object.at("name").fail("expected a non-empty name");
  std::tie(belt.segment, belt.ellipsoid) = read_segment_ellipsoid(object, "segment", "ellipsoid", model);
  belt.fixed_point = object.vector("fixed_point", Dimension::length);
  belt.anchor_a = read_standard_anchor(object.at("anchor_a"), model);
  belt.anchor_b = read_standard_anchor(object.at("anchor_b"), model);
  if (belt.anchor_a.segment == belt.segment) object.at("anchor_a").fail("an anchor cannot be fixed in the belt's own segment");
  if (belt.anchor_b.segment == belt.segment) object.at("anchor_b").fail("an anchor cannot be fixed in the belt's own segment");
  belt.webbing = read_function(object.at("webbing"), Dimension::dimensionless, Dimension::force, functions);
  belt.has_energy_absorption = read_optional_function(object, "energy_absorption", Dimension::dimensionless,
                                                      Dimension::dimensionless, functions, belt.energy_absorption);
  belt.has_permanent_set = read_optional_function(object, "permanent_set", Dimension::dimensionless,
                                                  Dimension::dimensionless, functions, belt.permanent_set);
  belt.friction = object.boolean_or("friction", false);
  // ATB BELT(11): the slack, or (its negative) the belt's total length.
  if (object.has("slack") && object.has("total_length")) object.at("total_length").fail("give slack or total_length, not both");
  belt.slack = non_negative_or(object, "slack", Dimension::length, 0.0);
  if (object.has("total_length")) {
    belt.total_length = object.quantity("total_length", Dimension::length);
    if (!(belt.total_length > 0.0)) object.at("total_length").fail("expected a positive length");
  }
  return belt;
}

} // namespace

void read_standard_belts(const JsonValue& belts, Model& model, const NamedFunctions& functions) {
  std::set<std::string> names;
  for (const Harness& harness : model.harnesses)
    for (const HarnessBelt& belt : harness.belts) names.insert(belt.name);
  for (const auto& item : belts.elements()) {
    StandardBelt belt = read_standard_belt(item, model, functions);
    if (!names.insert(belt.name).second) item.object().at("name").fail("duplicate belt name");
    model.standard_belts.push_back(std::move(belt));
  }
}

} // namespace cvs
