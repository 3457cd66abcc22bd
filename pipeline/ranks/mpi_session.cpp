#include "pipeline/ranks/mpi_session.hpp"

#include "pipeline/ranks/mpi_runtime_allocations.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace cvs {

bool launched_under_mpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(variable)) return true;
  return false;
}

void check_mpi(int status, const char* call) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI ") + call + " failed");
}

MpiSession::MpiSession() {
  const MpiRuntimeAllocations ignored;
  check_mpi(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  keep_mpi_components_loaded();
}

MpiSession::~MpiSession() {
  const MpiRuntimeAllocations ignored;
  keep_mpi_components_loaded();
  MPI_Finalize();
}

} // namespace cvs
