#include "pipeline/case/case_loader.hpp"

#include "core/outputs.hpp"

#include "core/force_function.hpp"
#include "core/kinematics.hpp"
#include "core/plane_geometry.hpp"
#include "core/rotation.hpp"
#include "core/joint_coordinates.hpp"
#include "pipeline/json/json_reader.hpp"
#include "pipeline/units/units.hpp"
#include "pipeline/case/effect_loader.hpp"

#include <algorithm>
#include <tuple>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

namespace cvs {

namespace {

using Path = std::filesystem::path;

// Top-level keys of a case, and the subset an included (model) file may use.
const std::vector<std::string> case_keys{"name",     "description", "notes",         "units",   "include",
                                         "exclude",  "gravity",     "segments",      "joints",  "planes",
                                         "functions", "contacts",   "initial_state", "vehicle", "solver",
                                         "outputs",  "scalars",     "comparisons",   "scalar_comparisons",
                                         "injury",   "effects",     "airbags",       "prescribed_motions",
                                         "plots"};
const std::vector<std::string> model_file_keys{"name",     "description", "notes",  "units",     "include",
                                               "exclude",  "segments",    "joints", "planes",    "functions",
                                               "contacts"};

const std::string reference_name = "reference";

std::string in_quotes(const std::string& text) { return "\"" + text + "\""; }

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// ---- Files, includes, merge patches and exclusions ---------------------------------------------

// A named entry (segment, joint, plane, contact or function) with the layers of every file that
// wrote it (bottom first): the defining file, then each including file that patched it.
struct Entry {
  std::string name;
  std::vector<JsonLayer> layers;
  bool keyed = false; // named by its key in an object ("functions"), not by a "name" member
  JsonObject object() const { return JsonObject(layers); }
  JsonValue value() const { return JsonValue(layers); }
  // Where the entry's name was first written, for "defined twice" errors.
  JsonValue name_value() const {
    const JsonLayer& defining = layers.front();
    if (keyed) return JsonValue({{defining.value, defining.file, defining.pointer, false}});
    return JsonValue({{&(*defining.value)["name"], defining.file, child_pointer(defining.pointer, "name"), false}});
  }
};

struct FileEntries {
  std::vector<Entry> segments;
  std::vector<Entry> joints;
  std::vector<Entry> planes;
  std::vector<Entry> contacts;
  std::vector<Entry> functions;
};

JsonValue root_of(const std::shared_ptr<JsonFile>& file) { return JsonValue({{&file->document, file, "", false}}); }

UnitSystem read_units(const JsonValue& value) {
  const JsonObject units = value.object();
  units.allow_only({"length", "force", "time", "angle"});
  UnitSystem system;
  const std::vector<std::pair<std::string, Dimension>> bases{
      {"length", Dimension::length}, {"force", Dimension::force}, {"time", Dimension::time}, {"angle", Dimension::angle}};
  std::vector<std::string> names;
  for (const auto& [key, dimension] : bases) {
    const JsonValue name = units.at(key);
    try {
      base_unit_factor(dimension, name.text());
    } catch (const std::invalid_argument& error) {
      name.fail(error.what());
    }
    names.push_back(name.text());
  }
  return make_unit_system(names[0], names[1], names[2], names[3]);
}

// The merged "parent" or "child" of a joint entry (or "segment", "plane" of a contact), if it is a
// string (checked properly later).
std::string end_name(const Entry& entry, const std::string& key) {
  const auto value = entry.object().find(key);
  return value && value->raw().is_string() ? value->raw().get<std::string>() : std::string();
}

class CaseFiles {
 public:
  explicit CaseFiles(LoadedCase& loaded) : loaded_(loaded) {}

  // Reads and parses one file, recording its bytes for the input hash.
  std::shared_ptr<JsonFile> read(const Path& path, const JsonValue* included_from) {
    std::ifstream stream(path, std::ios::binary);
    if (!stream) {
      if (included_from) included_from->fail("cannot read included file " + path.string());
      throw CaseError(path, "", "cannot read file");
    }
    std::ostringstream bytes;
    bytes << stream.rdbuf();
    auto file = std::make_shared<JsonFile>();
    file->path = path;
    const std::string text = bytes.str();
    loaded_.files_read.push_back(path);
    loaded_.sha256_input += text;
    file->document = parse_json_text(text, path);
    files_.push_back(file);
    return file;
  }

  // The segments and joints a file defines, its includes first; sets the file's units.
  FileEntries entries(const std::shared_ptr<JsonFile>& file, bool is_case) {
    const JsonObject top = root_of(file).object();
    if (!is_case)
      for (const auto& key : top.keys())
        if (std::find(case_keys.begin(), case_keys.end(), key) != case_keys.end() &&
            std::find(model_file_keys.begin(), model_file_keys.end(), key) == model_file_keys.end())
          top.find(key)->fail("only the top-level case may set this (this file is included)");
    top.allow_only(is_case ? case_keys : model_file_keys);
    top.text("name");
    if (auto description = top.find("description")) description->text();
    if (auto notes = top.find("notes")) notes->check_notes();
    file->units = read_units(top.at("units"));

    FileEntries included;
    if (auto includes = top.find("include")) {
      include_stack_.push_back(std::filesystem::weakly_canonical(file->path));
      for (const auto& item : includes->elements()) {
        const Path path = (file->path.parent_path() / item.text()).lexically_normal();
        const Path canonical = std::filesystem::weakly_canonical(path);
        if (std::find(include_stack_.begin(), include_stack_.end(), canonical) != include_stack_.end())
          item.fail("include cycle: " + path.string() + " is already being read");
        FileEntries sub = entries(read(path, &item), false);
        append_unique(included.segments, std::move(sub.segments), "segment");
        append_unique(included.joints, std::move(sub.joints), "joint");
        append_unique(included.planes, std::move(sub.planes), "plane");
        append_unique(included.contacts, std::move(sub.contacts), "contact");
        append_unique(included.functions, std::move(sub.functions), "function");
      }
      include_stack_.pop_back();
    }
    if (auto excludes = top.find("exclude")) exclude(included, *excludes);
    add_own(included.segments, top.find("segments"), file, "segment");
    add_own(included.joints, top.find("joints"), file, "joint");
    add_own(included.planes, top.find("planes"), file, "plane");
    add_own(included.contacts, top.find("contacts"), file, "contact");
    add_own_functions(included.functions, top.find("functions"), file);
    return included;
  }

