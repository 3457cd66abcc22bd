// `cvs run`: one case run and its HDF5 results file written (no comparison).
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/run/run_case.hpp"

#include <filesystem>
#include <iostream>

namespace cvs {

namespace {

int run_command(const std::vector<std::string>& arguments) {
  if (arguments.empty()) return usage_error();
  std::filesystem::path case_file = arguments[0];
  std::filesystem::path out = std::filesystem::path("out") / "results" / case_file.stem();
  out.replace_extension(".h5");
  for (std::size_t i = 1; i < arguments.size(); ++i) {
    if (arguments[i] == "--out" && i + 1 < arguments.size()) out = arguments[++i];
    else return usage_error("cvs run: unknown argument " + arguments[i]);
  }
  const CaseRun run = run_case(case_file, out);
  for (const auto& warning : run.warnings) std::cerr << "warning: " << warning << "\n";
  if (!run.succeeded) {
    std::cerr << "error: " << run.error << "\n";
    return 1;
  }
  std::cout << "wrote " << run.results_file.string() << " (" << run.wall_seconds << " s)\n";
  return 0;
}

} // namespace

const Subcommand run_subcommand{"run", R"(  cvs run CASE.json [--out FILE.h5]     run one case (default output: out/results/<case>.h5)
)", run_command};

} // namespace cvs
