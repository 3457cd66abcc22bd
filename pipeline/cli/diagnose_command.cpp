// `cvs diagnose`: where a case fails against its measured curves and which effect is missing;
// writes <out>/diagnosis.json and <out>/index.html (default out/diagnosis/<case name>).
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/diagnosis/diagnose.hpp"
#include "pipeline/diagnosis/diagnosis_reuse.hpp"
#include "reports/diagnosis_page.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace cvs {

namespace {

// Exit code: 0 done, 2 bad input or a failure.
int diagnose_command(const std::vector<std::string>& arguments) {
  std::string case_file, out;
  bool force = false;
  DiagnosisOptions options;
  try {
    for (std::size_t i = 0; i < arguments.size(); ++i) {
      const std::string& argument = arguments[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= arguments.size()) throw std::invalid_argument(argument + " needs a value");
        return arguments[++i];
      };
      if (argument == "--measured") options.measured = value();
      else if (argument == "--depth") options.depth = std::stoi(value());
      else if (argument == "--out") out = value();
      else if (argument == "-j") options.threads = std::stoi(value());
      else if (argument == "--jacobian") {
        const std::string source = value();
        if (source == "differences") options.jacobian = JacobianSource::run_differences;
        else if (source == "sensitivities") options.jacobian = JacobianSource::integrator_sensitivities;
        else throw std::invalid_argument("--jacobian takes differences or sensitivities, not " + source);
      }
      else if (argument == "--force") force = true;
      else if (argument == "--no-screening") options.screening = false;
      else if (!argument.empty() && argument[0] == '-') throw std::invalid_argument("unknown option " + argument);
      else if (case_file.empty()) case_file = argument;
      else throw std::invalid_argument("one case only");
    }
    if (case_file.empty()) throw std::invalid_argument("usage: cvs diagnose CASE.json [--measured DIR] [--depth N] [--out DIR] [-j N] [--jacobian differences|sensitivities] [--no-screening] [--force]");
    if (options.depth < 1 || options.depth > 3) throw std::invalid_argument("--depth takes 1, 2 or 3");
    if (options.threads < 1) throw std::invalid_argument("-j takes a positive number");
  } catch (const std::exception& error) {
    std::cerr << "cvs diagnose: " << error.what() << "\n";
    return 2;
  }
  try {
    // Under an MPI launcher the candidates' fits spread over its ranks; rank 0 writes and prints.
    std::optional<MpiSession> session;
    if (launched_under_mpi()) session.emplace();
    const bool writes = !session || session->rank() == 0;
    if (session && session->size() > 1) options.ranks = &*session;
    const LoadedCase loaded = load_case(case_file);
    const std::filesystem::path directory = out.empty() ? std::filesystem::path("out") / "diagnosis" / loaded.name : std::filesystem::path(out);
    // The same case, data, options and program: the page already says it all.
    if (!force) {
      if (const auto stored = reusable_diagnosis(directory, diagnosis_input_hash(loaded, options))) {
        const auto text = [&](const char* key) { return stored->value(key, std::string()); };
        if (!writes) return 0;
        std::printf("%s: reused %s (case, measured data, options and program unchanged; --force reruns)\n",
                    loaded.name.c_str(), (directory / "index.html").string().c_str());
        std::printf("verdict: %s: %s\n", text("verdict").c_str(), text("reason").c_str());
        if (!text("numerical_caution").empty()) std::printf("caution: %s\n", text("numerical_caution").c_str());
        if (verdict_offers_fix(text("verdict"))) std::printf("fix: %s\n", stored->value("fix", nlohmann::json::object()).dump().c_str());
        return 0;
      }
    }
    const Diagnosis diagnosis = diagnose(loaded, options);
    if (!writes) return 0;
    write_diagnosis_page(diagnosis, directory);
    std::printf("%s: rating %.3f, noise floor %.3f +- %.3f\n", diagnosis.case_name.c_str(), diagnosis.rating_before,
                diagnosis.noise_floor, diagnosis.noise_floor_tolerance);
    std::printf("jacobians: %s\n", diagnosis.jacobian.c_str());
    for (const auto& search : diagnosis.searches) {
      std::printf("depth %d: %s: %s\n", search.depth, search.verdict.c_str(), search.reason.c_str());
      int shown = 0;
      for (const auto& candidate : search.candidates) {
        if (!candidate.error.empty() || shown++ >= 5) continue;
        std::printf("  %-22s on %-14s %-9s rating %.3f -> %.3f  BIC %.1f%s", candidate.effect.c_str(), candidate.on.c_str(),
                    candidate.correction ? "parameter" : "effect", candidate.rating_before, candidate.rating_after,
                    candidate.information_criterion, candidate.screened ? " (screened)" : "");
        for (const auto& parameter : candidate.parameters)
          if (parameter.fitted)
            std::printf("  %s = %.4g +- %.2g %s", parameter.name.c_str(), parameter.value, parameter.uncertainty, parameter.unit.c_str());
        std::printf("\n");
      }
    }
    std::printf("verdict: %s: %s\n", diagnosis.verdict.c_str(), diagnosis.reason.c_str());
    if (!diagnosis.numerical_caution.empty()) std::printf("caution: %s\n", diagnosis.numerical_caution.c_str());
    // A fix only when it reaches the noise floor; partial claims are printed as leads, not to paste.
    if (!diagnosis.found.empty()) std::printf("fix: %s\n", diagnosis.fix.dump().c_str());
    if (!diagnosis.leads.empty()) std::printf("leads (not a fix): %s\n", diagnosis.leads.dump().c_str());
    const std::string spread = options.ranks ? ", the fits on " + std::to_string(options.ranks->size()) + " MPI ranks" : "";
    std::printf("wrote %s (%.1f s%s)\n", (directory / "index.html").string().c_str(), diagnosis.wall_seconds, spread.c_str());
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "cvs diagnose: " << error.what() << "\n";
    return 2;
  }
}

} // namespace

const Subcommand diagnose_subcommand{"diagnose", R"(  cvs diagnose CASE.json [--measured DIR] [--depth N] [--out DIR] [-j N] [--jacobian differences|sensitivities] [--no-screening] [--force]
                                        where the case fails against its measured curves (the
                                        case's comparisons, or every channel of the ISO-MME folder
                                        DIR), which effect of the library is missing or which
                                        model value is off (each fitted, ranked by its information
                                        criterion), the verdict (explained, parameter,
                                        nothing_missing, unexplained) and the fix (only when it
                                        reaches the noise floor; else leads); writes DIR (default
                                        out/diagnosis/<case>)
                                        /diagnosis.json and index.html, linked from the report of
                                        a later cvs validate --out out; reuses that page when the
                                        case, data, options and program are unchanged (--force
                                        reruns); --jacobian sensitivities takes the
                                        fits' derivatives from CVODES's forward sensitivities
                                        instead of differences of runs; --no-screening fits every
                                        candidate to convergence, also those one iteration shows
                                        far behind the best; under mpirun -np N the candidates'
                                        fits spread over its ranks (the same diagnosis as threads)
)", diagnose_command};

} // namespace cvs
