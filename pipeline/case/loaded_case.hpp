// What loading a case gives (README "Case format"): the Model in SI units, what the pipeline does
// after the run (case scalars, comparisons with measured data, plots, injury criteria), the files
// read (for provenance and the input hash) and the loader's warnings.
#pragma once

#include "core/effects/effect.hpp"
#include "core/model.hpp"
#include "pipeline/case/comparison_requests.hpp"
#include "pipeline/case/scalar_requests.hpp"
#include "pipeline/units/units.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct LoadedCase {
  Model model;
  std::string name, description;
  std::filesystem::path file;
  std::vector<std::filesystem::path> files_read; // the case first, then its includes depth-first
  std::string sha256_input; // concatenated bytes of every file read, in order, for hashing by the caller
  std::vector<std::string> warnings;
  std::vector<ScalarRequest> scalars;
  std::vector<CurveComparisonRequest> comparisons;
  std::vector<PlotRequest> plots;           // simulated curves drawn without measurements
  std::vector<ScalarComparisonRequest> scalar_comparisons;
  std::vector<std::string> injury_channels; // resultant accelerations in g to evaluate
  UnitSystem units;                         // of the case file itself
  std::vector<EnabledEffect> effects;       // the case's "effects", enabled in `model`
  // The case's "diagnosis": the kinds of element whose effects and corrections cvs diagnose
  // considers (effect targets and "record"); empty: every kind.
  std::vector<std::string> diagnosis_targets;
};

} // namespace cvs
