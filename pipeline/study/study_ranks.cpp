#include "pipeline/study/study_ranks.hpp"

#include "pipeline/ranks/bytes.hpp"
#include "pipeline/ranks/rank_tasks.hpp"
#include "pipeline/study/study_results_file.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace cvs {

std::optional<StudyResults> run_study_on_ranks(const Study& study, const MpiSession& session, const std::filesystem::path& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::string case_text;
  StudyResults results = prepare_study(study, case_text);
  const int total = static_cast<int>(results.runs.size());
  // The runs left to do (all, unless a partial file of this study holds some): rank 0 reads it
  // and hands out the others; the other ranks run whichever runs they are handed.
  if (session.rank() == 0 && !progress.empty()) results.resumed_runs = resume_runs(progress, results);
  std::vector<std::size_t> pending;
  for (int k = 0; k < total; ++k)
    if (!results.runs[static_cast<std::size_t>(k)].completed) pending.push_back(static_cast<std::size_t>(k));
  const int batch = std::max(2 * session.size(), total / 20);
  int since_written = 0;
  // A run's outputs and error as bytes, and back into the table on rank 0, which writes the
  // results so far after about every twentieth of the design.
  const auto task = [&](std::size_t index) {
    StudyRun& run = results.runs.at(index);
    run_study_sample(study, case_text, run);
    ByteWriter bytes;
    bytes.put(run.outputs);
    bytes.put(run.error);
    return bytes.bytes();
  };
  const auto gather = [&](std::size_t index, const std::string& bytes) {
    StudyRun& run = results.runs.at(index);
    ByteReader reader(bytes);
    reader.take(run.outputs);
    reader.take(run.error);
    run.completed = true;
    if (!progress.empty() && ++since_written >= batch) {
      write_study_results(progress, results);
      since_written = 0;
    }
  };
  // Two runs held per rank: a run of a pendulum takes a few milliseconds, as long as the messages.
  farm_out_tasks(session, pending, task, gather, 2);
  if (session.rank() != 0) return std::nullopt;
  finish_study(study, results);
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return results;
}

} // namespace cvs
