#include "pipeline/ranks/mpi_session.hpp"

#include <mpi.h>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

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

namespace {

// Under AddressSanitizer (make sanitize): what Open MPI allocates while it starts and stops is
// left out of the leak check. Its runtime keeps that memory to the process's end, in plugins it
// unloads at MPI_Finalize, so a suppression by library cannot match their frames; what the
// project allocates between the two is still checked.
struct MpiRuntimeAllocations {
  MpiRuntimeAllocations() {
#if defined(__SANITIZE_ADDRESS__)
    __lsan_disable();
#endif
  }
  ~MpiRuntimeAllocations() {
#if defined(__SANITIZE_ADDRESS__)
    __lsan_enable();
#endif
  }
};

} // namespace

MpiSession::MpiSession() {
  const MpiRuntimeAllocations ignored;
  check_mpi(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  const MpiRuntimeAllocations ignored;
  MPI_Finalize();
}

} // namespace cvs
