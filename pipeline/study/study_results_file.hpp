// The HDF5 file of a study's runs (`cvs sweep`), a table a user opens in h5py or pandas:
//   /inputs    double [runs][inputs]    each run's input values, in the case's units
//   /outputs   double [runs][outputs]   each run's outputs (NaN: failed or missing)
//   /errors    string                   a JSON array, per run, of why it failed ("" if it ran)
//   /completed double [runs]            1 for a run that ran, 0 for one a partial file lacks
//   /sobol/<output>/{first_order, first_order_low, first_order_high, total, total_low,
//               total_high}  double [inputs], with attributes variance and rows_used
//              (Saltelli designs only)
// Root attributes (strings): study, case_file, key (of the study, the case and the program: what
// a restart checks before it resumes), input_names and output_labels (JSON arrays, in the
// columns' order). Written atomically (a temporary sibling renamed over the file).
#pragma once

#include "pipeline/study/sweep.hpp"

#include <filesystem>

namespace cvs {

void write_study_results(const std::filesystem::path& file, const StudyResults& results);

// Reads back what write_study_results wrote (the runs and names; the indices are not read).
// Throws std::runtime_error naming the file when it is not such a file.
StudyResults read_study_results(const std::filesystem::path& file);

} // namespace cvs
