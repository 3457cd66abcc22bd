// The diagnoses that `cvs diagnose` left on disk, read back: each page directory (reports/
// diagnosis_page.hpp) holds index.html and diagnosis.json (to_json of the Diagnosis); a summary is
// what the validation report lists of one.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct DiagnosisSummary {
  std::filesystem::path page; // the page's directory
  std::string case_name;      // diagnosis.json's "case", else the directory relative to the root searched
  std::string verdict, reason;
  std::string effects;        // the fix's effects, "type on element, ..."
  double rating_before = NAN, rating_after = NAN, noise_floor = NAN, noise_floor_tolerance = NAN;
  std::string error;          // why diagnosis.json could not be read
};

// The summary of every page under `root` (empty, missing or not a directory: none): every
// directory under it, or it itself, that holds both index.html and diagnosis.json. Hidden
// directories (staging ones among them) and those more than 6 levels down are skipped; a page's
// own subdirectories are not searched. A diagnosis.json that is not a JSON object gives a summary
// with its error. Ordered by case name, then page.
std::vector<DiagnosisSummary> find_diagnosis_summaries(const std::filesystem::path& root);

} // namespace cvs
