// Running the built `cvs` program (CVS_BINARY, defined by the build) from the tests' working
// directory, for tests of the command line itself.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace cvs::test {

struct CommandOutcome {
  int exit_code = -1;
  std::string output; // standard output and standard error
};

// Runs `command` through the shell; exit_code -1 when it did not exit normally.
inline CommandOutcome run_shell(const std::string& command) {
  CommandOutcome outcome;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return outcome;
  std::array<char, 4096> buffer;
  for (std::size_t read; (read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) outcome.output.append(buffer.data(), read);
  const int status = ::pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

// Runs `cvs <arguments>`.
inline CommandOutcome run_cvs(const std::string& arguments) {
  return run_shell(std::string("'") + CVS_BINARY + "' " + arguments + " 2>&1");
}

// Runs `mpirun -np <ranks> cvs <arguments>` (Open MPI's, allowed to run as root and to place more
// ranks than cores).
inline CommandOutcome run_cvs_on_ranks(int ranks, const std::string& arguments) {
  return run_shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " + std::to_string(ranks) +
                   " '" + CVS_BINARY + "' " + arguments + " 2>&1");
}

} // namespace cvs::test