 private:
  static void append_unique(std::vector<Entry>& into, std::vector<Entry> more, const std::string& what) {
    for (auto& entry : more) {
      for (const auto& existing : into)
        if (existing.name == entry.name)
          entry.name_value().fail(what + " " + in_quotes(entry.name) + " is also defined in " +
                                  existing.layers.front().file->path.string());
      into.push_back(std::move(entry));
    }
  }

  // Drops included segments, joints, planes and contacts by name; joints and contacts left
  // hanging by a dropped segment (or plane) go too, with a warning. Functions stay: unused ones
  // are harmless.
  void exclude(FileEntries& included, const JsonValue& names) {
    std::map<std::string, std::string> excluded_segments, excluded_planes; // name -> pointer of its exclude item
    for (const auto& item : names.elements()) {
      const std::string name = item.text();
      auto named = [&name](const Entry& entry) { return entry.name == name; };
      auto found_in = [&named](const std::vector<Entry>& entries) {
        return std::any_of(entries.begin(), entries.end(), named);
      };
      const bool segment_found = found_in(included.segments), plane_found = found_in(included.planes);
      if (!segment_found && !found_in(included.joints) && !plane_found && !found_in(included.contacts))
        item.fail("no included segment, joint, plane or contact is named " + in_quotes(name));
      std::erase_if(included.segments, named);
      std::erase_if(included.joints, named);
      std::erase_if(included.planes, named);
      std::erase_if(included.contacts, named);
      if (segment_found) excluded_segments[name] = item.pointer();
      if (plane_found) excluded_planes[name] = item.pointer();
    }
    std::erase_if(included.contacts, [&](const Entry& contact) {
      const std::string segment = end_name(contact, "segment"), plane = end_name(contact, "plane");
      const bool segment_gone = excluded_segments.count(segment) > 0;
      if (!segment_gone && excluded_planes.count(plane) == 0) return false;
      const std::string gone = segment_gone ? segment : plane;
      loaded_.warnings.push_back(names.file().string() + ": " +
                                 (segment_gone ? excluded_segments[gone] : excluded_planes[gone]) + ": contact " +
                                 in_quotes(contact.name) + " dropped: its " + (segment_gone ? "segment " : "plane ") +
                                 in_quotes(gone) + " is excluded");
      return true;
    });
    std::erase_if(included.joints, [&](const Entry& joint) {
      const std::string parent = end_name(joint, "parent"), child = end_name(joint, "child");
      const bool parent_gone = excluded_segments.count(parent) > 0, child_gone = excluded_segments.count(child) > 0;
      if (!parent_gone && !child_gone) return false;
      const std::string gone = parent_gone ? parent : child;
      std::string warning = names.file().string() + ": " + excluded_segments[gone] + ": joint " + in_quotes(joint.name) +
                            " dropped: its " + (parent_gone ? "parent " : "child ") + in_quotes(gone) + " is excluded";
      const std::string kept = parent_gone ? child : parent;
      if (parent_gone && !child_gone && kept != reference_name)
        warning += "; segment " + in_quotes(kept) + " is left without a joint (it gets a free joint unless one is given)";
      loaded_.warnings.push_back(warning);
      return true;
    });
  }

  // This file's own entries: a name already included patches that entry, a new name adds one.
  static void add_own(std::vector<Entry>& entries, const std::optional<JsonValue>& list,
                      const std::shared_ptr<JsonFile>& file, const std::string& what) {
    if (!list) return;
    const std::size_t included_count = entries.size();
    std::set<std::string> written_here;
    for (const auto& item : list->elements()) {
      const JsonObject object = item.object();
      const JsonValue name_value = object.at("name");
      const std::string name = name_value.text();
      if (name == reference_name || name.empty()) name_value.fail("reserved or empty " + what + " name");
      if (!written_here.insert(name).second) name_value.fail(what + " " + in_quotes(name) + " is given twice in this file");
      auto existing = std::find_if(entries.begin(), entries.begin() + included_count,
                                   [&name](const Entry& entry) { return entry.name == name; });
      if (existing != entries.begin() + included_count) {
        existing->layers.push_back({&item.raw(), file, item.pointer(), true});
      } else {
        entries.push_back({name, {{&item.raw(), file, item.pointer(), false}}});
      }
    }
  }

