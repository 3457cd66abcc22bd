// The source tree's committed cases and data, as the tests open them.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#ifndef CVS_SOURCE_DIR
#define CVS_SOURCE_DIR "."
#endif

namespace cvs::test {

inline const std::filesystem::path source_directory = CVS_SOURCE_DIR;

// The file of a committed case: `name` under cases/, without .json (e.g. "verification/compound_pendulum").
inline std::filesystem::path committed_case_file(const std::string& name) {
  return source_directory / "cases" / (name + ".json");
}

// A JSON file of the source tree.
inline nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream stream(file);
  return nlohmann::json::parse(stream);
}

// A committed case's JSON to write elsewhere: its comparisons are left out, as their measured
// files are named relative to the case's own folder.
inline nlohmann::json committed_case_copy(const std::string& name) {
  nlohmann::json text = read_json(committed_case_file(name));
  text.erase("comparisons");
  return text;
}

// A committed case's JSON to write elsewhere with its comparisons: the files it includes and the
// measured curves it compares against named by absolute paths.
inline nlohmann::json committed_case_with_absolute_paths(const std::string& name) {
  const std::filesystem::path original = committed_case_file(name);
  const std::filesystem::path folder = original.parent_path();
  nlohmann::json text = read_json(original);
  if (text.contains("include"))
    for (auto& include : text["include"]) include = (folder / include.get<std::string>()).lexically_normal().string();
  if (text.contains("comparisons"))
    for (auto& comparison : text["comparisons"])
      comparison["measured"] = (folder / comparison["measured"].get<std::string>()).lexically_normal().string();
  return text;
}

} // namespace cvs::test
