#include "pipeline/case/harness_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/case/contact_reader.hpp"
#include "pipeline/units/units.hpp"

#include <limits>
#include <set>
#include <string>
#include <tuple>

namespace cvs {

namespace {

// The balance's settings: ATB's recommended 15 passes to a relative move of 0.001, or CVS-IV's
// hard-coded 10 and 0.01 of 1980 ("convergence": "cvs_1980"), or numbers given.
void read_convergence(const JsonObject& object, Harness& harness) {
  if (auto convergence = object.find("convergence")) {
    if (convergence->choice({"atb", "cvs_1980"}) == "cvs_1980") {
      harness.max_iterations = 10;
      harness.tolerance = 0.01;
    }
  }
  if (auto passes = object.find("max_iterations")) {
    const double value = passes->number();
    if (!(value >= 1.0 && value <= 10000.0 && value == static_cast<int>(value))) passes->fail("expected a whole number from 1 to 10000");
    harness.max_iterations = static_cast<int>(value);
  }
  if (auto tolerance = object.find("tolerance")) {
    harness.tolerance = tolerance->number();
    if (!(harness.tolerance > 0.0 && harness.tolerance < 1.0)) tolerance->fail("expected a relative move between 0 and 1");
  }
  if (object.find("update_interval")) {
    harness.update_interval = object.quantity("update_interval", Dimension::time);
    if (!(harness.update_interval > 0.0)) object.at("update_interval").fail("expected a positive time");
  }
}

ForceLimiter read_limiter(const JsonValue& value) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "force", "max_stroke"});
  ForceLimiter limiter;
  limiter.force = object.quantity("force", Dimension::force);
  if (!(limiter.force > 0.0)) object.at("force").fail("expected a positive force");
  limiter.max_stroke = non_negative_or(object, "max_stroke", Dimension::length, std::numeric_limits<double>::infinity());
  return limiter;
}

// {"anchor": "vehicle" or a segment, "position": [x, y, z], "limiter": {...}} or {"tie": name}.
BeltEnd read_belt_end(const JsonValue& value, const Model& model, const Harness& harness) {
  const JsonObject object = value.object();
  BeltEnd end;
  if (auto tie = object.find("tie")) {
    check_keys_and_notes(object, {"notes", "tie"});
    end.kind = BeltEnd::Kind::tie;
    const std::string name = tie->text();
    for (int t = 0; t < static_cast<int>(harness.ties.size()); ++t)
      if (harness.ties[t].name == name) end.tie = t;
    if (end.tie < 0) tie->fail("harness " + in_quotes(harness.name) + " has no tie point " + in_quotes(name));
    return end;
  }
  check_keys_and_notes(object, {"notes", "anchor", "position", "limiter"});
  const JsonValue anchor = object.at("anchor");
  if (anchor.text() != "vehicle") end.segment = read_segment_name(anchor, model);
  end.position = object.vector("position", Dimension::length);
  if (auto limiter = object.find("limiter")) end.limiter = read_limiter(*limiter);
  return end;
}

BeltPoint read_belt_point(const JsonValue& value, const Model& model, double along, double across) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "segment", "ellipsoid", "position", "friction_along", "friction_across", "keep"});
  BeltPoint point;
  std::tie(point.segment, point.ellipsoid) = read_segment_ellipsoid(object, "segment", "ellipsoid", model);
  point.position = object.vector("position", Dimension::length);
  point.friction_along = non_negative_or(object, "friction_along", Dimension::dimensionless, along);
  point.friction_across = non_negative_or(object, "friction_across", Dimension::dimensionless, across);
  point.keep = object.boolean_or("keep", false);
  return point;
}

