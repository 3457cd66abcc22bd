// The case's "airbags": pre-inflated bags (report Section 4.3) with their gas, fabric friction,
// lens formula and the contacts that hold them (a plane of the case or a segment's ellipsoid).
#pragma once

#include "core/model.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

// Appends every bag of `airbags` (a JSON array) to model.airbags; `model` holds the case's
// segments and planes. Bag names are unique.
void read_airbags(const JsonValue& airbags, Model& model);

} // namespace cvs
