// The `cvs` command line: run one case, or validate (run) every case of a folder.
#include "pipeline/json/case_error.hpp"
#include "pipeline/signal/cfc_filter.hpp"
#include "pipeline/validation/correlation_history.hpp"
#include "reports/html_report.hpp"
#include "pipeline/metrics/curve_score.hpp"
#include "pipeline/metrics/injury_summary.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/units/measured_units.hpp"
#include "pipeline/measured/reference_data.hpp"
#include "pipeline/run/results_file.hpp"
#include "pipeline/run/run_case.hpp"
#include "pipeline/validation/case_files.hpp"
#include "pipeline/validation/validate_case.hpp"
#include "pipeline/diagnosis/synthesize.hpp"
#include "pipeline/cli/diagnose_command.hpp"
#include "pipeline/version.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr const char* usage = R"(usage:
  cvs run CASE.json [--out FILE.h5]     run one case (default output: out/results/<case>.h5)
  cvs validate [--cases DIR] [--out DIR] [-j N] [--history FILE] [--no-history] [--check [--threshold T]]
                                        run every case under DIR (default cases/; not cases/models/),
                                        compare each with its measured data, write <out>/results/...,
                                        <out>/report/index.html and append every rating to the history
                                        (default reports/correlation_history.tsv); exit 1 if a case
                                        failed, 3 with --check if a rating fell by more than T (0.02)
                                        since the previous version of the code or the case
  cvs history [--case C] [--channel X] [--history FILE]
                                        the ratings over versions
  cvs show FILE.h5 [--csv CHANNEL...]   summarise a results file (scalars, channels with their
                                        range and the time of their extremes, solver statistics,
                                        messages), or print channels as CSV (time first)
  cvs score TEST.csv CAE.csv [--json]   ISO/TS 18571 ratings (corridor, phase, magnitude, slope,
                                        overall, grade), peak and timing errors, Sprague & Geers and
                                        NRMSE of two curves (CSV: time column, one value column),
                                        on a common 10 kHz base over their shared time range
  cvs filter --cfc N IN.csv OUT.csv     SAE J211 CFC N filter of every channel of a CSV
  cvs injury IN.csv [--json]            HIC15 and HIC36 with t1/t2, severity index (HSI/CSI) and
                                        3 ms clip of a resultant acceleration (g or m/s^2)
  cvs reference [--out DIR]             write the verification cases' exact reference curves
                                        (default measured/verification)
  cvs synthesize CASE.json --truth TRUTH.json --out DIR
                                        synthetic measured data: run the case with the truth's
                                        effects, apply its lab sensor model, write the ISO-MME
                                        test folder DIR (exit 2 on bad input)
  cvs diagnose CASE.json [--measured DIR] [--depth N] [--out DIR] [-j N]
                                        where the case fails against its measured curves (the
                                        case's comparisons, or every channel of the ISO-MME folder
                                        DIR), which effect of the library is missing (each fitted,
                                        ranked by the rating it reaches, claimed only at the noise
                                        floor), the fix; writes DIR (default out/diagnosis/<case>)
                                        /diagnosis.json and index.html, linked from the report of
                                        a later cvs validate --out out
  cvs version                           print the code version
)";

// The first value column of a curve CSV, in SI when `to_si`, else as written.
cvs::Signal read_first_curve(const std::string& file, std::string* unit, double* si_per_unit) {
  const cvs::MeasuredDataset dataset = cvs::read_measured_csv(file);
  if (dataset.channels.empty()) throw std::runtime_error(file + ": no value column");
  const cvs::MeasuredChannel& channel = dataset.channels.front();
  const auto found = cvs::find_measured_unit(channel.unit);
  *unit = channel.unit;
  *si_per_unit = found ? found->si_per_unit : 1.0;
  return cvs::signal_of(channel);
}

