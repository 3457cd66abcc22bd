#include "pipeline/study/sweep.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/comparison/compare_case.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/parallel_for.hpp"
#include "pipeline/run/case_scalars.hpp"
#include "pipeline/run/run_case.hpp"
#include "pipeline/study/study_results_file.hpp"
#include "pipeline/files/sha256.hpp"
#include "pipeline/version.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace cvs {

namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw CaseError(file, "", "cannot read file");
  std::ostringstream bytes;
  bytes << stream.rdbuf();
  return bytes.str();
}

} // namespace

// One run: the variant loaded, simulated, its outputs read.
void run_study_sample(const Study& study, const std::string& case_text, StudyRun& run) {
  run.error.clear();
  run.outputs.assign(study.outputs.size(), std::numeric_limits<double>::quiet_NaN());
  try {
    const LoadedCase loaded = load_case(study.case_file, case_variant(study, case_text, run.inputs));
    Results results = simulate(loaded.model);
    compute_scalars(loaded.scalars, results);
    if (!results.solver.stopped_early.empty()) run.error = results.solver.stopped_early;
    CaseValidation validation;
    bool compared = false;
    for (std::size_t o = 0; o < study.outputs.size(); ++o) {
      const StudyOutput& output = study.outputs[o];
      bool found = false;
      if (output.kind == StudyOutput::Kind::scalar) {
        if (const Scalar* scalar = results.find_scalar(output.name)) {
          run.outputs[o] = scalar->value;
          found = true;
        }
      } else {
        if (!compared) compare_with_measurements(loaded, results, validation);
        compared = true;
        for (const CurveComparison& curve : validation.curves)
          if (curve.channel == output.name && curve.error.empty()) {
            run.outputs[o] = curve.score.iso18571.overall;
            found = true;
          }
      }
      if (!found) run.error += (run.error.empty() ? "" : "; ") + output.label() + " is not in the results";
    }
  } catch (...) {
    run.error = case_error_message(study.case_file);
  }
  run.completed = true;
}

std::string case_variant(const Study& study, const std::string& case_text, const std::vector<double>& values) {
  nlohmann::ordered_json document = nlohmann::ordered_json::parse(case_text);
  for (std::size_t i = 0; i < study.inputs.size(); ++i) {
    const StudyInput& input = study.inputs[i];
    const nlohmann::ordered_json::json_pointer pointer(input.pointer);
    const std::string where = "/inputs/" + std::to_string(i) + "/pointer";
    try {
      if (document.contains(pointer) && !document.at(pointer).is_number())
        throw CaseError(study.file, where, input.pointer + " addresses " + document.at(pointer).type_name() + " in " +
                                               study.case_file.string() + ", not a number");
      document[pointer] = values[i];
    } catch (const nlohmann::ordered_json::exception& error) {
      throw CaseError(study.file, where, input.pointer + " cannot be written in " + study.case_file.string() + ": " + error.what());
    }
  }
  // The scalars the study defines, under their outputs' names.
  for (const StudyOutput& output : study.outputs) {
    if (output.definition.is_null()) continue;
    nlohmann::ordered_json scalar = {{"name", output.name}};
    for (const auto& [key, value] : output.definition.items()) scalar[key] = value;
    document["scalars"].push_back(scalar);
  }
  return document.dump(1);
}

int resume_runs(const std::filesystem::path& progress, StudyResults& results) {
  std::error_code missing;
  if (!std::filesystem::exists(progress, missing)) return 0;
  StudyResults earlier;
  try {
    earlier = read_study_results(progress);
  } catch (const std::exception&) {
    return 0; // not a study file, or not this one's: run everything
  }
  if (earlier.key != results.key || earlier.runs.size() != results.runs.size()) return 0;
  int resumed = 0;
  for (std::size_t k = 0; k < results.runs.size(); ++k)
    if (earlier.runs[k].completed && earlier.runs[k].inputs == results.runs[k].inputs) {
      results.runs[k] = earlier.runs[k];
      ++resumed;
    }
  return resumed;
}

StudyResults prepare_study(const Study& study, std::string& case_text) {
  StudyResults results;
  results.study = study.name;
  results.case_file = study.case_file.string();
  for (const StudyInput& input : study.inputs) results.input_names.push_back(input.name);
  for (const StudyOutput& output : study.outputs) results.output_labels.push_back(output.label());
  case_text = file_text(study.case_file);
  results.key = sha256_hex(std::string(code_version()) + "\n" + file_text(study.file) + "\n" + case_text);
  // A pointer that cannot be written fails the study before any run.
  (void)case_variant(study, case_text, std::vector<double>(study.inputs.size(), 0.0));
  // Every run's outputs NaN until it runs, so that a partial file has a whole table.
  const std::vector<double> not_yet(study.outputs.size(), std::numeric_limits<double>::quiet_NaN());
  for (auto& values : design_runs(study.inputs, study.design)) results.runs.push_back({std::move(values), not_yet, {}});
  return results;
}

StudyResults run_study(const Study& study, int threads, const std::filesystem::path& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::string case_text;
  StudyResults results = prepare_study(study, case_text);
  if (progress.empty()) {
    parallel_for(results.runs.size(), threads, [&](std::size_t k) { run_study_sample(study, case_text, results.runs[k]); });
  } else {
    results.resumed_runs = resume_runs(progress, results);
    std::vector<std::size_t> pending;
    for (std::size_t k = 0; k < results.runs.size(); ++k)
      if (!results.runs[k].completed) pending.push_back(k);
    const std::size_t batch = std::max<std::size_t>(2 * static_cast<std::size_t>(std::max(1, threads)), results.runs.size() / 20);
    for (std::size_t start = 0; start < pending.size(); start += batch) {
      const std::size_t count = std::min(batch, pending.size() - start);
      parallel_for(count, threads, [&](std::size_t k) { run_study_sample(study, case_text, results.runs[pending[start + k]]); });
      write_study_results(progress, results);
    }
  }
  finish_study(study, results);
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return results;
}

void finish_study(const Study& study, StudyResults& results) {
  results.failed_runs = 0;
  results.indices.clear();
  results.effects.clear();
  results.index_errors.clear();
  for (const StudyRun& run : results.runs) {
    bool failed = false;
    for (double value : run.outputs) failed = failed || !std::isfinite(value);
    results.failed_runs += failed;
  }
  const bool saltelli = study.design.kind == StudyDesign::Kind::saltelli, morris = study.design.kind == StudyDesign::Kind::morris;
  if (!saltelli && !morris) return;
  // Each output's indices or effects, or why it has none.
  const int samples = study.design.samples, inputs = static_cast<int>(study.inputs.size());
  for (std::size_t o = 0; o < study.outputs.size(); ++o) {
    std::vector<double> values;
    for (const StudyRun& run : results.runs) values.push_back(run.outputs[o]);
    if (saltelli) results.indices.emplace_back();
    if (morris) results.effects.emplace_back();
    try {
      if (saltelli) results.indices.back() = sobol_indices(values, samples, inputs, study.bootstrap, study.design.seed);
      if (morris) results.effects.back() = elementary_effects(values, samples, inputs, study.design.levels, study.design.seed, study.bootstrap);
      results.index_errors.emplace_back();
    } catch (const std::invalid_argument& error) {
      results.index_errors.emplace_back(error.what());
    }
  }
}

} // namespace cvs
