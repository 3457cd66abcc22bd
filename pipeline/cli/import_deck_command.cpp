// `cvs import-deck`: a CVS-IV deck in the report's printed layout made a JSON case; what did not
// come across is listed by line and column, and a deck with its time-zero printout is run to its
// first sample and shown beside it.
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/deck/deck_import.hpp"
#include "pipeline/deck/time_zero_comparison.hpp"
#include "pipeline/files/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace cvs {

namespace {

int import_deck_command(const std::vector<std::string>& arguments) {
  if (arguments.empty()) return usage_error();
  const std::filesystem::path deck_file = arguments[0];
  std::filesystem::path out = std::filesystem::path(deck_file).replace_extension(".json");
  for (std::size_t i = 1; i < arguments.size(); ++i) {
    if (arguments[i] == "--out" && i + 1 < arguments.size()) out = arguments[++i];
    else return usage_error("cvs import-deck: unknown argument " + arguments[i]);
  }
  std::ifstream in(deck_file, std::ios::binary);
  if (!in) {
    std::cerr << "cvs import-deck: cannot read " << deck_file.string() << "\n";
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  ImportedDeck imported;
  try {
    imported = import_printed_deck(text.str(), deck_file.string(), out.stem().string());
  } catch (const DeckError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
  const std::string json = imported.case_json.dump(1) + "\n";
  write_file_atomically(out, json);
  const auto& c = imported.case_json;
  std::printf("wrote %s: %zu segments, %zu joints, %zu planes, %zu functions, %zu contacts\n", out.string().c_str(),
              c.value("segments", nlohmann::ordered_json::array()).size(), c.value("joints", nlohmann::ordered_json::array()).size(),
              c.value("planes", nlohmann::ordered_json::array()).size(), c.value("functions", nlohmann::ordered_json::object()).size(),
              c.value("contacts", nlohmann::ordered_json::array()).size());
  std::printf("%zu lines not imported:\n", imported.notices.size());
  for (const DeckNotice& notice : imported.notices)
    std::printf("  %s:%d:%d: %s\n", deck_file.string().c_str(), notice.line, notice.column, notice.reason.c_str());
  // The case must load; with a printout, its first sample is shown beside it.
  Model model;
  try {
    model = load_case(out).model;
  } catch (const std::exception& error) {
    std::cerr << "error: the imported case does not load: " << error.what() << "\n";
    return 1;
  }
  if (imported.time_zero.empty()) return 0;
  model.solver.end_time = model.solver.output_interval;
  const Results results = simulate(model);
  const auto rows = compare_time_zero(imported.time_zero, results);
  std::printf("time zero, the deck's printout (MAIN3D) beside the imported case's run:\n");
  std::printf("  %-28s %14s %14s %10s\n", "channel", "printed", "cvs-validate", "difference");
  for (const TimeZeroRow& row : rows)
    std::printf("  %-28s %14.6g %14.6g %10.3g\n", row.channel.c_str(), row.printed, row.simulated, row.simulated - row.printed);
  return 0;
}

} // namespace

const Subcommand import_deck_subcommand{"import-deck", R"(  cvs import-deck DECK.txt [--out CASE.json]
                                        a CVS-IV deck in the report's printed layout (Appendices
                                        B and C; cases/decks/) made a JSON case (default: beside
                                        the deck); lists every line not imported with its reason,
                                        and with the deck's time-zero printout runs the case to its
                                        first sample and prints the two side by side
)", import_deck_command};

} // namespace cvs
