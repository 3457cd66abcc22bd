// `cvs validate`: every case of a folder validated (validate_suite), a progress line per case,
// the report written, the summary and, with --check, the ratings that fell.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/diagnosis/diagnosis_summary.hpp"
#include "pipeline/validation/validate_suite.hpp"
#include "reports/html_report.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

namespace cvs {

namespace {

// The progress lines of one finished case: status and time, then each comparison's rating or why
// it was not made, and the simulated curves that could not be plotted.
void print_case_progress(std::size_t finished, std::size_t total, const CaseValidation& validation) {
  const bool stopped = validation.succeeded && !validation.solver.stopped_early.empty();
  const bool gated = validation.succeeded && !validation.gates.empty();
  std::printf("[%zu/%zu] %-60s %s %.2f s\n", finished, total, validation.case_file.string().c_str(),
              !validation.succeeded ? "FAILED" : stopped ? "STOPPED" : gated ? "GATED " : "ok    ", validation.wall_seconds);
  if (!validation.succeeded) std::printf("        %s\n", validation.error.c_str());
  if (stopped) std::printf("        %s\n", validation.solver.stopped_early.c_str());
  for (const auto& gate : validation.gates) std::printf("        physics gate %s: %s\n", gate.name.c_str(), gate.message.c_str());
  for (const auto& curve : validation.curves) {
    // Rated over time even when plotted against another channel.
    const std::string& name = curve.channel;
    if (curve.error.empty())
      std::printf("        %-34s ISO 18571 %.3f %s\n", name.c_str(), curve.score.iso18571.overall,
                  curve.score.iso18571.grade.c_str());
    else
      std::printf("        %-34s not compared: %s\n", name.c_str(), curve.error.c_str());
  }
  for (const auto& scalar : validation.scalars)
    if (scalar.error.empty())
      std::printf("        %-34s %.4g against %.4g measured (%+.1f %%)\n", scalar.name.c_str(), scalar.simulated,
                  scalar.measured, 100.0 * scalar.relative_error);
    else
      std::printf("        %-34s not compared: %s\n", scalar.name.c_str(), scalar.error.c_str());
  for (const auto& plot : validation.plots)
    if (!plot.error.empty()) std::printf("        %-34s not plotted: %s\n", plot.channel.c_str(), plot.error.c_str());
  std::fflush(stdout);
}

int validate_command(const std::vector<std::string>& arguments) {
  SuiteOptions options;
  options.workers = std::max(1u, std::thread::hardware_concurrency());
  bool check = false;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (argument == "--cases" && i + 1 < arguments.size()) options.cases = arguments[++i];
    else if (argument == "--out" && i + 1 < arguments.size()) options.out = arguments[++i];
    else if (argument == "-j" && i + 1 < arguments.size()) options.workers = static_cast<unsigned>(std::max(1, std::stoi(arguments[++i])));
    else if (argument == "--history" && i + 1 < arguments.size()) options.history_file = arguments[++i];
    else if (argument == "--no-history") options.record_history = false;
    else if (argument == "--check") check = true;
    else if (argument == "--threshold" && i + 1 < arguments.size()) options.threshold = std::stod(arguments[++i]);
    else return usage_error("cvs validate: unknown argument " + argument);
  }
  if (!std::filesystem::is_directory(options.cases)) {
    std::cerr << "cvs validate: " << options.cases.string() << ": not a directory\n";
    return 2;
  }
  options.on_case_finished = print_case_progress;
  const SuiteValidation suite = validate_suite(options);

  // The report, with each comparison's trend.
  const std::filesystem::path report = options.out / "report";
  // Diagnosis pages under <out>/diagnosis (cvs diagnose writes there by default) are linked.
  write_html_report(suite.cases, report, suite.trends, find_diagnosis_summaries(options.out / "diagnosis"));
  std::printf("%zu cases: %zu succeeded, %zu failed; report %s\n", suite.cases.size(), suite.cases.size() - suite.failed,
              suite.failed, (report / "index.html").string().c_str());

  int status = suite.failed == 0 ? 0 : 1;
  if (check) {
    for (const auto& drop : suite.rating_drops) {
      std::printf("rating fell: %s %s %.3f (%s) -> %.3f (%s)\n", drop.case_name.c_str(), drop.comparison.c_str(),
                  drop.previous, drop.previous_version.c_str(), drop.now, drop.version.c_str());
      status = 3;
    }
    // A run that tripped a physics gate: its ratings are not trusted, rising or falling.
    for (const auto& validation : suite.cases)
      for (const auto& gate : validation.gates) {
        std::printf("not trusted: %s: physics gate %s: %s\n", validation.case_name.c_str(), gate.name.c_str(), gate.message.c_str());
        status = 3;
      }
  }
  return status;
}

} // namespace

const Subcommand validate_subcommand{"validate", R"(  cvs validate [--cases DIR] [--out DIR] [-j N] [--history FILE] [--no-history] [--check [--threshold T]]
                                        run every case under DIR (default cases/; not cases/models/),
                                        compare each with its measured data, write <out>/results/...,
                                        <out>/report/index.html and append every rating to the history
                                        (default reports/correlation_history.tsv); exit 1 if a case
                                        failed, 3 with --check if a rating fell by more than T (0.02)
                                        since the previous version of the code or the case, or a run
                                        tripped a physics gate (NaN, beyond 1000 g, HIC36 over 10,000)
)", validate_command};

} // namespace cvs
