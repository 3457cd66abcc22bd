// Determinism (issue "Reliability"): every committed case gives bit-identical channels, scalars,
// messages and kinematics frames whether the suite runs its cases on one thread or on two (each
// case's run is independent of what else runs beside it). Values are compared as bytes, so a NaN
// equals a NaN and -0 differs from +0.
#include "pipeline/run/results_file.hpp"
#include "pipeline/validation/validate_suite.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;

bool same_bytes(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_bytes(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

void expect_identical(const Results& one, const Results& two, const std::string& name) {
  SCOPED_TRACE(name);
  EXPECT_TRUE(same_bytes(one.time, two.time));
  ASSERT_EQ(one.channels.size(), two.channels.size());
  for (std::size_t c = 0; c < one.channels.size(); ++c) {
    EXPECT_EQ(one.channels[c].name, two.channels[c].name);
    EXPECT_TRUE(same_bytes(one.channels[c].values, two.channels[c].values)) << one.channels[c].name;
  }
  ASSERT_EQ(one.scalars.size(), two.scalars.size());
  for (std::size_t s = 0; s < one.scalars.size(); ++s) {
    EXPECT_EQ(one.scalars[s].name, two.scalars[s].name);
    EXPECT_TRUE(same_bytes(one.scalars[s].value, two.scalars[s].value)) << one.scalars[s].name;
  }
  EXPECT_EQ(one.messages, two.messages);
  EXPECT_EQ(one.solver.steps, two.solver.steps);
  EXPECT_EQ(one.solver.rhs_evaluations, two.solver.rhs_evaluations);
}

class Determinism : public test::ScratchDirectoryTest {};

TEST_F(Determinism, EveryCommittedCaseGivesTheSameBytesOnOneThreadAndOnTwo) {
  std::vector<SuiteValidation> suites;
  for (const unsigned workers : {1u, 2u}) {
    SuiteOptions options;
    options.cases = test::source_directory / "cases";
    options.out = directory_ / ("out_" + std::to_string(workers));
    options.record_history = false;
    options.history_file = directory_ / "no_history.tsv";
    options.workers = workers;
    suites.push_back(validate_suite(options));
  }
  ASSERT_EQ(suites[0].cases.size(), suites[1].cases.size());
  ASSERT_GT(suites[0].cases.size(), 40u);
  for (std::size_t k = 0; k < suites[0].cases.size(); ++k) {
    const CaseValidation& one = suites[0].cases[k];
    const CaseValidation& two = suites[1].cases[k];
    ASSERT_EQ(one.case_name, two.case_name);
    ASSERT_TRUE(one.succeeded && two.succeeded) << one.case_name;
    expect_identical(read_results_file(one.results_file), read_results_file(two.results_file), one.case_name);
  }
}

} // namespace
} // namespace cvs
