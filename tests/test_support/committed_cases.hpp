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
// measured curves and scalars it compares against named by absolute paths.
inline nlohmann::json committed_case_with_absolute_paths(const std::string& name) {
  const std::filesystem::path original = committed_case_file(name);
  const std::filesystem::path folder = original.parent_path();
  nlohmann::json text = read_json(original);
  if (text.contains("include"))
    for (auto& include : text["include"]) include = (folder / include.get<std::string>()).lexically_normal().string();
  for (const char* kind : {"comparisons", "scalar_comparisons"})
    if (text.contains(kind))
      for (auto& comparison : text[kind])
        comparison["measured"] = (folder / comparison["measured"].get<std::string>()).lexically_normal().string();
  return text;
}

// The compound pendulum (cases/verification) cut to 0.7 s at 1 ms outputs, without comparisons:
// the fits' test case; `launch_rate` (deg/s) sets its joint PT's initial rate when given.
inline nlohmann::json short_compound_pendulum(double launch_rate = 0.0) {
  nlohmann::json text = committed_case_copy("verification/compound_pendulum");
  text["solver"]["end_time"] = 0.7;
  text["solver"]["output_interval"] = 0.001;
  if (launch_rate != 0.0) text["initial_state"]["joints"]["PT"]["rate"] = launch_rate;
  return text;
}

// Hidden-effect truth: the pendulum launched 10 % faster than the model (an initial velocity
// correction), its pitch sampled at 1 kHz with `noise` deg of noise.
inline nlohmann::json faster_launch_truth(double noise) {
  using json = nlohmann::json;
  return {{"parameters", json::array({{{"correction", "initial_velocity_scale"}, {"on", "PT"}, {"factor", 1.1}}})},
          {"sensor", {{"sampling_rate_hz", 1000}, {"seed", 3}, {"channels", {{"pendulum.pitch", {{"noise", noise}}}}}}}};
}

} // namespace cvs::test
