// The built `cvs` program: every subcommand answers --help and -h with its own usage and exits 0
// (doing nothing else), `cvs --help`, `cvs -h` and `cvs help` print the whole usage, and a bad
// command line exits 2 with the usage on standard error.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output; // standard output and standard error
};

// Runs `cvs <arguments>` from the working directory of the tests.
Outcome run_cvs(const std::string& arguments) {
  const std::string command = std::string("'") + CVS_BINARY + "' " + arguments + " 2>&1";
  Outcome outcome;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return outcome;
  std::array<char, 4096> buffer;
  for (std::size_t read; (read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) outcome.output.append(buffer.data(), read);
  const int status = ::pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

const char* const subcommands[] = {"run",    "validate",  "history",    "show",     "score",  "filter",
                                   "injury", "reference", "synthesize", "diagnose", "version"};

TEST(CommandLineHelp, EverySubcommandAnswersHelpWithItsOwnUsage) {
  for (const std::string subcommand : subcommands)
    for (const std::string flag : {"--help", "-h"}) {
      const Outcome outcome = run_cvs(subcommand + " " + flag);
      EXPECT_EQ(outcome.exit_code, 0) << "cvs " << subcommand << " " << flag << ":\n" << outcome.output;
      EXPECT_EQ(outcome.output.rfind("usage:\n", 0), 0u) << outcome.output;
      EXPECT_NE(outcome.output.find("cvs " + subcommand), std::string::npos) << outcome.output;
      // Its own usage only.
      const std::string other = subcommand == "run" ? "cvs validate" : "cvs run ";
      EXPECT_EQ(outcome.output.find(other), std::string::npos) << "cvs " << subcommand << " " << flag << ":\n" << outcome.output;
    }
}

TEST(CommandLineHelp, HelpAfterOtherArgumentsStillPrintsTheUsage) {
  const Outcome outcome = run_cvs("run no_such_case.json --help");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("cvs run CASE.json"), std::string::npos) << outcome.output;
}

TEST(CommandLineHelp, TheWholeUsageNamesEverySubcommand) {
  for (const std::string request : {"--help", "-h", "help"}) {
    const Outcome outcome = run_cvs(request);
    EXPECT_EQ(outcome.exit_code, 0) << "cvs " << request << ":\n" << outcome.output;
    for (const std::string subcommand : subcommands)
      EXPECT_NE(outcome.output.find("\n  cvs " + subcommand + " "), std::string::npos) << subcommand;
  }
}

TEST(CommandLineHelp, ABadCommandLineExitsTwoWithTheUsage) {
  for (const std::string arguments : {"", "frobnicate", "validate --no-such-option", "run case.json --no-such-option",
                                      "history --no-such-option value"}) {
    const Outcome outcome = run_cvs(arguments);
    EXPECT_EQ(outcome.exit_code, 2) << "cvs " << arguments << ":\n" << outcome.output;
    EXPECT_NE(outcome.output.find("usage:\n  cvs run "), std::string::npos) << outcome.output;
  }
}

} // namespace
