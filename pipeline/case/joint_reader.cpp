#include "pipeline/case/joint_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <map>
#include <set>
#include <utility>

namespace cvs {

namespace {

JointSpring read_spring(const std::optional<JsonValue>& value) {
  JointSpring spring;
  if (!value) return spring;
  const JsonObject object = value->object();
  object.allow_only({"linear", "quadratic", "cubic", "energy_dissipation", "stop"});
  spring.linear = object.quantity_or("linear", Dimension::spring_linear, 0.0);
  if (spring.linear < 0.0)
    object.at("linear").fail("expected a number >= 0 (tabular joint functions, CVS's negative SPRING(1), are not supported)");
  spring.quadratic = object.quantity_or("quadratic", Dimension::spring_quadratic, 0.0);
  spring.cubic = object.quantity_or("cubic", Dimension::spring_cubic, 0.0);
  spring.energy_dissipation = non_negative_or(object, "energy_dissipation", Dimension::dimensionless, 1.0);
  if (spring.energy_dissipation > 1.0) object.at("energy_dissipation").fail("expected a number from 0 to 1");
  spring.stop = non_negative_or(object, "stop", Dimension::angle, 0.0);
  return spring;
}

JointDamping read_damping(const std::optional<JsonValue>& value) {
  JointDamping damping;
  if (!value) return damping;
  const JsonObject object = value->object();
  object.allow_only({"viscous", "coulomb", "full_coulomb_speed", "locked_max_torque", "unlocked_min_torque",
                     "unlocked_min_speed", "restitution"});
  damping.viscous = non_negative_or(object, "viscous", Dimension::viscous, 0.0);
  damping.coulomb = non_negative_or(object, "coulomb", Dimension::torque, 0.0);
  damping.full_coulomb_speed = non_negative_or(object, "full_coulomb_speed", Dimension::angular_speed, 0.0);
  damping.locked_max_torque = non_negative_or(object, "locked_max_torque", Dimension::torque, 0.0);
  damping.unlocked_min_torque = non_negative_or(object, "unlocked_min_torque", Dimension::torque, 0.0);
  damping.unlocked_min_speed = non_negative_or(object, "unlocked_min_speed", Dimension::angular_speed, 0.0);
  damping.restitution = non_negative_or(object, "restitution", Dimension::dimensionless, 0.0);
  if (damping.restitution > 1.0) object.at("restitution").fail("expected a number from 0 to 1");
  return damping;
}

const std::vector<std::string> euler_axis_names{"precession", "nutation", "spin"};

} // namespace

JointEntry read_joint(const NamedEntry& entry) {
  const JsonObject object = entry.object();
  const std::string type = object.at("type").choice({"ball", "pin", "euler", "free"});
  std::vector<std::string> allowed{"name", "notes", "type", "parent", "child"};
  if (type != "free")
    allowed.insert(allowed.end(),
                   {"location_in_parent", "location_in_child", "frame_in_parent_ypr", "frame_in_child_ypr", "locked"});
  if (type == "ball") allowed.insert(allowed.end(), {"flexure", "torsion", "damping"});
  if (type == "pin") allowed.insert(allowed.end(), {"flexure", "damping"});
  if (type == "euler") allowed.insert(allowed.end(), euler_axis_names.begin(), euler_axis_names.end());
  check_keys_and_notes(object, allowed);

  JointEntry result{Joint{}, object, object.at("parent"), object.at("child"), "", "", false};
  Joint& joint = result.joint;
  joint.name = entry.name;
  result.parent_name = result.parent_value.text();
  result.child_name = result.child_value.text();
  if (result.parent_name == result.child_name) result.child_value.fail("a joint cannot connect a segment to itself");
  if (type == "free") {
    joint.type = JointType::free;
    if (result.parent_name != reference_name)
      result.parent_value.fail("a free joint must have \"reference\" as its parent");
    return result;
  }
  joint.location_in_parent = object.vector("location_in_parent", Dimension::length);
  joint.location_in_child = object.vector("location_in_child", Dimension::length);
  joint.frame_in_parent = object.ypr_or_identity("frame_in_parent_ypr");
  joint.frame_in_child = object.ypr_or_identity("frame_in_child_ypr");
  if (type == "ball" || type == "pin") {
    joint.type = type == "ball" ? JointType::ball : JointType::pin;
    joint.axes[0].spring = read_spring(object.find("flexure"));
    if (joint.type == JointType::ball) joint.axes[1].spring = read_spring(object.find("torsion"));
    joint.axes[0].damping = read_damping(object.find("damping"));
    joint.initially_locked[0] = object.boolean_or("locked", false);
  } else {
    joint.type = JointType::euler;
    for (int axis = 0; axis < 3; ++axis) {
      const auto value = object.find(euler_axis_names[axis]);
      if (!value) continue;
      const JsonObject fields = value->object();
      fields.allow_only({"spring", "damping", "symmetry_center", "permanently_locked"});
      joint.axes[axis].spring = read_spring(fields.find("spring"));
      joint.axes[axis].damping = read_damping(fields.find("damping"));
      joint.symmetry_center[axis] = fields.quantity_or("symmetry_center", Dimension::angle, 0.0);
      joint.permanently_locked[axis] = fields.boolean_or("permanently_locked", false);
    }
    if (auto locked = object.find("locked")) joint.initially_locked = locked->booleans();
  }
  // CVS lists a joint to the reference with the segment as its proximal side: store it reversed.
  if (result.child_name == reference_name) {
    if (joint.type == JointType::euler)
      result.child_value.fail("an euler joint to the reference must be written with \"parent\": \"reference\"");
    std::swap(result.parent_name, result.child_name);
    std::swap(result.parent_value, result.child_value);
    std::swap(joint.location_in_parent, joint.location_in_child);
    std::swap(joint.frame_in_parent, joint.frame_in_child);
    joint.proximal_is_child = true;
    result.written_reversed = true;
  }
  return result;
}

// Resolves segment names, adds the implicit free joints and puts the joints in tree order.
std::vector<JointSource> connect_joints(Model& model, std::vector<JointEntry> entries) {
  std::map<std::string, int> segment_index;
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s) segment_index[model.segments[s].name] = s;
  auto resolve = [&segment_index](const JsonValue& value, const std::string& name) {
    if (name == reference_name) return reference_frame;
    const auto found = segment_index.find(name);
    if (found == segment_index.end()) value.fail("unknown segment " + in_quotes(name));
    return found->second;
  };
  std::vector<int> joint_of_child(model.segments.size(), -1);
  std::set<std::string> joint_names;
  for (int j = 0; j < static_cast<int>(entries.size()); ++j) {
    JointEntry& entry = entries[j];
    entry.joint.parent = resolve(entry.parent_value, entry.parent_name);
    entry.joint.child = resolve(entry.child_value, entry.child_name);
    if (entry.joint.child == reference_frame) entry.child_value.fail("the reference cannot be a joint's child here");
    int& owner = joint_of_child[entry.joint.child];
    if (owner != -1)
      entry.child_value.fail("segment " + in_quotes(entry.child_name) + " already has joint " +
                             in_quotes(entries[owner].joint.name) + " (each segment has exactly one joint)");
    owner = j;
    joint_names.insert(entry.joint.name);
  }
  // Candidates in listed order: implicit free joints first, then the case's joints.
  std::vector<Joint> joints;
  std::vector<JointSource> sources;
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s) {
    if (joint_of_child[s] != -1) continue;
    Joint free_joint;
    free_joint.name = model.segments[s].name + ".free";
    free_joint.type = JointType::free;
    free_joint.parent = reference_frame;
    free_joint.child = s;
    if (joint_names.count(free_joint.name))
      throw CaseError(entries.front().object.file(), "",
                      "segment " + in_quotes(model.segments[s].name) + " has no joint, and its implicit joint name " +
                          in_quotes(free_joint.name) + " is taken");
    joints.push_back(free_joint);
    sources.push_back({});
  }
  for (auto& entry : entries) {
    joints.push_back(entry.joint);
    sources.push_back({entry.object, entry.written_reversed});
  }
  // Tree order, stable: repeatedly take, in listed order, every joint whose parent is placed.
  std::vector<bool> segment_placed(model.segments.size(), false), taken(joints.size(), false);
  std::vector<int> order;
  for (bool progress = true; progress && order.size() < joints.size();) {
    progress = false;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (taken[j] || (joints[j].parent != reference_frame && !segment_placed[joints[j].parent])) continue;
      taken[j] = true;
      segment_placed[joints[j].child] = true;
      order.push_back(static_cast<int>(j));
      progress = true;
    }
  }
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (!taken[j])
      sources[j].object->fail("joint " + in_quotes(joints[j].name) +
                              " is part of a closed loop of segments not connected to the reference");
  std::vector<JointSource> ordered_sources;
  for (int j : order) {
    model.joints.push_back(joints[j]);
    ordered_sources.push_back(sources[j]);
  }
  return ordered_sources;
}

} // namespace cvs
