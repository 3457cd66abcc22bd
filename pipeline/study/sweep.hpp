// Running a parameter study: every run of its design is the case with the inputs' values written
// at their pointers (pipeline/study/study_file), loaded, simulated and its outputs collected. A
// run that fails (a bad value, a failed integration) keeps its error and NaN outputs, and the
// others go on. Runs spread over threads; the results do not depend on how many.
#pragma once

#include "pipeline/study/elementary_effects.hpp"
#include "pipeline/study/sobol_indices.hpp"
#include "pipeline/study/study_file.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cvs {

struct StudyRun {
  std::vector<double> inputs;  // per input, in the case's units
  std::vector<double> outputs; // per output; NaN where the run failed or lacks the output
  std::string error;           // why the run failed, or why an output is missing ("" for none)
  bool completed = false;      // it ran (a study's partial file holds runs not yet run)
};

struct StudyResults {
  std::string study, case_file;
  // Of the study file, the case file and the program: a partial file resumes only the same study.
  std::string key;
  std::vector<std::string> input_names, output_labels;
  std::vector<StudyRun> runs; // in the design's order
  // A Saltelli design's Sobol indices per output, or a Morris design's elementary effects (empty
  // for other designs); index_errors says why an output has none.
  std::vector<std::optional<SobolIndices>> indices;
  std::vector<std::optional<ElementaryEffects>> effects;
  std::vector<std::string> index_errors;
  int failed_runs = 0;
  int resumed_runs = 0; // taken from the partial file of an earlier, interrupted run
  double wall_seconds = 0.0;
};

// The case's text with each input's value written at its pointer. Throws CaseError (naming the
// study and the input's pointer) where a pointer addresses something other than a number.
std::string case_variant(const Study& study, const std::string& case_text, const std::vector<double>& values);

// With `progress` given, the runs go in batches of about a twentieth of the design, and after
// each batch the results so far are written to `progress` (study_results_file, atomically), whose
// runs a later call of the same study (the same key) takes instead of running them again: a study
// killed and restarted resumes from the runs already written.
StudyResults run_study(const Study& study, int threads, const std::filesystem::path& progress = {});

// The steps of run_study, for runs spread another way (pipeline/study/study_ranks): the results
// with every run's inputs and no outputs yet, and the case's text; one run; the counts and indices
// once every run is done.
StudyResults prepare_study(const Study& study, std::string& case_text);
void run_study_sample(const Study& study, const std::string& case_text, StudyRun& run);
void finish_study(const Study& study, StudyResults& results);
// Takes from `progress` (a partial file of the same study, if there is one) the runs it holds
// completed; returns how many.
int resume_runs(const std::filesystem::path& progress, StudyResults& results);

} // namespace cvs
