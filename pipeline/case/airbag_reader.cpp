#include "pipeline/case/airbag_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/case/contact_reader.hpp"
#include "pipeline/units/units.hpp"

#include <set>
#include <string>
#include <tuple>

namespace cvs {

namespace {

// A bag's contact: a plane of the case, or a segment's ellipsoid.
AirbagContact read_airbag_contact(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "plane", "segment", "ellipsoid"});
  AirbagContact contact;
  contact.name = object.text("name");
  if (contact.name.empty()) object.at("name").fail("expected a non-empty name");
  if (auto plane = object.find("plane")) {
    if (object.find("segment")) object.fail("give either \"plane\" or \"segment\" and \"ellipsoid\", not both");
    contact.target = AirbagContact::Target::plane;
    contact.plane = read_plane_name(*plane, model);
  } else {
    contact.target = AirbagContact::Target::ellipsoid;
    std::tie(contact.segment, contact.ellipsoid) = read_segment_ellipsoid(object, "segment", "ellipsoid", model);
  }
  return contact;
}

// A pre-inflated bag (report Section 4.3): pressures in the case's force per length^2, its weight
// in the case's force unit.
Airbag read_airbag(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"name", "notes", "semi_axes", "center", "orientation_ypr", "weight",
                                "ambient_pressure", "initial_gauge_pressure", "polytropic_exponent",
                                "travel_direction", "lens", "friction", "contacts"});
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
  bag.initial_gauge_pressure = object.quantity("initial_gauge_pressure", Dimension::pressure);
  if (!(bag.initial_gauge_pressure > 0.0))
    object.at("initial_gauge_pressure").fail("expected a positive gauge pressure (a pre-inflated bag)");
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
  return bag;
}

} // namespace

void read_airbags(const JsonValue& airbags, Model& model) {
  std::set<std::string> names;
  for (const auto& item : airbags.elements()) {
    model.airbags.push_back(read_airbag(item, model));
    if (!names.insert(model.airbags.back().name).second) item.object().at("name").fail("duplicate air bag name");
  }
}

} // namespace cvs
