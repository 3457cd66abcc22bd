// The planes and contacts of the case ("planes", "contacts"): finite planes from three corners,
// and a segment's ellipsoid against a plane or against another segment's ellipsoid, with its
// force-deflection, energy-absorption (R), permanent-set (G) and friction functions.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/case_files.hpp"
#include "pipeline/case/function_reader.hpp"
#include "pipeline/json/json_reader.hpp"

#include <utility>

namespace cvs {

Plane read_plane(const NamedEntry& entry);
// `model` holds the case's segments and planes.
Contact read_contact(const NamedEntry& entry, const Model& model, const NamedFunctions& functions);

// The index of the plane a value names.
int read_plane_name(const JsonValue& value, const Model& model);
// A segment by name, and one of its ellipsoids by name or by its index (from 0) in its list.
std::pair<int, int> read_segment_ellipsoid(const JsonObject& object, const char* segment_key, const char* ellipsoid_key,
                                           const Model& model);

} // namespace cvs
