// The cases a validation suite runs, and where each one's results file goes.
#pragma once

#include <filesystem>
#include <vector>

namespace cvs {

// Every case file under `cases_directory` (recursively, *.json), leaving out shared models
// (any folder named "models") and parameter studies (any folder named "studies"), in a stable order.
std::vector<std::filesystem::path> find_case_files(const std::filesystem::path& cases_directory);

// Where a case's results go: <out>/results/<path of the case under the cases folder>.h5, by
// the paths as written (a case that is a link stays in its place); a case outside the folder by its name.
std::filesystem::path results_path_for(const std::filesystem::path& case_file, const std::filesystem::path& cases_directory,
                                       const std::filesystem::path& out_directory);

} // namespace cvs
