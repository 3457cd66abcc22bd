// The `cvs` command line: finds the subcommand named by the first argument and runs it on the
// rest (pipeline/cli/<name>_command.cpp); `--help` or `-h` anywhere prints its usage.
#include "pipeline/cli/subcommand.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

bool asks_for_help(const std::vector<std::string>& arguments) {
  return std::any_of(arguments.begin(), arguments.end(),
                     [](const std::string& argument) { return argument == "--help" || argument == "-h"; });
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty()) return cvs::usage_error();
  const std::string command = arguments.front();
  arguments.erase(arguments.begin());
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << cvs::whole_usage();
    return 0;
  }
  const cvs::Subcommand* subcommand = cvs::find_subcommand(command);
  if (!subcommand) return cvs::usage_error("cvs: unknown command " + command);
  if (asks_for_help(arguments)) {
    std::cout << cvs::usage_of(*subcommand);
    return 0;
  }
  try {
    return subcommand->run(arguments);
  } catch (const std::exception& error) {
    std::cerr << "cvs " << command << ": " << error.what() << "\n";
    return 1;
  }
}
