// The subcommands of `cvs`: each has a name, its lines of the usage text and the function that
// runs it on the arguments after its name, defined in its own <name>_command.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cvs {

struct Subcommand {
  std::string_view name;  // "run", "validate", ...
  std::string_view usage; // its lines of the usage text, each "  cvs <name> ..." and its explanation
  int (*run)(const std::vector<std::string>& arguments); // the exit code
};

extern const Subcommand run_subcommand;
extern const Subcommand validate_subcommand;
extern const Subcommand history_subcommand;
extern const Subcommand show_subcommand;
extern const Subcommand score_subcommand;
extern const Subcommand filter_subcommand;
extern const Subcommand injury_subcommand;
extern const Subcommand reference_subcommand;
extern const Subcommand synthesize_subcommand;
extern const Subcommand export_subcommand;
extern const Subcommand diagnose_subcommand;
extern const Subcommand sweep_subcommand;
extern const Subcommand import_deck_subcommand;
extern const Subcommand version_subcommand;

// Every subcommand, in the order of the usage text.
const std::vector<const Subcommand*>& subcommands();

// The subcommand named `name`; nullptr if there is none.
const Subcommand* find_subcommand(std::string_view name);

// "usage:" and the lines of every subcommand (what `cvs --help` prints).
std::string whole_usage();

// "usage:" and the lines of one subcommand (what `cvs <name> --help` prints).
std::string usage_of(const Subcommand& subcommand);

// Prints `message` (when not empty) and the whole usage to standard error; returns 2, the exit
// code of a bad command line.
int usage_error(const std::string& message = {});

} // namespace cvs
