// A diagnosis as diagnosis.json holds it (the page's data, the reuse key, the report's summary):
// the verdict, the fix and the leads, every channel's evidence, every search with its candidates.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"

#include <nlohmann/json.hpp>

namespace cvs {

nlohmann::json to_json(const Diagnosis& diagnosis);

} // namespace cvs
