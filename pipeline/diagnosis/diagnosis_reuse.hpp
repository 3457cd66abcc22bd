// Reusing a diagnosis whose inputs are unchanged, so that a second `make validate` spends its time
// only on what changed. The key is the SHA-256 of the program's own bytes (any change of the code
// changes it), of every case file read, of every measured file the diagnosis may read, and of the
// options that change its answer (depth, evaluations per fit; not the threads, which change only
// its speed). `cvs diagnose` reuses a page whose diagnosis.json holds the same key, unless --force;
// diagnose() itself never reuses.
#pragma once

#include "pipeline/case/loaded_case.hpp"
#include "pipeline/diagnosis/diagnose.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cvs {

// The SHA-256 of the running program's file (/proc/self/exe), computed once per process; when it
// cannot be read, "version " + code_version() (which misses uncommitted edits).
const std::string& code_identity();

// The measured files a diagnosis of `loaded` may read, sorted: every regular file under the
// ISO-MME folder `measured` when given, else those of the case's comparisons (a CSV file, or every
// file under an ISO-MME folder) and scalar comparisons.
std::vector<std::filesystem::path> diagnosis_measured_files(const LoadedCase& loaded,
                                                            const std::optional<std::filesystem::path>& measured);

// The key described above, 64 hexadecimal characters. Throws std::runtime_error naming a
// measured file that cannot be read.
std::string diagnosis_input_hash(const LoadedCase& loaded, const DiagnosisOptions& options);

// The diagnosis.json under `directory` when it holds `input_hash` == `hash` and the page
// (index.html) is there too; nullopt otherwise (missing, unreadable, another key).
std::optional<nlohmann::json> reusable_diagnosis(const std::filesystem::path& directory, const std::string& hash);

} // namespace cvs
