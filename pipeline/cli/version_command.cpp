// `cvs version`: the code version (`git describe` of the source tree it was built from).
#include "pipeline/cli/subcommand.hpp"
#include "pipeline/version.hpp"

#include <iostream>

namespace cvs {

namespace {

int version_command(const std::vector<std::string>&) {
  std::cout << code_version() << "\n";
  return 0;
}

} // namespace

const Subcommand version_subcommand{"version", R"(  cvs version                           print the code version
)", version_command};

} // namespace cvs
