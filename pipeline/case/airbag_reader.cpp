#include "pipeline/case/airbag_reader.hpp"

#include "core/airbag_body.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/case/contact_reader.hpp"
#include "pipeline/units/units.hpp"

#include <set>
#include <string>
#include <tuple>

namespace cvs {

namespace {

// A reaction panel: an ellipsoid fixed in the vehicle (ATB card D.4.g/h), in the case's lengths.
void read_panel(const JsonValue& value, AirbagContact& contact) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "semi_axes", "center", "orientation_ypr"});
  contact.target = AirbagContact::Target::panel;
  contact.panel_semi_axes = positive_vector(object, "semi_axes", Dimension::length);
  contact.panel_center = object.vector("center", Dimension::length);
  contact.panel_axes = object.ypr_or_identity("orientation_ypr");
}

// A bag's contact: a plane of the case, a segment's ellipsoid, or a reaction panel.
AirbagContact read_airbag_contact(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "plane", "segment", "ellipsoid", "panel"});
  AirbagContact contact;
  contact.name = object.text("name");
  if (contact.name.empty()) object.at("name").fail("expected a non-empty name");
  const int targets = int(object.has("plane")) + int(object.has("segment")) + int(object.has("panel"));
  if (targets != 1) object.fail("give one of \"plane\", \"segment\" (with \"ellipsoid\") or \"panel\"");
  if (object.has("ellipsoid") && !object.has("segment")) object.at("ellipsoid").fail("an ellipsoid belongs to a \"segment\"");
  if (auto plane = object.find("plane")) {
    contact.target = AirbagContact::Target::plane;
    contact.plane = read_plane_name(*plane, model);
  } else if (auto panel = object.find("panel")) {
    read_panel(*panel, contact);
  } else {
    contact.target = AirbagContact::Target::ellipsoid;
    std::tie(contact.segment, contact.ellipsoid) = read_segment_ellipsoid(object, "segment", "ellipsoid", model);
  }
  return contact;
}

// The gas supply of an inflating bag (ATB card D.4.d/e): pressures in the case's force per
// length^2, volumes and areas in its length units; the temperature in degrees Rankine (the CVS
// card's unit) or kelvin; the gas air (R 287.05 J/(kg K), ATB's 640.2 in/degR) or nitrogen.
void read_inflation(const JsonValue& value, Airbag& bag) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "deployment_point", "deployment_time", "supply_gauge_pressure", "cylinder_volume",
                                "throat_area", "temperature_rankine", "temperature_kelvin", "gas", "heat_capacity_ratio",
                                "accommodate_penetration_during_deployment"});
  bag.inflating = true;
  GasSupply& supply = bag.supply;
  bag.deployment_point = object.vector("deployment_point", Dimension::length);
  supply.deployment_time = object.quantity_or("deployment_time", Dimension::time, 0.0);
  supply.supply_gauge_pressure = object.quantity("supply_gauge_pressure", Dimension::pressure);
  if (!(supply.supply_gauge_pressure > 0.0)) object.at("supply_gauge_pressure").fail("expected a positive gauge pressure");
  supply.cylinder_volume = object.quantity("cylinder_volume", Dimension::volume);
  if (!(supply.cylinder_volume > 0.0)) object.at("cylinder_volume").fail("expected a positive volume");
  supply.throat_area = object.quantity("throat_area", Dimension::area);
  if (!(supply.throat_area > 0.0)) object.at("throat_area").fail("expected a positive area (times its discharge coefficient)");
  if (object.has("temperature_rankine") == object.has("temperature_kelvin"))
    object.fail("give the supply's temperature as temperature_rankine or temperature_kelvin");
  supply.temperature = object.has("temperature_kelvin") ? object.at("temperature_kelvin").number()
                                                        : object.at("temperature_rankine").number() / 1.8;
  if (!(supply.temperature > 0.0))
    object.at(object.has("temperature_kelvin") ? "temperature_kelvin" : "temperature_rankine").fail("expected a positive temperature");
  if (auto gas = object.find("gas")) supply.gas_constant = gas->choice({"air", "nitrogen"}) == "air" ? 287.05 : 296.80;
  if (auto ratio = object.find("heat_capacity_ratio")) {
    supply.heat_capacity_ratio = ratio->number();
    if (!(supply.heat_capacity_ratio > 1.0 && supply.heat_capacity_ratio <= 1.67)) ratio->fail("expected a ratio above 1, at most 1.67");
  }
  bag.accommodate_penetration_during_deployment = object.boolean_or("accommodate_penetration_during_deployment", true);
  supply.ambient_pressure = bag.ambient_pressure;
}

