#include "pipeline/run/run_case.hpp"
#include "pipeline/run/results_xdmf.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/run/case_scalars.hpp"
#include "pipeline/run/physics_gates.hpp"
#include "pipeline/files/sha256.hpp"
#include "pipeline/run/results_file.hpp"
#include "pipeline/version.hpp"

#include <chrono>
#include <exception>
#include <utility>
#include <mutex>

namespace cvs {

namespace {
// The Debian HDF5 library is not built thread-safe: one writer at a time.
std::mutex hdf5_mutex;
} // namespace

CaseRun run_case(const std::filesystem::path& case_file, const std::filesystem::path& results_file) {
  CaseRun run;
  run.case_name = case_file.stem().string();
  run.case_file = case_file;
  run.results_file = results_file;
  run.code_version = code_version();
  const auto start = std::chrono::steady_clock::now();
  try {
    const LoadedCase& loaded = run.loaded.emplace(load_case(case_file));
    run.case_name = loaded.name;
    run.warnings = loaded.warnings;
    run.case_sha256 = sha256_hex(loaded.sha256_input);
    Results simulated = simulate(loaded.model);
    compute_scalars(loaded.scalars, simulated);
    simulated.messages.insert(simulated.messages.begin(), loaded.warnings.begin(), loaded.warnings.end());
    run.gates = physics_gates(loaded.model, simulated, loaded.injury_channels);
    for (const PhysicsGate& gate : run.gates) simulated.messages.push_back("physics gate " + gate.name + ": " + gate.message);
    run.warnings = simulated.messages;
    const Results& results = run.results.emplace(std::move(simulated));
    ResultsMetadata metadata;
    metadata.case_name = loaded.name;
    metadata.case_sha256 = run.case_sha256;
    metadata.code_version = run.code_version;
    metadata.created_utc = utc_timestamp_now();
    {
      const std::lock_guard<std::mutex> lock(hdf5_mutex);
      write_results_file(results, metadata, results_file);
    }
    write_results_xdmf(results, results_file);
    run.succeeded = true;
  } catch (...) {
    run.error = case_error_message(case_file);
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

std::string case_error_message(const std::filesystem::path& case_file) {
  try {
    throw;
  } catch (const CaseError& error) {
    return error.what();
  } catch (const std::exception& error) {
    return case_file.string() + ": " + error.what();
  }
}

} // namespace cvs