int score_command(const std::vector<std::string>& arguments) {
  if (arguments.size() < 2) {
    std::cerr << usage;
    return 2;
  }
  const bool json = arguments.size() > 2 && arguments[2] == "--json";
  std::string test_unit, cae_unit;
  double test_si = 1.0, cae_si = 1.0;
  const cvs::Signal test = read_first_curve(arguments[0], &test_unit, &test_si);
  cvs::Signal cae = read_first_curve(arguments[1], &cae_unit, &cae_si);
  const auto test_dimension = cvs::find_measured_unit(test_unit), cae_dimension = cvs::find_measured_unit(cae_unit);
  if (test_dimension && cae_dimension && test_dimension->dimension != cae_dimension->dimension) {
    std::cerr << "cvs score: the curves' units do not measure the same quantity (" << test_unit << ", " << cae_unit << ")\n";
    return 1;
  }
  // The CAE curve in the test's unit.
  for (double& value : cae.values) value *= cae_si / test_si;
  const cvs::CurveScore score = cvs::score_curves(test, cae);
  if (json) {
    std::cout << cvs::to_json(score).dump(2) << "\n";
    return 0;
  }
  const auto& iso = score.iso18571;
  std::printf("ISO/TS 18571 over %.4f..%.4f s (%zu samples at 10 kHz)\n", score.start, score.end, score.samples);
  std::printf("  corridor Z %.3f  phase EP %.3f (shift %d samples)  magnitude EM %.3f  slope ES %.3f\n", iso.corridor,
              iso.phase, iso.phase_shift_samples, iso.magnitude, iso.slope);
  std::printf("  overall R %.3f  grade %s\n", iso.overall, iso.grade.c_str());
  std::printf("peak error %.2f %%, time of peak error %.2f ms\n", 100.0 * score.peak_error, 1000.0 * score.time_of_peak_error);
  std::printf("Sprague & Geers M %.3f P %.3f C %.3f, NRMSE %.3f\n", score.sprague_geers.magnitude, score.sprague_geers.phase,
              score.sprague_geers.comprehensive, score.normalized_rms_error);
  return 0;
}

int filter_command(const std::vector<std::string>& arguments) {
  if (arguments.size() != 4 || arguments[0] != "--cfc") {
    std::cerr << usage;
    return 2;
  }
  const double cfc = std::stod(arguments[1]);
  cvs::MeasuredDataset dataset = cvs::read_measured_csv(arguments[2]);
  for (auto& channel : dataset.channels) {
    if (!std::isfinite(channel.sampling_interval)) {
      std::cerr << "cvs filter: " << arguments[2] << ": channel " << channel.name << " is not uniformly sampled\n";
      return 1;
    }
    channel.values = cvs::cfc_filter(channel.values, channel.sampling_interval, cfc);
    channel.filter_class = "CFC" + arguments[1];
  }
  cvs::write_measured_csv(dataset, arguments[3]);
  return 0;
}

int injury_command(const std::vector<std::string>& arguments) {
  if (arguments.empty()) {
    std::cerr << usage;
    return 2;
  }
  std::string unit;
  double si = 1.0;
  cvs::Signal curve = read_first_curve(arguments[0], &unit, &si);
  for (double& value : curve.values) value *= si / 9.80665; // to g
  const cvs::InjurySummary summary = cvs::injury_summary(curve);
  if (arguments.size() > 1 && arguments[1] == "--json") {
    std::cout << cvs::to_json(summary).dump(2) << "\n";
    return 0;
  }
  std::printf("HIC15 %.1f (t1 %.4f s, t2 %.4f s)\n", summary.hic15.value, summary.hic15.t1, summary.hic15.t2);
  std::printf("HIC36 %.1f (t1 %.4f s, t2 %.4f s)\n", summary.hic36.value, summary.hic36.t1, summary.hic36.t2);
  std::printf("severity index %.1f, 3 ms clip %.2f g (single window %.2f g)\n", summary.severity_index, summary.three_ms_clip,
              summary.three_ms_clip_single);
  return 0;
}

