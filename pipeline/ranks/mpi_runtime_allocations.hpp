// Under AddressSanitizer (make sanitize): what Open MPI allocates inside its own calls is left out
// of the leak check, and its components stay loaded to the process's end. Its runtime keeps some
// memory to the process's end, in globals of plugins (mca_*.so) it unloads at MPI_Finalize; once
// unloaded, nothing points at that memory and the leak check would report it, from frames no
// suppression can name. What the project allocates between the calls is still checked. Elsewhere
// it does nothing.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>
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

// Under AddressSanitizer, marks every loaded Open MPI or PMIx component (a shared object named
// mca_*) resident (RTLD_NODELETE), so that MPI_Finalize's dlclose leaves its globals in place.
inline void keep_mpi_components_loaded() {
#if defined(__SANITIZE_ADDRESS__)
  std::vector<std::string> components;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* found) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.find("/mca_") != std::string::npos) static_cast<std::vector<std::string>*>(found)->push_back(name);
        return 0;
      },
      &components);
  for (const std::string& component : components) dlopen(component.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

// An MPI call made so: mpi_call([&] { return MPI_Send(...); }).
template <class Call>
int mpi_call(const Call& call) {
  const MpiRuntimeAllocations ignored;
  return call();
}

} // namespace cvs
