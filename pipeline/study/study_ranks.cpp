#include "pipeline/study/study_ranks.hpp"

#include "pipeline/study/study_results_file.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace cvs {

namespace {

// Messages: a rank says it is ready or returns a run (its index and outputs, then its error's
// text); rank 0 answers with runs' indices (work), or stop once it has none left for that rank.
enum Tag : int { ready = 1, result = 2, result_error = 3, work = 4, stop = 5 };

void check_mpi(int status, const char* call) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI ") + call + " failed");
}

void send_result(const StudyRun& run, int index) {
  std::vector<double> numbers{static_cast<double>(index)};
  numbers.insert(numbers.end(), run.outputs.begin(), run.outputs.end());
  check_mpi(MPI_Send(numbers.data(), static_cast<int>(numbers.size()), MPI_DOUBLE, 0, result, MPI_COMM_WORLD), "MPI_Send");
  check_mpi(MPI_Send(run.error.data(), static_cast<int>(run.error.size()), MPI_CHAR, 0, result_error, MPI_COMM_WORLD), "MPI_Send");
}

// Receives one run from `source` into `results`.
void receive_result(int source, StudyResults& results) {
  const std::size_t outputs = results.output_labels.size();
  std::vector<double> numbers(outputs + 1);
  check_mpi(MPI_Recv(numbers.data(), static_cast<int>(numbers.size()), MPI_DOUBLE, source, result, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "MPI_Recv");
  MPI_Status status;
  check_mpi(MPI_Probe(source, result_error, MPI_COMM_WORLD, &status), "MPI_Probe");
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string error(static_cast<std::size_t>(length), '\0');
  check_mpi(MPI_Recv(error.data(), length, MPI_CHAR, source, result_error, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  StudyRun& run = results.runs.at(static_cast<std::size_t>(numbers[0]));
  run.outputs.assign(numbers.begin() + 1, numbers.end());
  run.error = error;
  run.completed = true;
}

} // namespace

bool launched_under_mpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(variable)) return true;
  return false;
}

MpiSession::MpiSession() {
  check_mpi(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::optional<StudyResults> run_study_on_ranks(const Study& study, const MpiSession& session, const std::filesystem::path& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::string case_text;
  StudyResults results = prepare_study(study, case_text);
  const int total = static_cast<int>(results.runs.size());
  if (session.rank() != 0) {
    check_mpi(MPI_Send(nullptr, 0, MPI_INT, 0, ready, MPI_COMM_WORLD), "MPI_Send");
    for (;;) {
      int index = -1;
      MPI_Status status;
      check_mpi(MPI_Recv(&index, 1, MPI_INT, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Recv");
      if (status.MPI_TAG == stop) return std::nullopt;
      run_study_sample(study, case_text, results.runs.at(static_cast<std::size_t>(index)));
      send_result(results.runs[static_cast<std::size_t>(index)], index);
    }
  }
  // Each rank holds up to two runs, the next one queued while it works on the current one.
  constexpr int queued_per_rank = 2;
  std::vector<int> outstanding(static_cast<std::size_t>(session.size()), 0);
  // The runs left to do (all, unless a partial file of this study holds some), and when to write.
  if (!progress.empty()) results.resumed_runs = resume_runs(progress, results);
  std::vector<int> pending;
  for (int k = 0; k < total; ++k)
    if (!results.runs[static_cast<std::size_t>(k)].completed) pending.push_back(k);
  const int to_do = static_cast<int>(pending.size());
  const int batch = std::max(2 * session.size(), total / 20);
  int since_written = 0;
  auto count_done = [&] {
    if (!progress.empty() && ++since_written >= batch) {
      write_study_results(progress, results);
      since_written = 0;
    }
  };
  int next = 0, done = 0, working = session.size() - 1;
  auto hand_out = [&](int source) {
    while (next < to_do && outstanding[static_cast<std::size_t>(source)] < queued_per_rank) {
      check_mpi(MPI_Send(&pending[static_cast<std::size_t>(next)], 1, MPI_INT, source, work, MPI_COMM_WORLD), "MPI_Send");
      ++next;
      ++outstanding[static_cast<std::size_t>(source)];
    }
    if (next >= to_do && outstanding[static_cast<std::size_t>(source)] == 0) {
      check_mpi(MPI_Send(nullptr, 0, MPI_INT, source, stop, MPI_COMM_WORLD), "MPI_Send");
      --working;
    }
  };
  while (done < to_do || working > 0) {
    // A rank's message first; else a run here; else wait for a rank.
    int waiting = 0;
    MPI_Status status;
    check_mpi(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status), "MPI_Iprobe");
    if (!waiting && next < to_do) {
      run_study_sample(study, case_text, results.runs[static_cast<std::size_t>(pending[static_cast<std::size_t>(next++)])]);
      ++done;
      count_done();
      continue;
    }
    if (!waiting) check_mpi(MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Probe");
    const int source = status.MPI_SOURCE;
    if (status.MPI_TAG == ready) {
      check_mpi(MPI_Recv(nullptr, 0, MPI_INT, source, ready, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    } else {
      receive_result(source, results);
      --outstanding[static_cast<std::size_t>(source)];
      ++done;
      count_done();
    }
    hand_out(source);
  }
  finish_study(study, results);
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return results;
}

} // namespace cvs
