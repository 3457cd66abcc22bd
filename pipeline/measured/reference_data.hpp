// The exact reference curves of the verification cases as measured data (CSV under
// measured/verification/<case>/exact.csv, each folder with its provenance), made by
// `cvs reference`; the verification cases compare with them as they would with a test.
#pragma once

#include <filesystem>

namespace cvs {

void write_reference_curves(const std::filesystem::path& directory);

} // namespace cvs
