// What the case compares with measured data and draws (comparison_requests.hpp): its
// "comparisons", "plots", "scalar_comparisons" and "injury".
#pragma once

#include "pipeline/case/loaded_case.hpp"
#include "pipeline/json/json_reader.hpp"

#include <filesystem>

namespace cvs {

// Reads those keys of the case's top-level object `top` into `loaded`; measured files are
// resolved against `case_folder` and must exist.
void read_comparison_requests(const JsonObject& top, const std::filesystem::path& case_folder, LoadedCase& loaded);

} // namespace cvs
