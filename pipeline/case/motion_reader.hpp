// Prescribed motions of the case: the vehicle's ("vehicle": the reference frame's half-sine or
// tabulated deceleration along a direction) and the segments' ("prescribed_motions": a segment's
// displacement against time along a direction, which drives the quasi-static analysis).
#pragma once

#include "core/model.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

VehicleMotion read_vehicle(const JsonValue& value);

// Appends every motion of `motions` (a JSON array) to model.prescribed_motions; `model` holds the
// case's segments. A segment has one prescribed motion at most.
void read_prescribed_motions(const JsonValue& motions, Model& model);

} // namespace cvs
