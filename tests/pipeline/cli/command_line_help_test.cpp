// The built `cvs` program: every subcommand answers --help and -h with its own usage and exits 0
// (doing nothing else), `cvs --help`, `cvs -h` and `cvs help` print the whole usage, and a bad
// command line exits 2 with the usage on standard error.
#include "tests/test_support/run_cvs.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using cvs::test::run_cvs;
using Outcome = cvs::test::CommandOutcome;

const char* const subcommands[] = {"run",    "validate",  "history",    "show",     "score",  "filter",
                                   "injury", "reference", "synthesize", "diagnose", "export", "version"};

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
