#include "pipeline/case/contact_reader.hpp"

#include "core/plane_geometry.hpp"
#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace cvs {

namespace {

const std::vector<std::string> contact_types{"ellipsoid_plane", "ellipsoid_ellipsoid"};

} // namespace

Plane read_plane(const NamedEntry& entry) {
  const JsonObject object = entry.object();
  check_keys_and_notes(object, {"name", "notes", "corners"});
  Plane plane;
  plane.name = entry.name;
  const JsonValue corners = object.at("corners");
  if (!corners.raw().is_array() || corners.raw().size() != 3)
    corners.fail("expected 3 corners [[x, y, z], [x, y, z], [x, y, z]]");
  const std::vector<JsonValue> items = corners.elements();
  plane.corner_1 = items[0].vector(Dimension::length);
  plane.corner_2 = items[1].vector(Dimension::length);
  plane.corner_3 = items[2].vector(Dimension::length);
  try {
    plane_from_points(plane.corner_1, plane.corner_2, plane.corner_3);
  } catch (const std::invalid_argument&) {
    corners.fail("the corners are collinear (they span no plane)");
  }
  return plane;
}

std::pair<int, int> read_segment_ellipsoid(const JsonObject& object, const char* segment_key, const char* ellipsoid_key,
                                           const Model& model) {
  const JsonValue segment_value = object.at(segment_key);
  const std::string segment_name = segment_value.text();
  const int segment = read_segment_name(segment_value, model);
  const JsonValue ellipsoid = object.at(ellipsoid_key);
  const auto& ellipsoids = model.segments[segment].ellipsoids;
  const std::string owner = "segment " + in_quotes(segment_name);
  if (ellipsoid.raw().is_string()) {
    const std::string name = ellipsoid.text();
    const auto found =
        std::find_if(ellipsoids.begin(), ellipsoids.end(), [&name](const Ellipsoid& e) { return e.name == name; });
    if (found == ellipsoids.end()) ellipsoid.fail(owner + " has no ellipsoid " + in_quotes(name));
    return {segment, static_cast<int>(found - ellipsoids.begin())};
  }
  if (ellipsoid.raw().is_number_unsigned()) {
    const std::uint64_t index = ellipsoid.raw().get<std::uint64_t>();
    if (index >= ellipsoids.size())
      ellipsoid.fail(owner + " has no ellipsoid " + std::to_string(index) + " (it has " +
                     std::to_string(ellipsoids.size()) + "; indices start at 0)");
    return {segment, static_cast<int>(index)};
  }
  ellipsoid.fail("expected an ellipsoid name or an index from 0");
  return {segment, 0};
}

// The index of the plane a value names.
int read_plane_name(const JsonValue& value, const Model& model) {
  const std::string name = value.text();
  for (int p = 0; p < static_cast<int>(model.planes.size()); ++p)
    if (model.planes[p].name == name) return p;
  value.fail("unknown plane " + in_quotes(name));
  return -1;
}

Contact read_contact(const NamedEntry& entry, const Model& model, const NamedFunctions& functions) {
  const JsonObject object = entry.object();
  const JsonValue type = object.at("type");
  if (std::find(contact_types.begin(), contact_types.end(), type.text()) == contact_types.end())
    type.fail("unknown contact type " + in_quotes(type.text()) + " (expected one of: " + joined(contact_types) + ")");
  const bool pair = type.text() == "ellipsoid_ellipsoid";
  std::vector<std::string> allowed{"name", "notes", "type", "segment", "ellipsoid", "force_deflection",
                                   "energy_absorption", "permanent_set", "friction"};
  if (pair) {
    allowed.insert(allowed.end(), {"other_segment", "other_ellipsoid"});
  } else {
    allowed.insert(allowed.end(), {"plane", "contact_point_factor"});
  }
  check_keys_and_notes(object, allowed);
  Contact contact;
  contact.name = entry.name;
  contact.target = pair ? Contact::Target::ellipsoid : Contact::Target::plane;
  if (!pair) contact.plane = read_plane_name(object.at("plane"), model);
  std::tie(contact.segment, contact.ellipsoid) = read_segment_ellipsoid(object, "segment", "ellipsoid", model);
  if (pair) {
    std::tie(contact.other_segment, contact.other_ellipsoid) =
        read_segment_ellipsoid(object, "other_segment", "other_ellipsoid", model);
    if (contact.other_segment == contact.segment)
      object.at("other_segment").fail("a segment cannot strike its own ellipsoids");
  }

  contact.force_deflection = read_function(object.at("force_deflection"), Dimension::length, Dimension::force, functions);
  contact.has_energy_absorption = read_optional_function(object, "energy_absorption", Dimension::length,
                                                         Dimension::dimensionless, functions, contact.energy_absorption);
  contact.has_permanent_set = read_optional_function(object, "permanent_set", Dimension::length, Dimension::dimensionless,
                                                     functions, contact.permanent_set);
  if (auto friction = object.find("friction"))
    contact.friction = read_function(*friction, Dimension::length, Dimension::dimensionless, functions);
  contact.contact_point_factor = non_negative_or(object, "contact_point_factor", Dimension::dimensionless, 0.0);
  if (contact.contact_point_factor > 1.0) object.at("contact_point_factor").fail("expected a number from 0 to 1");
  return contact;
}

} // namespace cvs
