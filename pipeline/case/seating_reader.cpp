#include "pipeline/case/seating_reader.hpp"

#include "pipeline/case/case_fields.hpp"

#include <set>
#include <string>

namespace cvs {

SeatingEquilibrium read_seating(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"notes", "segment", "move", "locked_torque_factor", "locked_torques"});
  SeatingEquilibrium seating;
  seating.enabled = true;
  seating.segment = read_segment_name(object.at("segment"), model);
  if (auto move = object.find("move")) {
    seating.move = {false, false, false};
    std::set<std::string> seen;
    for (const auto& item : move->elements()) {
      const std::string name = item.choice({"x", "z", "pitch"});
      if (!seen.insert(name).second) item.fail("given twice");
      seating.move[name == "x" ? 0 : name == "z" ? 1 : 2] = true;
    }
  }
  if (auto factor = object.find("locked_torque_factor")) {
    seating.locked_torque_factor = factor->number();
    if (!(seating.locked_torque_factor >= 1.0)) factor->fail("expected a factor of 1 or more (the report's 1.5)");
  }
  if (auto which = object.find("locked_torques")) seating.all_locked_joints = which->choice({"unset", "all"}) == "all";
  return seating;
}

} // namespace cvs
