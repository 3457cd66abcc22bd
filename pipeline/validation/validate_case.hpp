// Validating one case: load and run it (pipeline/run/run_case, which writes the HDF5 results
// file), then compare its results with the measured data it names (pipeline/comparison).
#pragma once

#include "pipeline/comparison/case_validation.hpp"

#include <filesystem>

namespace cvs {

// Runs the case, then every comparison the case asks for (curves, scalars, injury criteria); a
// comparison that cannot be made records its error and the others go on. Never throws for a bad
// case or a failed run; wall_seconds counts the run and the comparisons.
CaseValidation validate_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file);

} // namespace cvs
