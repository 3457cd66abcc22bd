// The harness belts of the case ("harnesses"; README "Case format"): belts from anchors in the
// vehicle or a segment over points on segment ellipsoids to anchors or tie points, their webbing
// functions (force against strain, R and G, or the rate-dependent form), slack, friction at the
// points and force limiters at the anchors; the balance's iteration limit and tolerance.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/function_reader.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

// Appends every harness of `harnesses` (a JSON array) to model.harnesses; `model` holds the case's
// segments. Harness, belt and tie point names are unique in the case.
void read_harnesses(const JsonValue& harnesses, Model& model, const NamedFunctions& functions);

} // namespace cvs