int show_command(const std::vector<std::string>& arguments) {
  if (arguments.empty()) {
    std::cerr << usage;
    return 2;
  }
  cvs::ResultsMetadata metadata;
  const cvs::Results results = cvs::read_results_file(arguments[0], &metadata);
  if (arguments.size() > 1 && arguments[1] == "--csv") {
    std::vector<const cvs::Channel*> channels;
    for (std::size_t i = 2; i < arguments.size(); ++i) {
      const cvs::Channel* channel = results.find_channel(arguments[i]);
      if (!channel) {
        std::cerr << "cvs show: " << arguments[0] << ": no channel " << arguments[i] << "\n";
        return 1;
      }
      channels.push_back(channel);
    }
    std::printf("time [s]");
    for (const auto* channel : channels) std::printf(",%s [%s]", channel->name.c_str(), channel->unit.c_str());
    std::printf("\n");
    for (std::size_t k = 0; k < results.time.size(); ++k) {
      std::printf("%.9g", results.time[k]);
      for (const auto* channel : channels) std::printf(",%.9g", channel->values[k]);
      std::printf("\n");
    }
    return 0;
  }
  std::printf("case %s, code %s, created %s\n", metadata.case_name.c_str(), metadata.code_version.c_str(),
              metadata.created_utc.c_str());
  // A quasi-static run counts equilibria and KINSOL's Newton iterations in the same fields.
  if (results.solver.method == "quasi_static")
    std::printf("solver quasi_static: %ld equilibria, %ld Newton iterations, %.3f s\n", results.solver.steps,
                results.solver.rhs_evaluations, results.solver.wall_seconds);
  else
    std::printf("solver %s: %ld steps, %ld right-hand sides, %ld events, %.3f s\n", results.solver.method.c_str(),
                results.solver.steps, results.solver.rhs_evaluations, results.solver.events, results.solver.wall_seconds);
  for (const auto& scalar : results.scalars)
    std::printf("scalar  %-40s %14.6g %s\n", scalar.name.c_str(), scalar.value, scalar.unit.c_str());
  for (const auto& channel : results.channels) {
    if (channel.values.empty()) continue;
    const auto [low, high] = std::minmax_element(channel.values.begin(), channel.values.end());
    std::printf("channel %-40s min %12.5g at %8.4f s   max %12.5g at %8.4f s  [%s]\n", channel.name.c_str(), *low,
                results.time[low - channel.values.begin()], *high, results.time[high - channel.values.begin()],
                channel.unit.c_str());
  }
  for (const auto& message : results.messages) std::printf("message %s\n", message.c_str());
  return 0;
}

int run_command(const std::vector<std::string>& arguments) {
  if (arguments.empty()) {
    std::cerr << usage;
    return 2;
  }
  std::filesystem::path case_file = arguments[0];
  std::filesystem::path out = std::filesystem::path("out") / "results" / case_file.stem();
  out.replace_extension(".h5");
  for (std::size_t i = 1; i < arguments.size(); ++i) {
    if (arguments[i] == "--out" && i + 1 < arguments.size()) out = arguments[++i];
    else {
      std::cerr << "cvs run: unknown argument " << arguments[i] << "\n" << usage;
      return 2;
    }
  }
  const cvs::CaseRun run = cvs::run_case(case_file, out);
  for (const auto& warning : run.warnings) std::cerr << "warning: " << warning << "\n";
  if (!run.succeeded) {
    std::cerr << "error: " << run.error << "\n";
    return 1;
  }
  std::cout << "wrote " << run.results_file.string() << " (" << run.wall_seconds << " s)\n";
  return 0;
}

