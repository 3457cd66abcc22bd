// Work spread over MPI ranks, with no cluster code of our own: rank 0 hands out tasks to whichever
// rank returns one (dynamic load balance) and runs some itself while no rank waits. Two uses:
//   farm_out_tasks    the results gathered on rank 0 as they come (the studies' runs)
//   run_shared_tasks  the results broadcast to every rank (the diagnosis's candidate fits, whose
//                     outcome steers what every rank does next)
// Every rank calls them with the same count, as collective calls.
#pragma once

#include "pipeline/ranks/mpi_session.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cvs {

// Runs task(id), on the rank it lands on, for every id of `tasks` (rank 0's list; the other ranks
// run what rank 0 hands them and may pass any list); on rank 0, gather(id, bytes) takes each
// task's bytes as they arrive (its own tasks' too); the other ranks return once no task is left
// for them. Each rank holds up to `queued_per_rank` tasks, the next queued while it works (2 hides
// the messages' latency behind short tasks; 1 for long ones, which a queue would keep from an
// idle rank). A task that throws ends the whole MPI job (MPI_Abort) with its message, since the
// other ranks would wait for it for ever.
void farm_out_tasks(const MpiSession& session, const std::vector<std::size_t>& tasks,
                    const std::function<std::string(std::size_t)>& task, const std::function<void(std::size_t, std::string)>& gather,
                    int queued_per_rank);

// The tasks 0 .. count - 1 so, one at a time per rank (they are long: a candidate's fit), then
// every task's bytes, in order, on every rank (every rank passing the same count).
std::vector<std::string> run_shared_tasks(const MpiSession& session, std::size_t count,
                                          const std::function<std::string(std::size_t)>& task);

} // namespace cvs
