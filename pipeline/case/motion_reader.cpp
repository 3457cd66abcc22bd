#include "pipeline/case/motion_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cvs {

namespace {

// Values against time, in SI: "time" (at least 2 times, strictly increasing) and as many values in `values_key`.
struct TimeTable {
  std::vector<double> time, values;
};

TimeTable read_time_table(const JsonObject& object, const std::string& values_key, Dimension values_dimension) {
  const JsonValue time = object.at("time"), values = object.at(values_key);
  TimeTable table{time.numbers(Dimension::time), values.numbers(values_dimension)};
  if (table.time.size() < 2) time.fail("expected at least 2 times");
  if (table.values.size() != table.time.size()) values.fail("expected as many values as \"time\" has");
  for (std::size_t i = 1; i < table.time.size(); ++i)
    if (!(table.time[i] > table.time[i - 1])) time.elements()[i].fail("times must increase");
  return table;
}

// A segment's stroke: displacement against time along a direction.
PrescribedMotion read_prescribed_motion(const JsonValue& value, const Model& model) {
  const JsonObject object = value.object();
  check_keys_and_notes(object, {"segment", "notes", "direction", "time", "displacement"});
  PrescribedMotion motion;
  motion.segment = read_segment_name(object.at("segment"), model);
  motion.direction = read_direction(object.at("direction"));
  TimeTable table = read_time_table(object, "displacement", Dimension::length);
  motion.time = std::move(table.time);
  motion.displacement = std::move(table.values);
  return motion;
}

} // namespace

VehicleMotion read_vehicle(const JsonValue& value) {
  const JsonObject object = value.object();
  const std::string kind = object.at("kind").choice({"half_sine", "table"});
  VehicleMotion vehicle;
  if (auto direction = object.find("direction")) vehicle.direction = read_direction(*direction);
  if (kind == "half_sine") {
    object.allow_only({"kind", "direction", "initial_speed", "duration"});
    vehicle.kind = VehicleMotion::Kind::half_sine;
    vehicle.initial_speed = object.quantity("initial_speed", Dimension::linear_speed);
    vehicle.duration = object.quantity("duration", Dimension::time);
    if (!(vehicle.duration > 0.0)) object.at("duration").fail("expected a positive number");
  } else {
    object.allow_only({"kind", "direction", "time", "deceleration_g"});
    vehicle.kind = VehicleMotion::Kind::table;
    TimeTable table = read_time_table(object, "deceleration_g", Dimension::dimensionless);
    vehicle.table_time = std::move(table.time);
    for (double g : table.values) vehicle.table_deceleration.push_back(g * standard_gravity);
  }
  return vehicle;
}

void read_prescribed_motions(const JsonValue& motions, Model& model) {
  std::set<int> moved;
  for (const auto& item : motions.elements()) {
    model.prescribed_motions.push_back(read_prescribed_motion(item, model));
    if (!moved.insert(model.prescribed_motions.back().segment).second)
      item.object().at("segment").fail("this segment already has a prescribed motion");
  }
}

} // namespace cvs
