// A libFuzzer target (make fuzz): CVS_FUZZ_ENTRY names the entry point of
// tests/fuzz/fuzz_entry_points.hpp it drives.
#include "tests/fuzz/fuzz_entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)cvs::fuzz::CVS_FUZZ_ENTRY(data, size);
  return 0;
}
