#include "pipeline/cli/subcommand.hpp"

#include <iostream>

namespace cvs {

const std::vector<const Subcommand*>& subcommands() {
  static const std::vector<const Subcommand*> all{
      &run_subcommand,    &validate_subcommand,  &history_subcommand,    &show_subcommand,
      &score_subcommand,  &filter_subcommand,    &injury_subcommand,     &reference_subcommand,
      &synthesize_subcommand, &diagnose_subcommand, &sweep_subcommand, &export_subcommand, &import_deck_subcommand, &version_subcommand};
  return all;
}

const Subcommand* find_subcommand(std::string_view name) {
  for (const Subcommand* subcommand : subcommands())
    if (subcommand->name == name) return subcommand;
  return nullptr;
}

std::string whole_usage() {
  std::string text = "usage:\n";
  for (const Subcommand* subcommand : subcommands()) text += subcommand->usage;
  return text;
}

std::string usage_of(const Subcommand& subcommand) {
  return "usage:\n" + std::string(subcommand.usage);
}

int usage_error(const std::string& message) {
  if (!message.empty()) std::cerr << message << "\n";
  std::cerr << whole_usage();
  return 2;
}

} // namespace cvs
