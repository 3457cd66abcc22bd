#include "pipeline/diagnosis/diagnosis_reuse.hpp"

#include "pipeline/files/sha256.hpp"
#include "pipeline/version.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace cvs {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return bytes.str();
}

// Every regular file under `folder` (or the file itself), into `files`.
void add_files_under(const fs::path& folder, std::set<fs::path>& files) {
  std::error_code ec;
  if (fs::is_regular_file(folder, ec)) {
    files.insert(folder);
    return;
  }
  if (!fs::is_directory(folder, ec)) {
    files.insert(folder); // missing: hashed as unreadable, so that its appearance changes the key
    return;
  }
  for (const auto& entry : fs::recursive_directory_iterator(folder, ec))
    if (entry.is_regular_file(ec)) files.insert(entry.path());
}

std::string absolute_path(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return (ec ? fs::absolute(path).lexically_normal() : canonical).string();
}

} // namespace

const std::string& code_identity() {
  static const std::string identity = [] {
    if (const auto bytes = file_bytes("/proc/self/exe")) return sha256_hex(*bytes);
    return std::string("version ") + code_version();
  }();
  return identity;
}

std::vector<fs::path> diagnosis_measured_files(const LoadedCase& loaded, const std::optional<fs::path>& measured) {
  std::set<fs::path> files;
  if (measured) {
    add_files_under(*measured, files);
  } else {
    for (const auto& comparison : loaded.comparisons) add_files_under(comparison.measured, files);
    for (const auto& comparison : loaded.scalar_comparisons) add_files_under(comparison.measured, files);
  }
  return {files.begin(), files.end()};
}

std::string diagnosis_input_hash(const LoadedCase& loaded, const DiagnosisOptions& options) {
  std::string key = "cvs-diagnosis-input/1\ncode " + code_identity() + "\ncase " + sha256_hex(loaded.sha256_input) + "\n";
  key += "depth " + std::to_string(options.depth) + "\nevaluations " + std::to_string(options.max_evaluations) + "\n";
  if (options.jacobian == JacobianSource::integrator_sensitivities) key += "jacobian integrator_sensitivities\n";
  if (!options.screening) key += "no screening\n";
  // Absolute paths, so that the key does not depend on the working directory.
  key += options.measured ? "measured folder " + absolute_path(*options.measured) + "\n" : "comparisons\n";
  for (const fs::path& file : diagnosis_measured_files(loaded, options.measured)) {
    const auto bytes = file_bytes(file);
    key += absolute_path(file) + " " + (bytes ? sha256_hex(*bytes) : std::string("unreadable")) + "\n";
  }
  return sha256_hex(key);
}

std::optional<nlohmann::json> reusable_diagnosis(const fs::path& directory, const std::string& hash) {
  std::error_code ec;
  if (!fs::is_regular_file(directory / "index.html", ec)) return std::nullopt;
  const auto bytes = file_bytes(directory / "diagnosis.json");
  if (!bytes) return std::nullopt;
  nlohmann::json document = nlohmann::json::parse(*bytes, nullptr, false);
  if (document.is_discarded() || !document.is_object()) return std::nullopt;
  const auto stored = document.find("input_hash");
  if (stored == document.end() || !stored->is_string() || stored->get<std::string>() != hash) return std::nullopt;
  return document;
}

} // namespace cvs