  // This file's "functions" object: a name already included patches that function, a new one adds it.
  static void add_own_functions(std::vector<Entry>& entries, const std::optional<JsonValue>& functions,
                                const std::shared_ptr<JsonFile>& file) {
    if (!functions) return;
    const std::size_t included_count = entries.size();
    const JsonObject by_name = functions->object();
    for (const auto& name : by_name.keys()) {
      const JsonValue item = *by_name.find(name);
      if (name.empty()) item.fail("empty function name");
      if (!item.raw().is_object())
        item.fail("expected a function object ({\"constant\": ..}, {\"table\": ..}, {\"polynomial\": ..} or "
                  "{\"parts\": ..})");
      auto existing = std::find_if(entries.begin(), entries.begin() + included_count,
                                   [&name](const Entry& entry) { return entry.name == name; });
      if (existing != entries.begin() + included_count) {
        existing->layers.push_back({&item.raw(), file, item.pointer(), true});
      } else {
        entries.push_back({name, {{&item.raw(), file, item.pointer(), false}}, true});
      }
    }
  }

  LoadedCase& loaded_;
  std::vector<Path> include_stack_;
  std::vector<std::shared_ptr<JsonFile>> files_; // keeps every document alive while layers point into it
};

// ---- Segments ---------------------------------------------------------------------------------

double non_negative_or(const JsonObject& object, const std::string& key, Dimension dimension, double fallback) {
  const auto value = object.find(key);
  if (!value) return fallback;
  const double quantity = value->quantity(dimension);
  if (quantity < 0.0) value->fail("expected a number >= 0");
  return quantity;
}

Vec3 positive_vector(const JsonObject& object, const std::string& key, Dimension dimension) {
  const JsonValue value = object.at(key);
  const Vec3 vector = value.vector(dimension);
  if (!(vector.minCoeff() > 0.0)) value.fail("expected 3 positive numbers");
  return vector;
}

Segment read_segment(const Entry& entry) {
  const JsonObject object = entry.object();
  object.allow_only({"name", "notes", "weight", "mass", "inertia", "principal_axes_ypr", "ellipsoids", "points"});
  if (auto notes = object.find("notes")) notes->check_notes();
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

// ---- Joints -----------------------------------------------------------------------------------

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

// A joint as written, before its segment names are resolved.
struct JointEntry {
  Joint joint;
  JsonObject object;
  JsonValue parent_value, child_value;
  std::string parent_name, child_name; // in the engine's sense (reference first)
  bool written_reversed = false;       // CVS order: "child": "reference"
};

JointEntry read_joint(const Entry& entry) {
  const JsonObject object = entry.object();
  const std::string type = object.at("type").choice({"ball", "pin", "euler", "free"});
  std::vector<std::string> allowed{"name", "notes", "type", "parent", "child"};
  if (type != "free")
    allowed.insert(allowed.end(),
                   {"location_in_parent", "location_in_child", "frame_in_parent_ypr", "frame_in_child_ypr", "locked"});
  if (type == "ball") allowed.insert(allowed.end(), {"flexure", "torsion", "damping"});
  if (type == "pin") allowed.insert(allowed.end(), {"flexure", "damping"});
  if (type == "euler") allowed.insert(allowed.end(), euler_axis_names.begin(), euler_axis_names.end());
  object.allow_only(allowed);
  if (auto notes = object.find("notes")) notes->check_notes();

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

// Where a model joint came from: its case entry, or nothing for an implicit free joint.
struct JointSource {
  std::optional<JsonObject> object;
  bool written_reversed = false;
};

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

// ---- Initial state ----------------------------------------------------------------------------

void read_initial_state(const std::optional<JsonValue>& value, Model& model, const std::vector<JointSource>& sources) {
  const int joint_count = static_cast<int>(model.joints.size());
  std::map<std::string, int> segment_index, joint_index;
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s) segment_index[model.segments[s].name] = s;
  for (int j = 0; j < joint_count; ++j) joint_index[model.joints[j].name] = j;
  std::vector<int> joint_of_segment(model.segments.size(), -1);
  for (int j = 0; j < joint_count; ++j) joint_of_segment[model.joints[j].child] = j;

  std::vector<std::optional<JsonObject>> segment_entries(model.segments.size()), joint_entries(joint_count);
  if (value) {
    const JsonObject object = value->object();
    object.allow_only({"segments", "joints"});
    if (auto segments = object.find("segments")) {
      const JsonObject by_name = segments->object();
      for (const auto& name : by_name.keys()) {
        const JsonValue item = *by_name.find(name);
        const auto found = segment_index.find(name);
        if (found == segment_index.end()) item.fail("unknown segment " + in_quotes(name));
        const JsonObject fields = item.object();
        const Joint& joint = model.joints[joint_of_segment[found->second]];
        if (joint.type == JointType::free) {
          fields.allow_only({"orientation_ypr", "angular_velocity", "position", "velocity"});
        } else {
          for (const char* key : {"position", "velocity"})
            if (auto field = fields.find(key))
              field->fail(std::string(key) + " is only for a segment on a free joint; " + in_quotes(name) +
                          " is the child of joint " + in_quotes(joint.name));
          fields.allow_only({"orientation_ypr", "angular_velocity"});
        }
        segment_entries[found->second] = fields;
      }
    }
    if (auto joints = object.find("joints")) {
      const JsonObject by_name = joints->object();
      for (const auto& name : by_name.keys()) {
        const JsonValue item = *by_name.find(name);
        const auto found = joint_index.find(name);
        if (found == joint_index.end()) item.fail("unknown joint " + in_quotes(name));
        const JsonObject fields = item.object();
        const Joint& joint = model.joints[found->second];
        switch (joint.type) {
          case JointType::free:
            item.fail("give the initial state of a free joint's segment under /initial_state/segments/" +
                      model.segments[joint.child].name);
          case JointType::ball: fields.allow_only({"rotation_ypr", "angular_velocity"}); break;
          case JointType::pin: fields.allow_only({"angle", "rate"}); break;
          case JointType::euler: fields.allow_only({"angles", "rates"}); break;
        }
        const auto& segment_entry = segment_entries[joint.child];
        if (segment_entry && (segment_entry->has("orientation_ypr") || segment_entry->has("angular_velocity")))
          item.fail("both this joint's coordinates and the attitude of its child segment (" + segment_entry->pointer() +
                    ") are given; give one");
        joint_entries[found->second] = fields;
      }
    }
  }

  // Tree order: every parent's absolute motion is known before its children's joints.
  std::vector<SegmentAttitude> motion(model.segments.size());
  model.initial_state.assign(joint_count, JointInitialState{});
  for (int j = 0; j < joint_count; ++j) {
    const Joint& joint = model.joints[j];
    const SegmentAttitude parent = joint.parent == reference_frame ? SegmentAttitude{} : motion[joint.parent];
    const auto& segment_entry = segment_entries[joint.child];
    const auto& joint_entry = joint_entries[j];
    JointInitialState& state = model.initial_state[j];
    const bool absolute = segment_entry && (segment_entry->has("orientation_ypr") ||
                                            segment_entry->has("angular_velocity") || joint.type == JointType::free);
    if (absolute) {
      SegmentAttitude child;
      child.attitude = segment_entry->ypr_or_identity("orientation_ypr");
      child.angular_velocity = segment_entry->vector_or("angular_velocity", Dimension::angular_speed, Vec3::Zero());
      try {
        state = joint_state_from_segments(joint, parent, child);
      } catch (const std::invalid_argument& error) {
        segment_entry->fail(std::string("joint ") + in_quotes(joint.name) + ": " + error.what());
      }
      if (joint.type == JointType::free) {
        state.position = segment_entry->vector_or("position", Dimension::length, Vec3::Zero());
        state.linear_velocity = segment_entry->vector_or("velocity", Dimension::linear_speed, Vec3::Zero());
      }
    } else {
      // The joint's own coordinates, in the case's sense; absent ones are zero (Euler: the centre).
      const bool reversed = sources[j].written_reversed;
      switch (joint.type) {
        case JointType::free: break;
        case JointType::ball: {
          const Mat3 rotation = joint_entry ? joint_entry->ypr_or_identity("rotation_ypr") : Mat3::Identity();
          const Vec3 rate = joint_entry ? joint_entry->vector_or("angular_velocity", Dimension::angular_speed, Vec3::Zero())
                                        : Vec3::Zero();
          state.relative_rotation = reversed ? Mat3(rotation.transpose()) : rotation;
          state.rates = reversed ? Vec3(-(rotation.transpose() * rate)) : rate;
          break;
        }
        case JointType::pin: {
          const double sign = reversed ? -1.0 : 1.0;
          state.angles[0] = sign * (joint_entry ? joint_entry->quantity_or("angle", Dimension::angle, 0.0) : 0.0);
          state.rates[0] = sign * (joint_entry ? joint_entry->quantity_or("rate", Dimension::angular_speed, 0.0) : 0.0);
          state.relative_rotation = passive_y(state.angles[0]);
          break;
        }
        case JointType::euler: {
          state.angles = joint_entry ? joint_entry->vector_or("angles", Dimension::angle, joint.symmetry_center)
                                     : joint.symmetry_center;
          state.rates = joint_entry ? joint_entry->vector_or("rates", Dimension::angular_speed, Vec3::Zero())
                                    : Vec3::Zero();
          state.relative_rotation = euler_joint_rotation(state.angles);
          break;
        }
      }
    }
    motion[joint.child] = child_attitude_from_joint(joint, state, parent);
  }
}

// ---- Functions, planes, contacts --------------------------------------------------------------

// The named functions of the case and its includes (merged by name), read at each use: a
// function's numbers take the dimensions of the place that uses it (force against length for a
// force-deflection function, a factor against length for R, G and friction), each in the units of
// the file that wrote it.
using NamedFunctions = std::map<std::string, JsonValue>;

const std::vector<std::string> function_kinds{"constant", "table", "polynomial", "parts"};
const std::vector<std::string> part_kinds{"constant", "table", "polynomial"};

// The one kind key of a function object (or of one of its parts).
std::string function_kind(const JsonObject& object, const std::vector<std::string>& kinds) {
  std::vector<std::string> present, quoted;
  for (const auto& kind : kinds)
    if (object.has(kind)) {
      present.push_back(kind);
      quoted.push_back(in_quotes(kind));
    }
  if (present.size() == 1) return present.front();
  if (present.empty()) object.fail("expected a function: an object with one of " + joined(kinds));
  object.fail("give exactly one of " + joined(kinds) + " (found " + joined(quoted) + ")");
}

// One part of a function. Tables end at their last x; polynomials need an "end"; a constant
// needs one only when another part follows it.
FunctionPart read_function_part(const JsonObject& object, const std::string& kind, Dimension x, Dimension y,
                                bool in_parts, bool is_last) {
  FunctionPart part;
  if (kind == "constant") {
    part.kind = FunctionPart::Kind::constant;
    part.value = object.quantity("constant", y);
    if (in_parts) {
      if (auto end = object.find("end")) part.end = end->quantity(x);
      else if (!is_last) object.fail("a constant part followed by another part needs an \"end\"");
    }
  } else if (kind == "table") {
    part.kind = FunctionPart::Kind::table;
    const JsonValue table = object.at("table");
    const std::vector<JsonValue> points = table.elements();
    if (points.size() < 2) table.fail("expected at least 2 points [x, y]");
    for (const auto& point : points) {
      if (!point.raw().is_array() || point.raw().size() != 2) point.fail("expected a point [x, y]");
      const std::vector<JsonValue> xy = point.elements();
      const double at = xy[0].quantity(x);
      if (!part.x.empty() && !(at > part.x.back())) xy[0].fail("x must increase strictly along the table");
      part.x.push_back(at);
      part.y.push_back(xy[1].quantity(y));
    }
    part.end = part.x.back();
  } else {
    part.kind = FunctionPart::Kind::polynomial;
    const JsonValue coefficients = object.at("polynomial");
    const std::vector<JsonValue> items = coefficients.elements();
    if (items.empty() || items.size() > 6) coefficients.fail("expected 1 to 6 coefficients c0 .. c5");
    // F = sum c_i x^i: c_i is in units of y / x^i.
    for (std::size_t i = 0; i < items.size(); ++i) {
      const UnitSystem& units = items[i].units();
      part.coefficients[i] = items[i].number() * units.factor(y) / std::pow(units.factor(x), static_cast<double>(i));
    }
    part.end = object.quantity("end", x);
  }
  return part;
}

ForceFunction read_function_object(const JsonValue& value, Dimension x, Dimension y) {
  const JsonObject object = value.object();
  const std::string kind = function_kind(object, function_kinds);
  std::vector<std::string> allowed{kind, "start", "notes"};
  if (kind == "polynomial") allowed.push_back("end");
  object.allow_only(allowed);
  if (auto notes = object.find("notes")) notes->check_notes();
  ForceFunction function;
  function.start = object.quantity_or("start", x, 0.0);
  if (kind == "parts") {
    const JsonValue parts = object.at("parts");
    const std::vector<JsonValue> items = parts.elements();
    if (items.empty() || items.size() > 2) parts.fail("expected 1 or 2 parts");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const JsonObject part = items[i].object();
      const std::string part_kind = function_kind(part, part_kinds);
      std::vector<std::string> part_allowed{part_kind, "notes"};
      if (part_kind != "table") part_allowed.push_back("end");
      part.allow_only(part_allowed);
      if (auto notes = part.find("notes")) notes->check_notes();
      function.parts.push_back(read_function_part(part, part_kind, x, y, true, i + 1 == items.size()));
    }
  } else {
    function.parts.push_back(read_function_part(object, kind, x, y, false, true));
    if (kind == "polynomial" && !(function.parts[0].end > function.start))
      object.at("end").fail("expected an end beyond the start");
  }
  try {
    validate(function);
  } catch (const std::invalid_argument& error) {
    value.fail(error.what());
  }
  return function;
}

// A function slot: a named function (string) or an inline function object.
ForceFunction read_function(const JsonValue& value, Dimension x, Dimension y, const NamedFunctions& functions) {
  if (value.raw().is_string()) {
    const std::string name = value.text();
    const auto found = functions.find(name);
    if (found == functions.end()) value.fail("unknown function " + in_quotes(name));
    return read_function_object(found->second, x, y);
  }
  if (!value.raw().is_object()) value.fail("expected a function name or a function object");
  return read_function_object(value, x, y);
}

Plane read_plane(const Entry& entry) {
  const JsonObject object = entry.object();
  object.allow_only({"name", "notes", "corners"});
  if (auto notes = object.find("notes")) notes->check_notes();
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

const std::vector<std::string> contact_types{"ellipsoid_plane", "ellipsoid_ellipsoid"};

// A segment by name, and one of its ellipsoids by name or by its index (from 0) in its list.
std::pair<int, int> read_segment_ellipsoid(const JsonObject& object, const char* segment_key, const char* ellipsoid_key,
                                           const Model& model) {
  const JsonValue segment_value = object.at(segment_key);
  const std::string segment_name = segment_value.text();
  int segment = -1;
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s)
    if (model.segments[s].name == segment_name) segment = s;
  if (segment < 0) segment_value.fail("unknown segment " + in_quotes(segment_name));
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

Contact read_contact(const Entry& entry, const Model& model, const NamedFunctions& functions) {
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
  object.allow_only(allowed);
  if (auto notes = object.find("notes")) notes->check_notes();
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
  if (auto r = object.find("energy_absorption")) {
    contact.has_energy_absorption = true;
    contact.energy_absorption = read_function(*r, Dimension::length, Dimension::dimensionless, functions);
  }
  if (auto g = object.find("permanent_set")) {
    contact.has_permanent_set = true;
    contact.permanent_set = read_function(*g, Dimension::length, Dimension::dimensionless, functions);
  }
  if (auto friction = object.find("friction"))
    contact.friction = read_function(*friction, Dimension::length, Dimension::dimensionless, functions);
  contact.contact_point_factor = non_negative_or(object, "contact_point_factor", Dimension::dimensionless, 0.0);
  if (contact.contact_point_factor > 1.0) object.at("contact_point_factor").fail("expected a number from 0 to 1");
  return contact;
}

// ---- Air bags and prescribed motions ----------------------------------------------------------

// A bag's contact: a plane of the case, or a segment's ellipsoid.
AirbagContact read_airbag_contact(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  object.allow_only({"name", "notes", "plane", "segment", "ellipsoid"});
  if (auto notes = object.find("notes")) notes->check_notes();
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
  object.allow_only({"name", "notes", "semi_axes", "center", "orientation_ypr", "weight", "ambient_pressure",
                     "initial_gauge_pressure", "polytropic_exponent", "travel_direction", "lens", "friction",
                     "contacts"});
  if (auto notes = object.find("notes")) notes->check_notes();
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
  if (auto direction = object.find("travel_direction")) {
    const Vec3 vector = direction->vector(Dimension::dimensionless);
    if (!(vector.norm() > 0.0)) direction->fail("expected a non-zero vector");
    bag.travel_direction = vector.normalized();
  }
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

// A segment's stroke: displacement against time along a direction.
PrescribedMotion read_prescribed_motion(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  object.allow_only({"segment", "notes", "direction", "time", "displacement"});
  if (auto notes = object.find("notes")) notes->check_notes();
  PrescribedMotion motion;
  const JsonValue segment = object.at("segment");
  motion.segment = -1;
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s)
    if (model.segments[s].name == segment.text()) motion.segment = s;
  if (motion.segment < 0) segment.fail("unknown segment " + in_quotes(segment.text()));
  const JsonValue direction = object.at("direction");
  const Vec3 vector = direction.vector(Dimension::dimensionless);
  if (!(vector.norm() > 0.0)) direction.fail("expected a non-zero vector");
  motion.direction = vector.normalized();
  const JsonValue time = object.at("time"), displacement = object.at("displacement");
  motion.time = time.numbers(Dimension::time);
  motion.displacement = displacement.numbers(Dimension::length);
  if (motion.time.size() < 2) time.fail("expected at least 2 times");
  if (motion.displacement.size() != motion.time.size()) displacement.fail("expected as many values as \"time\" has");
  for (std::size_t i = 1; i < motion.time.size(); ++i)
    if (!(motion.time[i] > motion.time[i - 1])) time.elements()[i].fail("times must increase");
  return motion;
}

// ---- Vehicle, solver, outputs -----------------------------------------------------------------

VehicleMotion read_vehicle(const JsonValue& value) {
  const JsonObject object = value.object();
  const std::string kind = object.at("kind").choice({"half_sine", "table"});
  VehicleMotion vehicle;
  if (auto direction = object.find("direction")) {
    const Vec3 vector = direction->vector(Dimension::dimensionless);
    if (!(vector.norm() > 0.0)) direction->fail("expected a non-zero vector");
    vehicle.direction = vector.normalized();
  }
  if (kind == "half_sine") {
    object.allow_only({"kind", "direction", "initial_speed", "duration"});
    vehicle.kind = VehicleMotion::Kind::half_sine;
    vehicle.initial_speed = object.quantity("initial_speed", Dimension::linear_speed);
    vehicle.duration = object.quantity("duration", Dimension::time);
    if (!(vehicle.duration > 0.0)) object.at("duration").fail("expected a positive number");
  } else {
    object.allow_only({"kind", "direction", "time", "deceleration_g"});
    vehicle.kind = VehicleMotion::Kind::table;
    const JsonValue time = object.at("time"), deceleration = object.at("deceleration_g");
    vehicle.table_time = time.numbers(Dimension::time);
    for (double g : deceleration.numbers(Dimension::dimensionless))
      vehicle.table_deceleration.push_back(g * standard_gravity);
    if (vehicle.table_time.size() < 2) time.fail("expected at least 2 times");
    if (vehicle.table_deceleration.size() != vehicle.table_time.size())
      deceleration.fail("expected as many values as \"time\" has");
    for (std::size_t i = 1; i < vehicle.table_time.size(); ++i)
      if (!(vehicle.table_time[i] > vehicle.table_time[i - 1])) time.elements()[i].fail("times must increase");
  }
  return vehicle;
}

SolverSettings read_solver(const JsonValue& value) {
  const JsonObject object = value.object();
  object.allow_only({"analysis", "method", "relative_tolerance", "absolute_tolerance", "initial_step", "max_step",
                     "end_time", "output_interval"});
  SolverSettings solver;
  if (auto analysis = object.find("analysis"))
    solver.analysis = analysis->choice({"dynamic", "quasi_static"}) == "quasi_static" ? Analysis::quasi_static
                                                                                        : Analysis::dynamic;
  if (auto method = object.find("method"))
    solver.method = method->choice({"adams", "bdf"}) == "adams" ? IntegrationMethod::adams : IntegrationMethod::bdf;
  auto positive = [&object](const std::string& key, Dimension dimension, double fallback) {
    const auto field = object.find(key);
    if (!field) return fallback;
    const double quantity = field->quantity(dimension);
    if (!(quantity > 0.0)) field->fail("expected a positive number");
    return quantity;
  };
  solver.relative_tolerance = positive("relative_tolerance", Dimension::dimensionless, solver.relative_tolerance);
  solver.absolute_tolerance = positive("absolute_tolerance", Dimension::dimensionless, solver.absolute_tolerance);
  solver.initial_step = non_negative_or(object, "initial_step", Dimension::time, solver.initial_step);
  solver.max_step = non_negative_or(object, "max_step", Dimension::time, solver.max_step);
  object.at("end_time");
  solver.end_time = positive("end_time", Dimension::time, 0.0);
  solver.output_interval = positive("output_interval", Dimension::time, solver.output_interval);
  return solver;
}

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
      {"prescribed_motion", Kind::prescribed_motion, {"segment"}, output_components(Kind::prescribed_motion)}};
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

int find_segment(const Model& model, const std::string& name) {
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s)
    if (model.segments[s].name == name) return s;
  return -1;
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
  object.allow_only(allowed);
  if (auto notes = object.find("notes")) notes->check_notes();