BagVent read_vent(const JsonValue& value) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "opening_pressure", "area"});
  BagVent vent;
  vent.opening_pressure = non_negative_or(object, "opening_pressure", Dimension::pressure, 0.0);
  vent.area = object.quantity("area", Dimension::area);
  if (!(vent.area >= 0.0)) object.at("area").fail("expected an area >= 0 (times its discharge coefficient)");
  return vent;
}

// A pre-inflated bag (report Section 4.3), or one inflating from its gas supply in a dynamic run
// (Section 5.2): pressures in the case's force per length^2, its weight in the case's force unit.
Airbag read_airbag(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "semi_axes", "center", "orientation_ypr", "weight",
                                "ambient_pressure", "initial_gauge_pressure", "polytropic_exponent",
                                "travel_direction", "lens", "friction", "contacts", "inflation", "vent", "rigid_body"});
  Airbag bag;
  bag.name = object.text("name");
  if (bag.name.empty()) object.at("name").fail("expected a non-empty name");
  bag.semi_axes = positive_vector(object, "semi_axes", Dimension::length);
  bag.center = object.vector_or("center", Dimension::length, Vec3::Zero());
  bag.orientation = object.ypr_or_identity("orientation_ypr");
  if (auto weight = object.find("weight")) {
    const double pounds = weight->number();
    if (pounds < 0.0) weight->fail("expected a number >= 0");
    bag.mass = weight->units().mass_of_weight(pounds);
  }
  bag.ambient_pressure = object.quantity("ambient_pressure", Dimension::pressure);
  if (!(bag.ambient_pressure > 0.0)) object.at("ambient_pressure").fail("expected a positive absolute pressure");
  if (auto inflation = object.find("inflation")) {
    if (object.has("initial_gauge_pressure"))
      object.at("initial_gauge_pressure").fail("an inflating bag starts empty: give inflation or initial_gauge_pressure, not both");
    read_inflation(*inflation, bag);
  } else {
    bag.initial_gauge_pressure = object.quantity("initial_gauge_pressure", Dimension::pressure);
    if (!(bag.initial_gauge_pressure > 0.0))
      object.at("initial_gauge_pressure").fail("expected a positive gauge pressure (a pre-inflated bag)");
  }
  if (auto vent = object.find("vent")) {
    if (!bag.inflating) vent->fail("a vent belongs to an inflating bag (its gas's temperature sets the orifice's density)");
    bag.vent = read_vent(*vent);
  }
  if (auto exponent = object.find("polytropic_exponent")) {
    bag.polytropic_exponent = exponent->number();
    if (!(bag.polytropic_exponent >= 1.0 && bag.polytropic_exponent <= 1.67))
      exponent->fail("expected a polytropic exponent from 1 (isothermal) to 1.67");
  }
  if (auto direction = object.find("travel_direction")) bag.travel_direction = read_direction(*direction);
  bag.friction = non_negative_or(object, "friction", Dimension::dimensionless, 0.0);
  if (auto lens = object.find("lens"))
    bag.lens = lens->choice({"atb", "two_spheres"}) == "atb" ? LensFormula::atb : LensFormula::two_spheres;
  std::set<std::string> names;
  for (const auto& item : object.at("contacts").elements()) {
    bag.contacts.push_back(read_airbag_contact(item, model));
    if (!names.insert(bag.contacts.back().name).second) item.object().at("name").fail("duplicate contact name");
  }
  if (bag.contacts.empty()) object.at("contacts").fail("expected at least one contact (what holds the bag?)");
  // A rigid body on a tie spring (ATB's bag); read_airbags adds its body.
  if (auto body = object.find("rigid_body")) {
    const JsonObject body_object = body->object();
    check_keys_and_notes(body_object, {"notes", "tie_stiffness"});
    bag.tie_stiffness = non_negative_or(body_object, "tie_stiffness", Dimension::linear_stiffness, 0.0);
  }
  return bag;
}

} // namespace

void read_airbags(const JsonValue& airbags, Model& model) {
  std::set<std::string> names;
  for (const auto& item : airbags.elements()) {
    model.airbags.push_back(read_airbag(item, model));
    if (!names.insert(model.airbags.back().name).second) item.object().at("name").fail("duplicate air bag name");
    if (auto body = item.object().find("rigid_body")) {
      if (model.solver.analysis == Analysis::quasi_static)
        body->fail("the quasi-static analysis moves its bag along its travel line: a rigid body is for dynamic runs");
      add_airbag_body(model, static_cast<int>(model.airbags.size()) - 1);
    }
  }
}

} // namespace cvs
