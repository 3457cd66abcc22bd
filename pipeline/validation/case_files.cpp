#include "pipeline/validation/case_files.hpp"

#include <algorithm>

namespace cvs {

std::vector<std::filesystem::path> find_case_files(const std::filesystem::path& cases_directory) {
  std::vector<std::filesystem::path> files;
  for (auto it = std::filesystem::recursive_directory_iterator(cases_directory);
       it != std::filesystem::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && (it->path().filename() == "models" || it->path().filename() == "studies")) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".json") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path results_path_for(const std::filesystem::path& case_file, const std::filesystem::path& cases_directory,
                                       const std::filesystem::path& out_directory) {
  // By the paths as written, not where links point: a case that is a link to a file elsewhere
  // keeps its place under the cases folder (std::filesystem::relative would follow the link out
  // of it, and its results out of <out>/results).
  const std::filesystem::path file = std::filesystem::absolute(case_file).lexically_normal();
  std::filesystem::path relative = file.lexically_relative(std::filesystem::absolute(cases_directory).lexically_normal());
  // A case outside the folder goes by its name.
  if (relative.empty() || *relative.begin() == "..") relative = file.filename();
  relative.replace_extension(".h5");
  return out_directory / "results" / relative;
}

} // namespace cvs
