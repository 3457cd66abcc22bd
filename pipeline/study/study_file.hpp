// A parameter study (`cvs sweep STUDY.json`): the case it varies, its uncertain inputs, the design
// and what to collect. Format (README "Parameter studies"):
//   {"name": "...", "description": "...", "notes": [...],
//    "case": "../torso_pendulum/rubber_spine_run16.json",          relative to the study file
//    "inputs": [{"name": "r", "pointer": "/functions/honeycomb_r/constant",
//                "uniform": [0.005, 0.02]}                          or "normal": [mean, sd],
//                                                                   or "levels": [v, ...]],
//    "design": {"kind": "saltelli", "samples": 64, "seed": 1,       or latin_hypercube,
//               "levels": 3, "bootstrap": 200},                     full_factorial (levels)
//    "outputs": [{"scalar": "t_vertical"}, {"rating": "honeycomb.force"},
//                {"scalar": "peak", "define": {"channel": "honeycomb.force", "statistic": "max"}}]}
// An input's pointer (RFC 6901) addresses a number in the case file as written, in the case
// file's units; a pointer to a member the file does not hold creates it, so an entry of an
// included model is varied through the case's merge patch on it ("/functions/<name>/constant").
// Outputs are a scalar of the results (the case's scalars and the engine's, or one the study
// defines: its "define" is a case scalar, README "Case scalars", added to every run's case under
// the output's name) or the ISO/TS 18571 rating of one of the case's curve comparisons. Every error is a CaseError naming the study file
// and the JSON pointer.
#pragma once

#include "pipeline/study/study_design.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct StudyOutput {
  enum class Kind { scalar, rating } kind = Kind::scalar;
  std::string name; // the scalar, or the compared channel
  nlohmann::json definition; // a case scalar the study adds to the case (without its name), or null
  std::string label() const { return (kind == Kind::scalar ? "scalar:" : "rating:") + name; }
};

struct Study {
  std::filesystem::path file;
  std::string name, description;
  std::filesystem::path case_file; // resolved against the study file's folder
  std::vector<StudyInput> inputs;
  StudyDesign design;
  int bootstrap = 200;
  std::vector<StudyOutput> outputs;
};

Study load_study(const std::filesystem::path& file);

} // namespace cvs
