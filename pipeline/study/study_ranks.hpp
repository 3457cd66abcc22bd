// Parameter studies over MPI ranks (Open MPI, under `mpirun -np N` or a batch scheduler's
// launcher). Rank 0 hands out runs to whichever rank returns one (dynamic load balance; each rank
// holds the next run queued while it works), runs some itself while no rank is waiting, and
// gathers every run's outputs and error. A run's results are run_study_sample's whichever rank runs it, so the table is the one
// the threads give. Only rank 0 returns the results; the other ranks return nothing.
#pragma once

#include "pipeline/ranks/mpi_session.hpp"
#include "pipeline/study/sweep.hpp"

#include <optional>

namespace cvs {

// The study's runs spread over the session's ranks; the results on rank 0, nothing elsewhere.
// With `progress` given, rank 0 resumes from it and writes the results so far to it after about
// every twentieth of the design, as run_study does.
std::optional<StudyResults> run_study_on_ranks(const Study& study, const MpiSession& session,
                                               const std::filesystem::path& progress = {});

} // namespace cvs
