#include "pipeline/case/initial_state_reader.hpp"

#include "core/joint_coordinates.hpp"
#include "core/kinematics.hpp"
#include "core/rotation.hpp"
#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace cvs {

namespace {

// Each member of an object keyed by name ("segments" or "joints"), with the index `index` gives
// its name; an unknown name is an error.
template <typename Read>
void for_each_named(const JsonValue& members, const std::map<std::string, int>& index, const std::string& what,
                    Read read) {
  const JsonObject by_name = members.object();
  for (const auto& name : by_name.keys()) {
    const JsonValue item = *by_name.find(name);
    const auto found = index.find(name);
    if (found == index.end()) item.fail("unknown " + what + " " + in_quotes(name));
    read(name, item, found->second);
  }
}

} // namespace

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
    if (auto segments = object.find("segments"))
      for_each_named(*segments, segment_index, "segment", [&](const std::string& name, const JsonValue& item, int s) {
        const JsonObject fields = item.object();
        const Joint& joint = model.joints[joint_of_segment[s]];
        if (joint.type == JointType::free) {
          fields.allow_only({"orientation_ypr", "angular_velocity", "position", "velocity"});
        } else {
          for (const char* key : {"position", "velocity"})
            if (auto field = fields.find(key))
              field->fail(std::string(key) + " is only for a segment on a free joint; " + in_quotes(name) +
                          " is the child of joint " + in_quotes(joint.name));
          fields.allow_only({"orientation_ypr", "angular_velocity"});
        }
        segment_entries[s] = fields;
      });
    if (auto joints = object.find("joints"))
      for_each_named(*joints, joint_index, "joint", [&](const std::string&, const JsonValue& item, int j) {
        const JsonObject fields = item.object();
        const Joint& joint = model.joints[j];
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
        joint_entries[j] = fields;
      });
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

} // namespace cvs
