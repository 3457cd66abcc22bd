// MPI (Open MPI, under `mpirun -np N` or a batch scheduler's launcher) for the commands that
// spread work over ranks: the studies' runs (pipeline/study/study_ranks) and the diagnosis's
// candidate fits (pipeline/ranks/rank_tasks). No cluster code of our own.
#pragma once

namespace cvs {

// Whether this process was started by an MPI launcher (Open MPI's, or a PMI/PMIx one).
bool launched_under_mpi();

// MPI for the life of the object: initialised on construction, finalised on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// Throws std::runtime_error naming the call when an MPI call did not succeed.
void check_mpi(int status, const char* call);

} // namespace cvs
