// Under AddressSanitizer (make sanitize): what Open MPI allocates inside its own calls is left out
// of the leak check. Its runtime keeps some of that memory to the process's end, in plugins it
// unloads at MPI_Finalize, so a suppression by library cannot match their frames; what the
// project allocates between the calls is still checked. Elsewhere it does nothing.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace cvs {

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
  MpiRuntimeAllocations(const MpiRuntimeAllocations&) = delete;
  MpiRuntimeAllocations& operator=(const MpiRuntimeAllocations&) = delete;
};

// An MPI call made so: mpi_call([&] { return MPI_Send(...); }).
template <class Call>
int mpi_call(const Call& call) {
  const MpiRuntimeAllocations ignored;
  return call();
}

} // namespace cvs
