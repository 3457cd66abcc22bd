#include "pipeline/case/segment_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <set>
#include <string>

namespace cvs {

Segment read_segment(const NamedEntry& entry) {
  const JsonObject object = entry.object();
  check_keys_and_notes(object,
                       {"name", "notes", "weight", "mass", "inertia", "principal_axes_ypr", "ellipsoids", "points"});
  Segment segment;
  segment.name = entry.name;
  const auto weight = object.find("weight"), mass = object.find("mass");
  if (weight && mass) object.fail("give either \"weight\" or \"mass\", not both (a patch can delete one with null)");
  if (!weight && !mass) object.fail("missing required field \"weight\" (or \"mass\")");
  if (weight) segment.mass = weight->units().mass_of_weight(weight->number());
  else segment.mass = mass->quantity(Dimension::mass);
  if (!(segment.mass > 0.0)) (weight ? *weight : *mass).fail("expected a positive number");
  segment.principal_moments = positive_vector(object, "inertia", Dimension::moment_of_inertia);
  segment.principal_axes = object.ypr_or_identity("principal_axes_ypr");
  if (auto ellipsoids = object.find("ellipsoids")) {
    std::set<std::string> names;
    for (const auto& item : ellipsoids->elements()) {
      const JsonObject fields = item.object();
      fields.allow_only({"name", "semi_axes", "center", "orientation_ypr"});
      Ellipsoid ellipsoid;
      ellipsoid.name = fields.text("name");
      if (!names.insert(ellipsoid.name).second) fields.at("name").fail("duplicate ellipsoid name");
      ellipsoid.semi_axes = positive_vector(fields, "semi_axes", Dimension::length);
      ellipsoid.center = fields.vector_or("center", Dimension::length, Vec3::Zero());
      ellipsoid.orientation = fields.ypr_or_identity("orientation_ypr");
      segment.ellipsoids.push_back(ellipsoid);
    }
  }
  if (auto points = object.find("points")) {
    std::set<std::string> names;
    for (const auto& item : points->elements()) {
      const JsonObject fields = item.object();
      fields.allow_only({"name", "position"});
      NamedPoint point;
      point.name = fields.text("name");
      if (!names.insert(point.name).second) fields.at("name").fail("duplicate point name");
      point.position = fields.vector("position", Dimension::length);
      segment.points.push_back(point);
    }
  }
  return segment;
}

} // namespace cvs
