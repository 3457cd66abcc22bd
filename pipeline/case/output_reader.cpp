#include "pipeline/case/output_reader.hpp"

#include "core/outputs.hpp"
#include "pipeline/case/case_fields.hpp"
#include "pipeline/case/contact_reader.hpp"
#include "pipeline/units/units.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cvs {

namespace {

struct OutputKindInfo {
  const char* name;
  OutputRequest::Kind kind;
  std::vector<std::string> keys;       // besides name, kind, components, unit, notes
  std::vector<std::string> components; // empty: from the joint type
};

const std::vector<OutputKindInfo>& output_kinds() {
  using Kind = OutputRequest::Kind;
  const std::vector<std::string> xyzr{"x", "y", "z", "r"}, xyz{"x", "y", "z"};
  static const std::vector<OutputKindInfo> kinds{
      {"segment_position", Kind::segment_position, {"segment", "point"}, xyzr},
      {"segment_velocity", Kind::segment_velocity, {"segment", "point"}, xyzr},
      {"segment_acceleration", Kind::segment_acceleration, {"segment", "point", "axes"}, xyzr},
      {"accelerometer", Kind::accelerometer, {"segment", "point", "axes_ypr"}, xyzr},
      {"segment_orientation", Kind::segment_orientation, {"segment"}, {"yaw", "pitch", "roll"}},
      {"segment_angular_velocity", Kind::segment_angular_velocity, {"segment", "axes"}, xyz},
      {"segment_angular_acceleration", Kind::segment_angular_acceleration, {"segment", "axes"}, xyz},
      {"joint_angle", Kind::joint_angle, {"joint"}, {}},
      {"joint_force", Kind::joint_force, {"joint"}, xyz},
      {"joint_torque", Kind::joint_torque, {"joint"}, xyz},
      {"energy", Kind::energy, {}, {"kinetic", "potential", "spring", "dissipated", "total"}},
      // The engine's order (core/outputs.cpp output_components): normal force, friction force,
      // the total force on the segment in reference axes, deflection.
      {"contact", Kind::contact, {"contact"}, {"force", "friction", "x", "y", "z", "deflection"}},
      {"relative_orientation", Kind::relative_orientation, {"segment", "relative_to", "frame_ypr"}, {"yaw", "pitch", "roll"}},
      // The engine's order: the line's angle, the segment's rotation less it, the rotation, the length.
      {"potentiometers", Kind::potentiometers, {"segment", "point", "relative_to", "base_point", "frame_ypr"},
       {"phi", "theta", "theta_plus_phi", "radius"}},
      // Quasi-static analyses (core/quasi_static.cpp's order).
      {"airbag", Kind::airbag, {"airbag"}, output_components(Kind::airbag)},
      {"airbag_contact", Kind::airbag_contact, {"airbag", "contact"}, output_components(Kind::airbag_contact)},
      {"prescribed_motion", Kind::prescribed_motion, {"segment"}, output_components(Kind::prescribed_motion)},
      // Harness belts (core/outputs.cpp's order).
      {"belt", Kind::belt, {"belt"}, output_components(Kind::belt)},
      {"tie_point", Kind::tie_point, {"tie"}, output_components(Kind::tie_point)},
      {"standard_belt", Kind::standard_belt, {"belt"}, output_components(Kind::standard_belt)},
      {"plane_forces", Kind::plane_forces, {"plane"}, output_components(Kind::plane_forces)}};
  return kinds;
}

// The engine's list (angles, then the spring axes' rates); a free joint has none.
std::vector<std::string> joint_angle_components(JointType type) {
  if (type == JointType::free) return {};
  return output_components(OutputRequest::Kind::joint_angle, type);
}

// A point of a segment: its name in the segment's "points", or [x, y, z] from the CG (length).
Vec3 read_segment_point(const JsonValue& value, const Segment& segment) {
  if (value.raw().is_string()) {
    const std::string point_name = value.text();
    const auto& points = segment.points;
    const auto found = std::find_if(points.begin(), points.end(), [&](const NamedPoint& p) { return p.name == point_name; });
    if (found == points.end()) value.fail("segment " + in_quotes(segment.name) + " has no point " + in_quotes(point_name));
    return found->position;
  }
  if (!value.raw().is_array()) value.fail("expected a point name or an array of 3 numbers");
  return value.vector(Dimension::length);
}

// One output of the case. A request carries one unit, so an output whose components have
// different dimensions (a contact's forces and its deflection, the potentiometers' angles and
// their radius) becomes one request per run of components of one dimension, with the same name:
// the channels, their order and names are those of the single output.
std::vector<OutputRequest> read_output(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  std::vector<std::string> kind_names;
  for (const auto& info : output_kinds()) kind_names.emplace_back(info.name);
  const std::string kind_name = object.at("kind").choice(kind_names);
  const OutputKindInfo& info =
      *std::find_if(output_kinds().begin(), output_kinds().end(), [&](const auto& k) { return kind_name == k.name; });
  std::vector<std::string> allowed{"name", "kind", "components", "channel_names", "unit", "notes"};
  allowed.insert(allowed.end(), info.keys.begin(), info.keys.end());
  check_keys_and_notes(object, allowed);

  OutputRequest request;
  request.kind = info.kind;
  const JsonValue name = object.at("name");
  request.name = name.text();
  if (request.name.empty() || request.name.find('/') != std::string::npos) name.fail("expected a non-empty name without '/'");
  std::vector<std::string> components = info.components;
  auto has_key = [&info](const char* key) { return std::find(info.keys.begin(), info.keys.end(), key) != info.keys.end(); };
  if (has_key("segment")) request.segment = read_segment_name(object.at("segment"), model);
  if (has_key("joint")) {
    const JsonValue joint = object.at("joint");
    const std::string joint_name = joint.text();
    for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
      if (model.joints[j].name == joint_name) request.joint = j;
    if (request.joint < 0) joint.fail("unknown joint " + in_quotes(joint_name));
    if (info.kind == OutputRequest::Kind::joint_angle) {
      components = joint_angle_components(model.joints[request.joint].type);
      if (components.empty()) joint.fail("a free joint has no joint angles; use segment_orientation");
    }
  }
  if (has_key("airbag")) {
    const JsonValue airbag = object.at("airbag");
    for (int b = 0; b < static_cast<int>(model.airbags.size()); ++b)
      if (model.airbags[b].name == airbag.text()) request.airbag = b;
    if (request.airbag < 0) airbag.fail("unknown air bag " + in_quotes(airbag.text()));
  }
  if (has_key("contact")) {
    const JsonValue contact = object.at("contact");
    const std::string contact_name = contact.text();
    if (request.airbag >= 0) {
      const auto& contacts = model.airbags[request.airbag].contacts;
      for (int c = 0; c < static_cast<int>(contacts.size()); ++c)
        if (contacts[c].name == contact_name) request.contact = c;
      if (request.contact < 0)
        contact.fail("air bag " + in_quotes(model.airbags[request.airbag].name) + " has no contact " + in_quotes(contact_name));
    } else {
      for (int c = 0; c < static_cast<int>(model.contacts.size()); ++c)
        if (model.contacts[c].name == contact_name) request.contact = c;
      if (request.contact < 0) contact.fail("unknown contact " + in_quotes(contact_name));
    }
  }
  // A belt or tie point by its name, unique in the case: its harness and its index in it.
  auto find_in_harnesses = [&model](const JsonValue& value, bool tie, int& harness_index, int& index) {
    for (int h = 0; h < static_cast<int>(model.harnesses.size()); ++h) {
      const Harness& harness = model.harnesses[h];
      const int count = static_cast<int>(tie ? harness.ties.size() : harness.belts.size());
      for (int i = 0; i < count; ++i)
        if ((tie ? harness.ties[i].name : harness.belts[i].name) == value.text()) harness_index = h, index = i;
    }
    if (index < 0) value.fail((tie ? "unknown tie point " : "unknown belt ") + in_quotes(value.text()));
  };
  if (has_key("plane")) request.plane = read_plane_name(object.at("plane"), model);
  if (has_key("belt") && info.kind == OutputRequest::Kind::standard_belt) {
    const JsonValue belt = object.at("belt");
    for (int b = 0; b < static_cast<int>(model.standard_belts.size()); ++b)
      if (model.standard_belts[b].name == belt.text()) request.standard_belt = b;
    if (request.standard_belt < 0) belt.fail("unknown standard belt " + in_quotes(belt.text()));
  } else if (has_key("belt")) {
    find_in_harnesses(object.at("belt"), false, request.harness, request.belt);
  }
  if (has_key("tie")) find_in_harnesses(object.at("tie"), true, request.harness, request.tie);
  if (info.kind == OutputRequest::Kind::prescribed_motion) {
    for (int m = 0; m < static_cast<int>(model.prescribed_motions.size()); ++m)
      if (model.prescribed_motions[m].segment == request.segment) request.motion = m;
    if (request.motion < 0) object.at("segment").fail("segment " + in_quotes(model.segments[request.segment].name) + " has no prescribed motion");
  }
  if (has_key("point")) {
    const auto point = info.kind == OutputRequest::Kind::accelerometer ? std::optional(object.at("point"))
                                                                         : object.find("point");
    if (point) request.point = read_segment_point(*point, model.segments[request.segment]);
  }
  // relative_orientation, potentiometers: the other segment (or the reference), a frame fixed in
  // it and, for the potentiometers, the base point in it.
  if (has_key("relative_to")) {
    const JsonValue other = object.at("relative_to");
    const std::string other_name = other.text();
    if (other_name != reference_name) {
      request.relative_segment = find_segment(model, other_name);
      if (request.relative_segment < 0)
        other.fail("unknown segment " + in_quotes(other_name) + " (expected a segment or \"reference\")");
      if (request.relative_segment == request.segment)
        other.fail("a segment cannot be measured against itself; name another segment or \"reference\"");
    }
  }
  if (has_key("frame_ypr")) request.relative_frame = object.ypr_or_identity("frame_ypr");
  if (has_key("base_point")) {
    const JsonValue base = object.at("base_point");
    if (request.relative_segment == reference_frame) {
      if (base.raw().is_string())
        base.fail("the reference has no named points; give the base point as [x, y, z] in reference axes");
      if (!base.raw().is_array()) base.fail("expected an array of 3 numbers");
      request.relative_point = base.vector(Dimension::length);
    } else {
      request.relative_point = read_segment_point(base, model.segments[request.relative_segment]);
    }
  }
  if (has_key("axes")) {
    if (auto axes = object.find("axes")) request.in_segment_axes = axes->choice({"reference", "segment"}) == "segment";
  }
  if (has_key("axes_ypr")) request.sensor_axes = object.ypr_or_identity("axes_ypr");
  if (auto requested = object.find("components")) {
    std::set<std::string> seen;
    request.components.clear();
    for (const auto& item : requested->elements()) {
      const std::string component = item.choice(components);
      if (!seen.insert(component).second) item.fail("component given twice");
      request.components.push_back(component);
    }
    if (request.components.empty()) requested->fail("expected at least one component");
  } else {
    request.components = components;
  }
  // Channel names in place of "<name>.<component>", one per component.
  std::vector<std::string> channel_names;
  if (auto names = object.find("channel_names")) {
    std::set<std::string> seen;
    for (const auto& item : names->elements()) {
      const std::string channel = item.text();
      if (channel.empty() || channel.find('/') != std::string::npos) item.fail("expected a non-empty name without '/'");
      if (!seen.insert(channel).second) item.fail("channel name given twice");
      channel_names.push_back(channel);
    }
    if (channel_names.size() != request.components.size())
      names->fail("expected one channel name per component (" + std::to_string(request.components.size()) + ")");
  }
  const auto unit = object.find("unit");
  const std::string unit_name = unit ? unit->text() : "SI";
  std::set<Dimension> kind_dimensions;
  for (const auto& component : components) kind_dimensions.insert(output_dimension(request.kind, component));
  std::vector<OutputRequest> runs;
  for (std::size_t k = 0; k < request.components.size(); ++k) {
    const std::string& component = request.components[k];
    OutputUnit resolved;
    try {
      resolved = output_unit(request.kind, component, unit_name);
    } catch (const std::invalid_argument& error) {
      if (kind_dimensions.size() == 1) unit->fail(error.what());
      unit->fail("unit " + in_quotes(unit_name) + " does not fit component " + in_quotes(component) +
                 " (expected one of: SI, " + joined(output_unit_names(output_dimension(request.kind, component))) +
                 "); give it in another output, or use SI");
    }
    if (runs.empty() || runs.back().unit != resolved.name) {
      runs.push_back(request);
      runs.back().components.clear();
      runs.back().unit = resolved.name;
      runs.back().scale = resolved.scale;
    }
    runs.back().components.push_back(component);
    if (!channel_names.empty()) runs.back().channel_names.push_back(channel_names[k]);
  }
  return runs;
}

} // namespace

void read_outputs(const JsonValue& outputs, Model& model) {
  std::set<std::string> names;
  for (const auto& item : outputs.elements()) {
    std::vector<OutputRequest> requests = read_output(item, model);
    if (!names.insert(requests.front().name).second) item.object().at("name").fail("duplicate output name");
    for (auto& request : requests) model.outputs.push_back(std::move(request));
  }
}

} // namespace cvs