  OutputRequest request;
  request.kind = info.kind;
  const JsonValue name = object.at("name");
  request.name = name.text();
  if (request.name.empty() || request.name.find('/') != std::string::npos) name.fail("expected a non-empty name without '/'");
  std::vector<std::string> components = info.components;
  auto has_key = [&info](const char* key) { return std::find(info.keys.begin(), info.keys.end(), key) != info.keys.end(); };
  if (has_key("segment")) {
    const JsonValue segment = object.at("segment");
    const std::string segment_name = segment.text();
    request.segment = find_segment(model, segment_name);
    if (request.segment < 0) segment.fail("unknown segment " + in_quotes(segment_name));
  }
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

// ---- Scalars ----------------------------------------------------------------------------------

// The case's "scalars", checked as far as the case allows: channels and the scalars the engine
// writes exist only after the run (compute_scalars checks them then), but the names the engine
// will use (<contact>.time_of_first_contact) are known, and so is every case scalar's position.
std::vector<ScalarRequest> read_scalars(const JsonValue& value, const Model& model) {
  const std::vector<JsonValue> items = value.elements();
  std::map<std::string, std::string> engine_names; // scalar -> what writes it
  for (const auto& contact : model.contacts)
    engine_names[contact.name + ".time_of_first_contact"] = "the first-contact time of contact " + in_quotes(contact.name);
  // Every case scalar's name by position, for forward references.
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const JsonObject object = items[i].object();
    const JsonValue name = object.at("name");
    const std::string text = name.text();
    if (text.empty() || text == "." || text.find('/') != std::string::npos)
      name.fail("expected a non-empty name without '/'");
    if (const auto engine = engine_names.find(text); engine != engine_names.end())
      name.fail("scalar name " + in_quotes(text) + " is taken by " + engine->second);
    if (!position.emplace(text, i).second) name.fail("duplicate scalar name");
  }

