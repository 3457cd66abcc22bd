// The case's "scalars" (scalar_requests.hpp): single numbers the pipeline takes from the result
// channels after the run, read into requests.
#pragma once

#include "core/model.hpp"
#include "pipeline/case/scalar_requests.hpp"
#include "pipeline/json/json_reader.hpp"

#include <vector>

namespace cvs {

// The case's "scalars", checked as far as the case allows: channels and the scalars the engine
// writes exist only after the run (compute_scalars checks them then), but the names the engine
// will use (<contact>.time_of_first_contact) are known, and so is every case scalar's position.
std::vector<ScalarRequest> read_scalars(const JsonValue& value, const Model& model);

} // namespace cvs
