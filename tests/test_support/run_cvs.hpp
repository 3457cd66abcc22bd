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

// Runs `cvs <arguments>` through the shell; exit_code -1 when it did not exit normally.
inline CommandOutcome run_cvs(const std::string& arguments) {
  const std::string command = std::string("'") + CVS_BINARY + "' " + arguments + " 2>&1";
  CommandOutcome outcome;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return outcome;
  std::array<char, 4096> buffer;
  for (std::size_t read; (read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) outcome.output.append(buffer.data(), read);
  const int status = ::pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

} // namespace cvs::test