  const double end_time = model.solver.end_time;
  std::vector<ScalarRequest> requests;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const JsonObject object = items[i].object();
    object.allow_only({"name", "channel", "statistic", "from", "to", "at", "description", "notes"});
    if (auto notes = object.find("notes")) notes->check_notes();
    ScalarRequest request;
    request.name = object.text("name");
    const JsonValue channel = object.at("channel");
    request.channel = channel.text();
    if (request.channel.empty()) channel.fail("expected a channel name");
    request.statistic = scalar_statistic(object.at("statistic").choice(scalar_statistic_names()));
    request.description = object.text_or("description", "");

    // A time in the case's time units within the run, or the name of a scalar written before this one.
    auto read_time = [&](const JsonValue& time) {
      if (time.raw().is_number()) {
        const double seconds = time.quantity(Dimension::time);
        if (!(seconds >= 0.0 && seconds <= end_time * (1.0 + 1e-12)))
          time.fail("expected a time within the run (0 to the solver's end_time)");
        return ScalarTime::at_seconds(seconds);
      }
      if (!time.raw().is_string()) time.fail("expected a time (a number) or the name of a scalar");
      const std::string name = time.text();
      if (name == request.name) time.fail("a scalar cannot refer to itself");
      if (const auto later = position.find(name); later != position.end() && later->second > i)
        time.fail("scalar " + in_quotes(name) + " comes later in \"scalars\" (/scalars/" + std::to_string(later->second) +
                  "); scalars are computed in order");
      return ScalarTime::of_scalar(name);
    };
    if (request.statistic == ScalarRequest::Statistic::value_at) {
      for (const char* key : {"from", "to"})
        if (auto window = object.find(key))
          window->fail(std::string("\"") + key + "\" sets a window; statistic value_at takes only \"at\"");
      request.at = read_time(object.at("at"));
    } else {
      if (auto at = object.find("at"))
        at->fail("\"at\" is only for statistic value_at (a window is \"from\" and \"to\")");
      if (auto from = object.find("from")) request.from = read_time(*from);
      if (auto to = object.find("to")) {
        request.to = read_time(*to);
        if (request.from.kind == ScalarTime::Kind::seconds && request.to.kind == ScalarTime::Kind::seconds &&
            request.to.seconds < request.from.seconds)
          to->fail("the window ends before it starts (\"from\" is later)");
      }
    }
    requests.push_back(std::move(request));
  }
  return requests;
}

} // namespace