int synthesize_command(const std::vector<std::string>& arguments) {
  std::filesystem::path case_file, truth_file, out;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    if (arguments[i] == "--truth" && i + 1 < arguments.size()) truth_file = arguments[++i];
    else if (arguments[i] == "--out" && i + 1 < arguments.size()) out = arguments[++i];
    else if (case_file.empty() && arguments[i].rfind("--", 0) != 0) case_file = arguments[i];
    else {
      std::cerr << "cvs synthesize: unknown argument " << arguments[i] << "\n" << usage;
      return 2;
    }
  }
  if (case_file.empty() || truth_file.empty() || out.empty()) {
    std::cerr << "cvs synthesize: needs CASE.json, --truth TRUTH.json and --out DIR\n" << usage;
    return 2;
  }
  try {
    const cvs::SynthesisResult result = cvs::synthesize(case_file, truth_file, out);
    for (const auto& warning : result.warnings) std::cerr << "warning: " << warning << "\n";
    std::cout << "wrote " << result.directory.string() << " (" << result.channels.size()
              << (result.channels.size() == 1 ? " channel:" : " channels:");
    for (const auto& channel : result.channels) std::cout << " " << channel;
    std::cout << ")\n";
    return 0;
  } catch (const cvs::CaseError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
}

int validate_command(const std::vector<std::string>& arguments) {
  std::filesystem::path cases = "cases", out = "out", history_file = "reports/correlation_history.tsv";
  unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  bool record_history = true, check = false;
  double threshold = 0.02;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& a = arguments[i];
    if (a == "--cases" && i + 1 < arguments.size()) cases = arguments[++i];
    else if (a == "--out" && i + 1 < arguments.size()) out = arguments[++i];
    else if (a == "-j" && i + 1 < arguments.size()) workers = static_cast<unsigned>(std::max(1, std::stoi(arguments[++i])));
    else if (a == "--history" && i + 1 < arguments.size()) history_file = arguments[++i];
    else if (a == "--no-history") record_history = false;
    else if (a == "--check") check = true;
    else if (a == "--threshold" && i + 1 < arguments.size()) threshold = std::stod(arguments[++i]);
    else {
      std::cerr << "cvs validate: unknown argument " << a << "\n" << usage;
      return 2;
    }
  }
  if (!std::filesystem::is_directory(cases)) {
    std::cerr << "cvs validate: " << cases.string() << ": not a directory\n";
    return 2;
  }
  const auto files = cvs::find_case_files(cases);
  std::vector<cvs::CaseValidation> validations(files.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      validations[i] = cvs::validate_case(files[i], cvs::results_path_for(files[i], cases, out));
      const auto& v = validations[i];
      const std::lock_guard<std::mutex> lock(print);
      const std::size_t n = ++done;
      std::printf("[%zu/%zu] %-60s %s %.2f s\n", n, files.size(), files[i].string().c_str(), v.succeeded ? "ok    " : "FAILED",
                  v.wall_seconds);
      if (!v.succeeded) std::printf("        %s\n", v.error.c_str());
      for (const auto& curve : v.curves) {
        // Rated over time even when plotted against another channel.
        const std::string& name = curve.channel;
        if (curve.error.empty())
          std::printf("        %-34s ISO 18571 %.3f %s\n", name.c_str(), curve.score.iso18571.overall,
                      curve.score.iso18571.grade.c_str());
        else
          std::printf("        %-34s not compared: %s\n", name.c_str(), curve.error.c_str());
      }
      for (const auto& scalar : v.scalars)
        if (scalar.error.empty())
          std::printf("        %-34s %.4g against %.4g measured (%+.1f %%)\n", scalar.name.c_str(), scalar.simulated,
                      scalar.measured, 100.0 * scalar.relative_error);
        else
          std::printf("        %-34s not compared: %s\n", scalar.name.c_str(), scalar.error.c_str());
      for (const auto& plot : v.plots)
        if (!plot.error.empty()) std::printf("        %-34s not plotted: %s\n", plot.channel.c_str(), plot.error.c_str());
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < std::min<std::size_t>(workers, files.size()); ++w) pool.emplace_back(worker);
  for (auto& thread : pool) thread.join();
  std::size_t failed = 0;
  for (const auto& v : validations) failed += v.succeeded ? 0 : 1;

  // History: every comparison of this run, appended to the tracked file.
  std::vector<cvs::HistoryRow> history;
  if (record_history) {
    const std::string now = cvs::utc_timestamp_now();
    std::vector<cvs::HistoryRow> rows;
    for (const auto& v : validations) {
      const auto case_rows = cvs::history_rows(v, now);
      rows.insert(rows.end(), case_rows.begin(), case_rows.end());
    }
    cvs::append_history(history_file, rows);
  }
  if (std::filesystem::exists(history_file)) history = cvs::read_history(history_file);

  // The report, with each comparison's trend.
  std::map<std::string, std::vector<cvs::HistoryPoint>> trends;
  for (const auto& row : history)
    trends[cvs::history_key(row.case_name, row.comparison)].push_back({row.code_version, row.created_utc, row.overall});
  const std::filesystem::path report = out / "report";
  // Diagnosis pages under <out>/diagnosis (cvs diagnose writes there by default) are linked.
  cvs::write_html_report(validations, report, trends, out / "diagnosis");
  std::printf("%zu cases: %zu succeeded, %zu failed; report %s\n", validations.size(), validations.size() - failed, failed,
              (report / "index.html").string().c_str());

  int status = failed == 0 ? 0 : 1;
  if (check) {
    for (const auto& drop : cvs::rating_drops(history, threshold)) {
      std::printf("rating fell: %s %s %.3f (%s) -> %.3f (%s)\n", drop.case_name.c_str(), drop.comparison.c_str(),
                  drop.previous, drop.previous_version.c_str(), drop.now, drop.version.c_str());
      status = 3;
    }
  }
  return status;
}

