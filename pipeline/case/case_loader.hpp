// Loads a case file (README "Case format") into a Model in SI units: includes, merge patches
// and exclusions, strict schema checks, joint tree ordering, initial-state resolution, the
// output requests and the case scalars. Every error is a CaseError naming the file and the JSON pointer.
#pragma once

#include "pipeline/case/loaded_case.hpp"
#include "pipeline/json/case_error.hpp"

#include <filesystem>

namespace cvs {

LoadedCase load_case(const std::filesystem::path& file);

// The case whose file `file` holds `text` instead of what is on disk (its includes still read
// from disk, relative to `file`): a variant of a case, as a study makes (pipeline/study).
LoadedCase load_case(const std::filesystem::path& file, const std::string& text);

} // namespace cvs
