// `cvs sweep`: a parameter study (pipeline/study): every run of its design, the HDF5 table of
// inputs and outputs, and a Saltelli design's Sobol indices.
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/study/study_ranks.hpp"
#include "pipeline/study/study_results_file.hpp"
#include "pipeline/study/sweep.hpp"
#include "reports/study_page.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>

namespace cvs {

namespace {

int sweep_command(const std::vector<std::string>& arguments) {
  try {
    std::filesystem::path study_file, out, page;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (std::size_t k = 0; k < arguments.size(); ++k) {
      const std::string& argument = arguments[k];
      if (argument == "--out" && k + 1 < arguments.size()) out = arguments[++k];
      else if (argument == "--page" && k + 1 < arguments.size()) page = arguments[++k];
      else if (argument == "-j" && k + 1 < arguments.size()) threads = std::max(1, std::stoi(arguments[++k]));
      else if (study_file.empty() && argument.rfind("-", 0) != 0) study_file = argument;
      else throw std::invalid_argument("unexpected argument " + argument);
    }
    if (study_file.empty()) throw std::invalid_argument("usage: cvs sweep STUDY.json [--out FILE.h5] [--page DIR] [-j N]");
    const Study study = load_study(study_file);
    if (out.empty()) out = std::filesystem::path("out") / "studies" / (study.name + ".h5");
    if (page.empty()) page = std::filesystem::path(out).replace_extension("");
    std::filesystem::create_directories(out.has_parent_path() ? out.parent_path() : std::filesystem::path("."));
    // Under an MPI launcher the runs spread over its ranks (rank 0 writes and prints), else over threads.
    std::optional<MpiSession> session;
    if (launched_under_mpi()) session.emplace();
    // The file holds the runs so far while the study runs; a restart resumes from it.
    std::optional<StudyResults> gathered = session ? run_study_on_ranks(study, *session, out) : run_study(study, threads, out);
    if (!gathered) return 0;
    const StudyResults& results = *gathered;
    write_study_results(out, results);
    write_study_page(study, results, page);
    std::printf("%s: %zu runs of %s on %s, %d failed (%.1f s)\n", study.name.c_str(), results.runs.size(),
                study.case_file.string().c_str(),
                session ? (std::to_string(session->size()) + (session->size() == 1 ? " MPI rank" : " MPI ranks")).c_str() : (std::to_string(threads) + " threads").c_str(),
                results.failed_runs, results.wall_seconds);
    if (results.resumed_runs > 0)
      std::printf("resumed %d runs from %s, ran %zu\n", results.resumed_runs, out.string().c_str(),
                  results.runs.size() - static_cast<std::size_t>(results.resumed_runs));
    for (const StudyRun& run : results.runs)
      if (!run.error.empty()) {
        std::printf("first failure: %s\n", run.error.c_str());
        break;
      }
    for (std::size_t o = 0; o < results.indices.size(); ++o) {
      if (!results.indices[o]) {
        std::printf("%s: no Sobol indices: %s\n", results.output_labels[o].c_str(), results.index_errors[o].c_str());
        continue;
      }
      const SobolIndices& indices = *results.indices[o];
      std::printf("%s (variance %.4g, %d rows):\n", results.output_labels[o].c_str(), indices.variance, indices.rows_used);
      for (std::size_t i = 0; i < results.input_names.size(); ++i)
        std::printf("  %-24s first order %6.3f [%6.3f, %6.3f]  total %6.3f [%6.3f, %6.3f]\n", results.input_names[i].c_str(),
                    indices.first_order[i].value, indices.first_order[i].low, indices.first_order[i].high, indices.total[i].value,
                    indices.total[i].low, indices.total[i].high);
    }
    for (std::size_t o = 0; o < results.effects.size(); ++o) {
      if (!results.effects[o]) {
        std::printf("%s: no elementary effects: %s\n", results.output_labels[o].c_str(), results.index_errors[o].c_str());
        continue;
      }
      const ElementaryEffects& effects = *results.effects[o];
      std::printf("%s (Morris elementary effects):\n", results.output_labels[o].c_str());
      for (std::size_t i = 0; i < results.input_names.size(); ++i)
        std::printf("  %-24s mu %10.4g  mu* %10.4g [%10.4g, %10.4g]  sigma %10.4g\n", results.input_names[i].c_str(), effects.mean[i],
                    effects.mean_absolute[i].value, effects.mean_absolute[i].low, effects.mean_absolute[i].high,
                    effects.standard_deviation[i]);
    }
    std::printf("wrote %s and %s\n", out.string().c_str(), (page / "index.html").string().c_str());
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "cvs sweep: " << error.what() << "\n";
    return 2;
  }
}

} // namespace

const Subcommand sweep_subcommand{"sweep", R"(  cvs sweep STUDY.json [--out FILE.h5] [--page DIR] [-j N]   (or: mpirun -np N cvs sweep ...)
                                        a parameter study: the case with its inputs set at every
                                        run of the design (full factorial, Latin hypercube, Sobol
                                        sequence, Saltelli or Morris), its scalars and ratings collected into one HDF5
                                        table (default out/studies/<study>.h5) and a page of scatter
                                        plots (default beside it, out/studies/<study>/), and for a Saltelli
                                        design the first-order and total Sobol indices of each
                                        output with 95 % bootstrap intervals (Morris: each input's
                                        elementary effects mu, mu*, sigma); under mpirun the
                                        runs spread over its ranks (exit 2 on bad input)
)", sweep_command};

} // namespace cvs
