// The seated start of the case ("seating"; README "Case format"): which root segment settles, along
// which of x, z and pitch, and how the locked joints' maximum torques follow their static torques.
#pragma once

#include "core/model.hpp"
#include "pipeline/json/json_reader.hpp"

namespace cvs {

// `model` holds the case's segments and joints.
SeatingEquilibrium read_seating(const JsonValue& value, const Model& model);

} // namespace cvs
