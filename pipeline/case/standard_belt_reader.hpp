// The standard two-point belts of the case ("standard_belts"; README "Case format"): CVS/ATB's
// older belt (run R2049K) from anchor A over one ellipsoid through its fixed point to anchor B,
// with its webbing functions, slack or total length, and friction at the fixed point or none.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/function_reader.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

// Appends every belt of `belts` (a JSON array) to model.standard_belts; `model` holds the case's
// segments and harnesses. Belt names are unique in the case, harness belts included.
void read_standard_belts(const JsonValue& belts, Model& model, const NamedFunctions& functions);

} // namespace cvs
