// A small real case for the validation tests: the two-joint neck against its exact reference,
// shortened to 0.5 s, its reference found by an absolute path so that the case runs from any
// folder, and a model change that lowers its rating.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace cvs {

inline nlohmann::json short_neck_case() {
  std::ifstream source(std::filesystem::path(CVS_SOURCE_DIR) / "cases/verification/neck_two_joint_oscillation.json");
  nlohmann::json text = nlohmann::json::parse(source);
  text["comparisons"][0]["measured"] =
      (std::filesystem::path(CVS_SOURCE_DIR) / "measured/verification/neck_two_joint_oscillation/exact.csv").string();
  text.erase("scalar_comparisons");
  text["solver"]["end_time"] = 0.5;
  return text;
}

// The neck's joints stiffer by `factor` (1.2: 20 % stiffer): the rating against the exact
// reference falls by more than 0.1.
inline void stiffen_neck(nlohmann::json& text, double factor) {
  for (auto& joint : text["joints"]) joint["flexure"]["linear"] = 29.95 * factor;
}

inline void write_case(const nlohmann::json& text, const std::filesystem::path& file) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text.dump(2);
}

} // namespace cvs
