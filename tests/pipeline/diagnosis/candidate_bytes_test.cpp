// A candidate's fit as bytes between MPI ranks (pipeline/diagnosis/candidate_bytes): every field
// back exactly, doubles bit for bit, and bytes cut short or run on refused.
#include "pipeline/diagnosis/candidate_bytes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cvs {
namespace {

CandidateDiagnosis every_field_set() {
  CandidateDiagnosis c;
  c.effect = "bag_fabric_stretch";
  c.on = "bag";
  c.correction = true;
  c.information_criterion = -26896.812345678901;
  c.correlated = {"compliance", "delay"};
  c.parameters = {{"compliance", "in3/psi", 298.993, 1.0 / 3.0, true, false}, {"delay", "s", 0.0, 0.0, false, true}};
  c.rating_before = 0.469;
  c.rating_after = 0.984;
  c.objective_before = 1e300;
  c.objective_after = std::numeric_limits<double>::denorm_min();
  c.f_statistic = -0.0;
  c.claimed = true;
  c.channels = {{"bag.pressure", 0.4, 0.9}};
  c.evidence = {"window 10-20 ms mended", ""};
  c.simulated = {{{0.0, 0.001}, {1.5, std::nan("")}}, {}};
  c.residuals = {{{{0.0}, {2.0}}, {{0.0, 10.0}, {0.1, 0.2}}, "too short"}};
  c.evaluations = 37;
  c.screened = true;
  c.optimistic_objective = 12.5;
  c.error = "no error \xe2\x80\x94 really";
  return c;
}

TEST(CandidateBytes, EveryFieldComesBackExactly) {
  const CandidateDiagnosis sent = every_field_set();
  const std::string bytes = candidate_to_bytes(sent);
  const CandidateDiagnosis got = candidate_from_bytes(bytes);
  EXPECT_EQ(candidate_to_bytes(got), bytes) << "the same bytes again: nothing lost or added";
  EXPECT_EQ(got.effect, sent.effect);
  EXPECT_EQ(got.on, sent.on);
  EXPECT_EQ(got.correction, sent.correction);
  EXPECT_EQ(got.information_criterion, sent.information_criterion);
  EXPECT_EQ(got.correlated, sent.correlated);
  ASSERT_EQ(got.parameters.size(), 2u);
  EXPECT_EQ(got.parameters[0].unit, "in3/psi");
  EXPECT_EQ(got.parameters[0].uncertainty, 1.0 / 3.0);
  EXPECT_TRUE(got.parameters[1].at_bound);
  EXPECT_FALSE(got.parameters[1].fitted);
  EXPECT_EQ(got.objective_before, 1e300);
  EXPECT_EQ(got.objective_after, std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::signbit(got.f_statistic));
  ASSERT_EQ(got.channels.size(), 1u);
  EXPECT_EQ(got.channels[0].rating_after, 0.9);
  EXPECT_EQ(got.evidence, sent.evidence);
  ASSERT_EQ(got.simulated.size(), 2u);
  EXPECT_EQ(got.simulated[0].time, sent.simulated[0].time);
  EXPECT_TRUE(std::isnan(got.simulated[0].values[1]));
  EXPECT_TRUE(got.simulated[1].time.empty());
  ASSERT_EQ(got.residuals.size(), 1u);
  EXPECT_EQ(got.residuals[0].spectrum.amplitude, sent.residuals[0].spectrum.amplitude);
  EXPECT_EQ(got.residuals[0].spectrum_error, "too short");
  EXPECT_EQ(got.evaluations, 37);
  EXPECT_TRUE(got.screened);
  EXPECT_EQ(got.optimistic_objective, 12.5);
  EXPECT_EQ(got.error, sent.error);
}

TEST(CandidateBytes, BytesCutShortOrRunningOnAreRefused) {
  const std::string bytes = candidate_to_bytes(every_field_set());
  for (const std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(candidate_from_bytes(bytes.substr(0, cut)), std::runtime_error) << "cut at " << cut;
  EXPECT_THROW(candidate_from_bytes(bytes + "x"), std::runtime_error);
  // A length that claims more than is left.
  std::string long_name = bytes;
  long_name[0] = '\xff';
  EXPECT_THROW(candidate_from_bytes(long_name), std::runtime_error);
}

} // namespace
} // namespace cvs