HarnessBelt read_belt(const JsonValue& value, const Model& model, const Harness& harness, const NamedFunctions& functions) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "from", "to", "points", "friction_along", "friction_across", "webbing",
                                "energy_absorption", "permanent_set", "rate_dependence", "slack"});
  HarnessBelt belt;
  belt.name = object.text("name");
  if (belt.name.empty()) object.at("name").fail("expected a non-empty name");
  belt.first = read_belt_end(object.at("from"), model, harness);
  belt.last = read_belt_end(object.at("to"), model, harness);
  if (belt.first.kind == BeltEnd::Kind::tie && belt.last.kind == BeltEnd::Kind::tie && belt.first.tie == belt.last.tie)
    object.at("to").fail("a belt cannot start and end at the same tie point");
  const double along = non_negative_or(object, "friction_along", Dimension::dimensionless, 0.0);
  const double across = non_negative_or(object, "friction_across", Dimension::dimensionless, 0.0);
  if (auto points = object.find("points"))
    for (const auto& item : points->elements()) belt.points.push_back(read_belt_point(item, model, along, across));
  belt.webbing = read_function(object.at("webbing"), Dimension::dimensionless, Dimension::force, functions);
  if (auto rate = object.find("rate_dependence")) {
    if (object.has("energy_absorption") || object.has("permanent_set"))
      rate->fail("a rate-dependent webbing has no R and G (ATB FUNC_RATE_DEP): remove energy_absorption and permanent_set");
    const JsonObject rate_object = rate->object();
    check_keys_and_notes(rate_object, {"notes", "factor", "rate_function", "rate_force"});
    belt.rate_dependent = true;
    belt.rate_factor = read_function(rate_object.at("factor"), Dimension::dimensionless, Dimension::dimensionless, functions);
    belt.rate_function = read_function(rate_object.at("rate_function"), Dimension::frequency, Dimension::force, functions);
    belt.rate_force = rate_object.has("rate_force")
                          ? read_function(rate_object.at("rate_force"), Dimension::frequency, Dimension::force, functions)
                          : constant_function(0.0);
  }
  belt.has_energy_absorption = read_optional_function(object, "energy_absorption", Dimension::dimensionless,
                                                      Dimension::dimensionless, functions, belt.energy_absorption);
  belt.has_permanent_set = read_optional_function(object, "permanent_set", Dimension::dimensionless,
                                                  Dimension::dimensionless, functions, belt.permanent_set);
  belt.slack = object.quantity_or("slack", Dimension::length, 0.0);
  return belt;
}

TiePoint read_tie(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "segment", "ellipsoid", "position", "friction", "friction_along",
                                "friction_across"});
  TiePoint tie;
  tie.name = object.text("name");
  if (tie.name.empty()) object.at("name").fail("expected a non-empty name");
  std::tie(tie.segment, tie.ellipsoid) = read_segment_ellipsoid(object, "segment", "ellipsoid", model);
  tie.position = object.vector("position", Dimension::length);
  tie.friction = non_negative_or(object, "friction", Dimension::dimensionless, 0.0);
  // ATB's two coefficients, in the frame of the belt pulling hardest, instead of one.
  tie.directional = object.find("friction_along") || object.find("friction_across");
  if (tie.directional && object.find("friction"))
    object.at("friction").fail("give either \"friction\" or \"friction_along\" and \"friction_across\", not both");
  tie.friction_along = non_negative_or(object, "friction_along", Dimension::dimensionless, 0.0);
  tie.friction_across = non_negative_or(object, "friction_across", Dimension::dimensionless, 0.0);
  return tie;
}

} // namespace

void read_harnesses(const JsonValue& harnesses, Model& model, const NamedFunctions& functions) {
  std::set<std::string> harness_names, belt_names, tie_names;
  for (const auto& item : harnesses.elements()) {
    const JsonObject object = item.object();
    check_keys_and_notes(object, {"name", "notes", "convergence", "max_iterations", "tolerance", "update_interval", "tie_points", "belts"});
    Harness harness;
    harness.name = object.text("name");
    if (harness.name.empty()) object.at("name").fail("expected a non-empty name");
    if (!harness_names.insert(harness.name).second) object.at("name").fail("duplicate harness name");
    read_convergence(object, harness);
    if (auto ties = object.find("tie_points"))
      for (const auto& tie : ties->elements()) {
        harness.ties.push_back(read_tie(tie, model));
        if (!tie_names.insert(harness.ties.back().name).second) tie.object().at("name").fail("duplicate tie point name");
      }
    for (const auto& belt : object.at("belts").elements()) {
      harness.belts.push_back(read_belt(belt, model, harness, functions));
      if (!belt_names.insert(harness.belts.back().name).second) belt.object().at("name").fail("duplicate belt name");
    }
    if (harness.belts.empty()) object.at("belts").fail("expected at least one belt");
    for (int t = 0; t < static_cast<int>(harness.ties.size()); ++t) {
      int ends = 0;
      for (const HarnessBelt& belt : harness.belts)
        ends += (belt.first.kind == BeltEnd::Kind::tie && belt.first.tie == t) + (belt.last.kind == BeltEnd::Kind::tie && belt.last.tie == t);
      if (ends < 2) object.at("tie_points").fail("tie point " + in_quotes(harness.ties[t].name) + " joins " + std::to_string(ends) + " belt end(s); a tie point joins two or more");
    }
    model.harnesses.push_back(std::move(harness));
  }
}

} // namespace cvs
