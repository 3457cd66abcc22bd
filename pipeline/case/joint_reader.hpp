// The joints of the case ("joints"): ball, pin, Euler and free joints with their CVS springs and
// damping, a joint to the reference written in CVS order stored reversed, and the joint tree:
// segment names resolved, an implicit free joint for every segment without one, tree order.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/case_files.hpp"
#include "pipeline/json/json_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cvs {

// A joint as written, before its segment names are resolved.
struct JointEntry {
  Joint joint;
  JsonObject object;
  JsonValue parent_value, child_value;
  std::string parent_name, child_name; // in the engine's sense (reference first)
  bool written_reversed = false;       // CVS order: "child": "reference"
};

// One entry of "joints": its type, frames, springs, damping and locks, in SI.
JointEntry read_joint(const NamedEntry& entry);

// Where a model joint came from: its case entry, or nothing for an implicit free joint.
struct JointSource {
  std::optional<JsonObject> object;
  bool written_reversed = false;
};

// Resolves segment names, adds the implicit free joints and puts the joints in tree order (into
// model.joints); returns each model joint's source, in that order.
std::vector<JointSource> connect_joints(Model& model, std::vector<JointEntry> entries);

} // namespace cvs
