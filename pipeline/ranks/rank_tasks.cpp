#include "pipeline/ranks/rank_tasks.hpp"

#include "pipeline/ranks/mpi_runtime_allocations.hpp"

#include <mpi.h>

#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <utility>

namespace cvs {

namespace {

// Messages: a rank says it is ready or returns a task's bytes (tag result, its index first);
// rank 0 answers with tasks' indices, or stop once it has none left for that rank.
enum SharedTaskTag : int { task_ready = 11, task_result = 12, task_work = 13, task_stop = 14 };

// The task's bytes, or the job's end when it throws.
std::string run_or_abort(const std::function<std::string(std::size_t)>& task, std::size_t k) {
  try {
    return task(k);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "cvs: a task spread over MPI ranks failed: %s\n", error.what());
  } catch (...) {
    std::fprintf(stderr, "cvs: a task spread over MPI ranks failed\n");
  }
  MPI_Abort(MPI_COMM_WORLD, 2);
  return {};
}

void send_task_result(std::uint64_t index, const std::string& bytes) {
  std::string message(sizeof index, '\0');
  for (std::size_t b = 0; b < sizeof index; ++b) message[b] = static_cast<char>((index >> (8 * b)) & 0xff);
  message += bytes;
  check_mpi(mpi_call([&] { return MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, task_result, MPI_COMM_WORLD); }),
            "MPI_Send");
}

// Receives a task's bytes from `source` and gives them to `gather`.
void receive_task_result(int source, const std::function<void(std::size_t, std::string)>& gather) {
  MPI_Status status;
  check_mpi(mpi_call([&] { return MPI_Probe(source, task_result, MPI_COMM_WORLD, &status); }), "MPI_Probe");
  int length = 0;
  mpi_call([&] { return MPI_Get_count(&status, MPI_CHAR, &length); });
  std::string message(static_cast<std::size_t>(length), '\0');
  check_mpi(mpi_call([&] { return MPI_Recv(message.data(), length, MPI_CHAR, source, task_result, MPI_COMM_WORLD, MPI_STATUS_IGNORE); }), "MPI_Recv");
  std::uint64_t index = 0;
  for (std::size_t b = 0; b < sizeof index; ++b) index |= static_cast<std::uint64_t>(static_cast<unsigned char>(message[b])) << (8 * b);
  gather(static_cast<std::size_t>(index), message.substr(sizeof index));
}

// Rank 0's results to every rank: the lengths, then the bytes together.
void broadcast_results(std::vector<std::string>& results) {
  std::vector<std::uint64_t> lengths;
  std::string joined;
  for (const std::string& bytes : results) {
    lengths.push_back(bytes.size());
    joined += bytes;
  }
  check_mpi(mpi_call([&] { return MPI_Bcast(lengths.data(), static_cast<int>(lengths.size()), MPI_UINT64_T, 0, MPI_COMM_WORLD); }),
            "MPI_Bcast");
  std::uint64_t total = 0;
  for (const std::uint64_t length : lengths) total += length;
  joined.resize(total);
  // In pieces below 2^31 bytes (MPI counts are int).
  constexpr std::uint64_t piece = 1u << 30;
  for (std::uint64_t at = 0; at < total; at += piece)
    check_mpi(mpi_call([&] { return MPI_Bcast(joined.data() + at, static_cast<int>(std::min(piece, total - at)), MPI_CHAR, 0, MPI_COMM_WORLD); }),
              "MPI_Bcast");
  std::uint64_t at = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    results[k] = joined.substr(at, lengths[k]);
    at += lengths[k];
  }
}

} // namespace

void farm_out_tasks(const MpiSession& session, const std::vector<std::size_t>& tasks,
                    const std::function<std::string(std::size_t)>& task, const std::function<void(std::size_t, std::string)>& gather,
                    int queued_per_rank) {
  if (session.rank() != 0) {
    check_mpi(mpi_call([&] { return MPI_Send(nullptr, 0, MPI_INT, 0, task_ready, MPI_COMM_WORLD); }), "MPI_Send");
    for (;;) {
      std::uint64_t index = 0;
      MPI_Status status;
      check_mpi(mpi_call([&] { return MPI_Recv(&index, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status); }), "MPI_Recv");
      if (status.MPI_TAG == task_stop) return;
      send_task_result(index, run_or_abort(task, static_cast<std::size_t>(index)));
    }
  }
  // Each rank holds up to queued_per_rank tasks, the next ones queued while it works, as long as
  // more tasks are left than ranks (else a queued task could wait while a rank idles).
  queued_per_rank = std::max(1, queued_per_rank);
  std::vector<int> outstanding(static_cast<std::size_t>(session.size()), 0);
  const std::size_t count = tasks.size();
  std::size_t next = 0, done = 0;
  int working = session.size() - 1;
  auto hand_out = [&](int source) {
    int& held = outstanding[static_cast<std::size_t>(source)];
    while (next < count && held < queued_per_rank && (held == 0 || count - next > static_cast<std::size_t>(session.size()))) {
      const std::uint64_t id = tasks[next];
      check_mpi(mpi_call([&] { return MPI_Send(&id, 1, MPI_UINT64_T, source, task_work, MPI_COMM_WORLD); }), "MPI_Send");
      ++next;
      ++held;
    }
    if (next >= count && held == 0) {
      check_mpi(mpi_call([&] { return MPI_Send(nullptr, 0, MPI_UINT64_T, source, task_stop, MPI_COMM_WORLD); }), "MPI_Send");
      --working;
    }
  };
  // Every rank's first tasks before rank 0 takes one: the ranks arrive together, as they run the
  // same steps before, and a task taken at once would keep rank 0 from handing out until it ends.
  for (int r = 1; r < session.size(); ++r) {
    MPI_Status status;
    check_mpi(mpi_call([&] { return MPI_Recv(nullptr, 0, MPI_INT, MPI_ANY_SOURCE, task_ready, MPI_COMM_WORLD, &status); }), "MPI_Recv");
    hand_out(status.MPI_SOURCE);
  }
  while (done < count || working > 0) {
    // A rank's message first; else a task here; else wait for a rank.
    int waiting = 0;
    MPI_Status status;
    check_mpi(mpi_call([&] { return MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status); }), "MPI_Iprobe");
    if (!waiting && next < count) {
      const std::size_t id = tasks[next++];
      gather(id, run_or_abort(task, id));
      ++done;
      continue;
    }
    if (!waiting) check_mpi(mpi_call([&] { return MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status); }), "MPI_Probe");
    const int source = status.MPI_SOURCE;
    receive_task_result(source, gather);
    --outstanding[static_cast<std::size_t>(source)];
    ++done;
    hand_out(source);
  }
}

std::vector<std::string> run_shared_tasks(const MpiSession& session, std::size_t count,
                                          const std::function<std::string(std::size_t)>& task) {
  std::vector<std::string> results(count);
  std::vector<std::size_t> ids(count);
  for (std::size_t k = 0; k < count; ++k) ids[k] = k;
  farm_out_tasks(session, ids, task, [&](std::size_t k, std::string bytes) { results.at(k) = std::move(bytes); }, 1);
  broadcast_results(results);
  return results;
}

} // namespace cvs