int history_command(const std::vector<std::string>& arguments) {
  std::filesystem::path file = "reports/correlation_history.tsv";
  std::string case_filter, channel_filter;
  for (std::size_t i = 0; i + 1 < arguments.size(); i += 2) {
    if (arguments[i] == "--case") case_filter = arguments[i + 1];
    else if (arguments[i] == "--channel") channel_filter = arguments[i + 1];
    else if (arguments[i] == "--history") file = arguments[i + 1];
    else {
      std::cerr << usage;
      return 2;
    }
  }
  std::printf("%-22s %-26s %-40s %-32s %8s %s\n", "created", "code version", "case", "comparison", "rating", "grade");
  for (const auto& row : cvs::read_history(file)) {
    if (!case_filter.empty() && row.case_name.find(case_filter) == std::string::npos) continue;
    if (!channel_filter.empty() && row.comparison.find(channel_filter) == std::string::npos) continue;
    std::printf("%-22s %-26s %-40s %-32s %8.3f %s\n", row.created_utc.c_str(), row.code_version.c_str(), row.case_name.c_str(),
                row.comparison.c_str(), row.overall, row.grade.c_str());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty()) {
    std::cerr << usage;
    return 2;
  }
  const std::string command = arguments.front();
  arguments.erase(arguments.begin());
  if (command == "run") return run_command(arguments);
  if (command == "history") return history_command(arguments);
  if (command == "synthesize") return synthesize_command(arguments);
  if (command == "diagnose") return cvs::diagnose_command(arguments);
  try {
    if (command == "show") return show_command(arguments);
    if (command == "validate") return validate_command(arguments);
    if (command == "score") return score_command(arguments);
    if (command == "filter") return filter_command(arguments);
    if (command == "injury") return injury_command(arguments);
    if (command == "reference") {
      const std::filesystem::path out = arguments.size() == 2 && arguments[0] == "--out" ? arguments[1] : "measured/verification";
      cvs::write_reference_curves(out);
      std::cout << "wrote " << out.string() << "\n";
      return 0;
    }
  } catch (const std::exception& error) {
    std::cerr << "cvs " << command << ": " << error.what() << "\n";
    return 1;
  }
  if (command == "version") {
    std::cout << cvs::code_version() << "\n";
    return 0;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << usage;
    return 0;
  }
  std::cerr << "cvs: unknown command " << command << "\n" << usage;
  return 2;
}