LoadedCase load_case(const std::filesystem::path& file) {
  LoadedCase loaded;
  loaded.file = file;
  CaseFiles files(loaded);
  const auto case_file = files.read(file, nullptr);
  const FileEntries entries = files.entries(case_file, true);
  const JsonObject top = root_of(case_file).object();
  loaded.name = top.text("name");
  loaded.description = top.text_or("description", "");

  Model& model = loaded.model;
  model.name = loaded.name;
  for (const auto& entry : entries.segments) model.segments.push_back(read_segment(entry));
  if (model.segments.empty()) top.fail("the case defines no segments");
  std::vector<JointEntry> joints;
  for (const auto& entry : entries.joints) joints.push_back(read_joint(entry));
  const std::vector<JointSource> sources = connect_joints(model, std::move(joints));
  read_initial_state(top.find("initial_state"), model, sources);

  NamedFunctions functions;
  for (const auto& entry : entries.functions) {
    read_function_object(entry.value(), Dimension::dimensionless, Dimension::dimensionless); // schema only
    functions.emplace(entry.name, entry.value());
  }
  for (const auto& entry : entries.planes) model.planes.push_back(read_plane(entry));
  for (const auto& entry : entries.contacts) model.contacts.push_back(read_contact(entry, model, functions));

  model.gravity = top.vector_or("gravity", Dimension::acceleration, Vec3(0.0, 0.0, standard_gravity));
  if (auto vehicle = top.find("vehicle")) model.vehicle = read_vehicle(*vehicle);
  if (auto solver = top.find("solver")) model.solver = read_solver(*solver);
  if (auto airbags = top.find("airbags")) {
    std::set<std::string> names;
    for (const auto& item : airbags->elements()) {
      model.airbags.push_back(read_airbag(item, model));
      if (!names.insert(model.airbags.back().name).second) item.object().at("name").fail("duplicate air bag name");
    }
  }
  if (auto motions = top.find("prescribed_motions")) {
    std::set<int> moved;
    for (const auto& item : motions->elements()) {
      model.prescribed_motions.push_back(read_prescribed_motion(item, model));
      if (!moved.insert(model.prescribed_motions.back().segment).second)
        item.object().at("segment").fail("this segment already has a prescribed motion");
    }
  }
  // The bag and the prescribed motions are solved quasi-statically only so far.
  if (model.solver.analysis == Analysis::dynamic) {
    if (auto airbags = top.find("airbags"); airbags && !model.airbags.empty())
      airbags->fail("air bags are solved by the quasi-static analysis only so far: set \"solver\": {\"analysis\": \"quasi_static\"}");
    if (auto motions = top.find("prescribed_motions"); motions && !model.prescribed_motions.empty())
      motions->fail("prescribed motions drive the quasi-static analysis only so far: set \"solver\": {\"analysis\": \"quasi_static\"}");
  }
  if (auto outputs = top.find("outputs")) {
    std::set<std::string> names;
    for (const auto& item : outputs->elements()) {
      std::vector<OutputRequest> requests = read_output(item, model);
      if (!names.insert(requests.front().name).second) item.object().at("name").fail("duplicate output name");
      for (auto& request : requests) model.outputs.push_back(std::move(request));
    }
  }
  if (auto scalars = top.find("scalars")) loaded.scalars = read_scalars(*scalars, model);
  const Path folder = file.parent_path();
  // A measured file, relative to the case's folder; it must exist.
  auto measured_path = [&folder](const JsonValue& value) {
    const Path path = (folder / value.text()).lexically_normal();
    if (!std::filesystem::exists(path)) value.fail("no such file or folder: " + path.string());
    return path;
  };
  if (auto comparisons = top.find("comparisons")) {
    for (const auto& item : comparisons->elements()) {
      const JsonObject object = item.object();
      object.allow_only({"channel", "measured", "measured_channel", "cfc", "from", "to", "time_zero", "weight", "against",
                         "measured_against", "notes"});
      if (auto notes = object.find("notes")) notes->check_notes();
      CurveComparisonRequest request;
      request.channel = object.text("channel");
      request.measured = measured_path(object.at("measured"));
      request.measured_channel = object.text_or("measured_channel", request.channel);
      if (auto cfc = object.find("cfc")) {
        request.cfc = cfc->number();
        if (!(request.cfc > 0.0)) cfc->fail("expected a positive channel frequency class, e.g. 60, 180, 600, 1000");
      }
      if (auto from = object.find("from")) request.from = from->quantity(Dimension::time);
      if (auto to = object.find("to")) {
        request.to = to->quantity(Dimension::time);
        if (request.to <= request.from) to->fail("the window ends before it starts");
      }
      request.time_zero = object.text_or("time_zero", "");
      request.against = object.text_or("against", "");
      request.measured_against = object.text_or("measured_against", request.against);
      if (auto weight = object.find("weight")) {
        request.weight = weight->number();
        if (!(request.weight > 0.0)) weight->fail("expected a positive weight");
      }
      loaded.comparisons.push_back(std::move(request));
    }
  }
  if (auto plots = top.find("plots")) {
    for (const auto& item : plots->elements()) {
      const JsonObject object = item.object();
      object.allow_only({"channel", "against", "notes"});
      if (auto notes = object.find("notes")) notes->check_notes();
      loaded.plots.push_back({object.text("channel"), object.text_or("against", "")});
    }
  }
  if (auto comparisons = top.find("scalar_comparisons")) {
    for (const auto& item : comparisons->elements()) {
      const JsonObject object = item.object();
      object.allow_only({"scalar", "measured", "measured_scalar", "weight", "notes"});
      if (auto notes = object.find("notes")) notes->check_notes();
      ScalarComparisonRequest request;
      request.scalar = object.text("scalar");
      request.measured = measured_path(object.at("measured"));
      request.measured_scalar = object.text_or("measured_scalar", request.scalar);
      if (auto weight = object.find("weight")) request.weight = weight->number();
      loaded.scalar_comparisons.push_back(std::move(request));
    }
  }
  if (auto injury = top.find("injury")) {
    for (const auto& item : injury->elements()) {
      const JsonObject object = item.object();
      object.allow_only({"channel", "notes"});
      loaded.injury_channels.push_back(object.text("channel"));
    }
  }
  try {
    finalize_model(model);
  } catch (const std::invalid_argument& error) {
    throw CaseError(file, "", error.what());
  }
  loaded.units = root_of(case_file).units();
  if (auto effects = top.find("effects")) enable_effects(loaded, effects->raw(), effects->file(), effects->units(), effects->pointer());
  return loaded;
}

} // namespace cvs
