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
  std::filesystem::path relative = std::filesystem::relative(case_file, cases_directory);
  relative.replace_extension(".h5");
  return out_directory / "results" / relative;
}

} // namespace cvs
