#include "pipeline/run/case_scalars.hpp"

#include "pipeline/run/results_file.hpp"
#include "pipeline/run/run_case.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;
using Statistic = ScalarRequest::Statistic;

// A known sampled curve: t = 0, 0.1, .., 1.0 s and
//   v = 0, 2, 5, 3, -1, -4, -6, -2, 1, 4, 8 deg,
// with two engine scalars: a contact at 0.45 s and one that never happened (-1).
Results sample_results() {
  Results results;
  for (int i = 0; i <= 10; ++i) results.time.push_back(i / 10.0);
  results.channels.push_back({"spine.flexion", "deg", "flexion", "joint W", {0, 2, 5, 3, -1, -4, -6, -2, 1, 4, 8}});
  results.channels.push_back({"chest.accel.r", "g", "", "", std::vector<double>(11, 1.0)});
  results.scalars.push_back({"honeycomb.time_of_first_contact", 0.45, "s", "time the ellipsoid first reached the plane"});
  results.scalars.push_back({"panel.time_of_first_contact", -1.0, "s", "no contact during the run (-1)"});
  return results;
}

ScalarRequest request(const std::string& name, Statistic statistic, ScalarTime from = {}, ScalarTime to = {}) {
  ScalarRequest r;
  r.name = name;
  r.channel = "spine.flexion";
  r.statistic = statistic;
  r.from = std::move(from);
  r.to = std::move(to);
  return r;
}

ScalarRequest value_at(const std::string& name, ScalarTime at) {
  ScalarRequest r = request(name, Statistic::value_at);
  r.at = std::move(at);
  return r;
}

const Scalar& scalar(const Results& results, const std::string& name) {
  for (const auto& s : results.scalars)
    if (s.name == name) return s;
  throw std::runtime_error("no scalar " + name);
}

TEST(ScalarRequests, StatisticNames) {
  EXPECT_EQ(scalar_statistic_names(), (std::vector<std::string>{"min", "max", "value_at", "time_of_min", "time_of_max",
                                                               "frequency", "peak_ratio", "hic", "hic15", "hic36",
                                                               "severity_index"}));
  for (const auto& name : scalar_statistic_names()) EXPECT_EQ(scalar_statistic_name(scalar_statistic(name)), name);
  EXPECT_THROW(scalar_statistic("mean"), std::invalid_argument);
}

TEST(ScalarRequests, WholeRun) {
  Results results = sample_results();
  compute_scalars({request("max", Statistic::max), request("min", Statistic::min),
                   request("t_max", Statistic::time_of_max), request("t_min", Statistic::time_of_min)},
                  results);
  EXPECT_TRUE(results.messages.empty());
  ASSERT_EQ(results.scalars.size(), 6u); // appended after the engine's, in order
  EXPECT_EQ(results.scalars[2].name, "max");
  EXPECT_EQ(results.scalars[5].name, "t_min");
  EXPECT_EQ(scalar(results, "max").value, 8.0);
  EXPECT_EQ(scalar(results, "max").unit, "deg"); // the channel's unit
  EXPECT_EQ(scalar(results, "min").value, -6.0);
  EXPECT_EQ(scalar(results, "t_max").value, 1.0);
  EXPECT_EQ(scalar(results, "t_max").unit, "s");
  EXPECT_NEAR(scalar(results, "t_min").value, 0.6, 1e-15);
  EXPECT_EQ(scalar(results, "max").description, "maximum of spine.flexion from the start to the end");
  EXPECT_EQ(scalar(results, "t_min").description, "time of the minimum of spine.flexion from the start to the end");
}

TEST(ScalarRequests, WindowsByNumbersInterpolateTheEnds) {
  Results results = sample_results();
  const auto s = ScalarTime::at_seconds;
  compute_scalars({
                      // [0.05, 0.55]: ends 1 and -5 (interpolated), inside 2, 5, 3, -1, -4.
                      request("max", Statistic::max, s(0.05), s(0.55)),
                      request("t_max", Statistic::time_of_max, s(0.05), s(0.55)),
                      request("min", Statistic::min, s(0.05), s(0.55)),   // the end value wins
                      request("t_min", Statistic::time_of_min, s(0.05), s(0.55)),
                      // [0.25, 0.35]: ends 4 and 1, inside 3: both extremes at the ends.
                      request("narrow_max", Statistic::max, s(0.25), s(0.35)),
                      request("narrow_t_max", Statistic::time_of_max, s(0.25), s(0.35)),
                      request("narrow_min", Statistic::min, s(0.25), s(0.35)),
                      request("narrow_t_min", Statistic::time_of_min, s(0.25), s(0.35)),
                      // A one-instant window is the interpolated value there.
                      request("instant", Statistic::max, s(0.65), s(0.65)),
                      // Only `from`, only `to`: the run's other end.
                      request("from_only", Statistic::min, s(0.75)),
                      request("to_only", Statistic::max, {}, s(0.15)),
                      // Window ends beyond the sampled time are clamped to it.
                      request("beyond", Statistic::time_of_max, s(0.95), s(1.2)),
                  },
                  results);
  EXPECT_TRUE(results.messages.empty()) << results.messages.front();
  EXPECT_EQ(scalar(results, "max").value, 5.0);
  EXPECT_NEAR(scalar(results, "t_max").value, 0.2, 1e-15);
  EXPECT_NEAR(scalar(results, "min").value, -5.0, 1e-12);
  EXPECT_NEAR(scalar(results, "t_min").value, 0.55, 1e-15);
  EXPECT_NEAR(scalar(results, "narrow_max").value, 4.0, 1e-12);
  EXPECT_NEAR(scalar(results, "narrow_t_max").value, 0.25, 1e-15);
  EXPECT_NEAR(scalar(results, "narrow_min").value, 1.0, 1e-12);
  EXPECT_NEAR(scalar(results, "narrow_t_min").value, 0.35, 1e-15);
  EXPECT_NEAR(scalar(results, "instant").value, -4.0, 1e-12);
  EXPECT_NEAR(scalar(results, "from_only").value, -0.5, 1e-12); // interpolated at 0.75; then 1, 4, 8
  EXPECT_NEAR(scalar(results, "to_only").value, 3.5, 1e-12);    // interpolated at 0.15
  EXPECT_EQ(scalar(results, "beyond").value, 1.0);
  EXPECT_EQ(scalar(results, "max").description, "maximum of spine.flexion from 0.05 s to 0.55 s");
}

TEST(ScalarRequests, ValueAt) {
  Results results = sample_results();
  const auto s = ScalarTime::at_seconds;
  compute_scalars({value_at("start", s(0.0)), value_at("sample", s(0.2)), value_at("between", s(0.65)),
                   value_at("end", s(1.0)), value_at("at_contact", ScalarTime::of_scalar("honeycomb.time_of_first_contact"))},
                  results);
  EXPECT_TRUE(results.messages.empty());
  EXPECT_EQ(scalar(results, "start").value, 0.0);
  EXPECT_EQ(scalar(results, "sample").value, 5.0);
  EXPECT_NEAR(scalar(results, "between").value, -4.0, 1e-12);
  EXPECT_EQ(scalar(results, "end").value, 8.0);
  EXPECT_NEAR(scalar(results, "at_contact").value, -2.5, 1e-12);
  EXPECT_EQ(scalar(results, "at_contact").unit, "deg");
  EXPECT_EQ(scalar(results, "at_contact").description, "value of spine.flexion at honeycomb.time_of_first_contact");
}

TEST(ScalarRequests, WindowsByScalarNames) {
  Results results = sample_results();
  const auto named = ScalarTime::of_scalar;
  ScalarRequest described = request("after_contact_max", Statistic::max, named("honeycomb.time_of_first_contact"));
  described.description = "largest flexion after the honeycomb contact";
  compute_scalars({
                      // From the contact (0.45 s, value -2.5) to the end: -4, -6, -2, 1, 4, 8.
                      request("after_contact_min", Statistic::min, named("honeycomb.time_of_first_contact")),
                      request("t_after_contact_min", Statistic::time_of_min, named("honeycomb.time_of_first_contact")),
                      described,
                      // Earlier case scalars: the time of that minimum, then windows and values from it.
                      value_at("at_min", named("t_after_contact_min")),
                      request("before_min_max", Statistic::max, {}, named("t_after_contact_min")),
                      request("contact_to_min", Statistic::max, named("honeycomb.time_of_first_contact"),
                              named("t_after_contact_min")),
                  },
                  results);
  EXPECT_TRUE(results.messages.empty());
  EXPECT_EQ(scalar(results, "after_contact_min").value, -6.0);
  EXPECT_NEAR(scalar(results, "t_after_contact_min").value, 0.6, 1e-15);
  EXPECT_EQ(scalar(results, "after_contact_max").value, 8.0);
  EXPECT_EQ(scalar(results, "after_contact_max").description, "largest flexion after the honeycomb contact");
  EXPECT_EQ(scalar(results, "at_min").value, -6.0);
  EXPECT_EQ(scalar(results, "before_min_max").value, 5.0);
  EXPECT_NEAR(scalar(results, "contact_to_min").value, -2.5, 1e-12); // the interpolated start is the largest
  EXPECT_EQ(scalar(results, "contact_to_min").description,
            "maximum of spine.flexion from honeycomb.time_of_first_contact to t_after_contact_min");
}

TEST(ScalarRequests, MissingReferenceIsNaNWithAMessage) {
  Results results = sample_results();
  compute_scalars({request("x", Statistic::max, ScalarTime::of_scalar("hood.time_of_first_contact")),
                   request("next", Statistic::max)},
                  results);
  EXPECT_TRUE(std::isnan(scalar(results, "x").value));
  EXPECT_EQ(scalar(results, "x").unit, "deg");
  ASSERT_EQ(results.messages.size(), 1u);
  EXPECT_EQ(results.messages[0], "case scalar \"x\": \"from\" refers to scalar \"hood.time_of_first_contact\", which "
                                 "the results do not hold; its value is NaN");
  EXPECT_EQ(scalar(results, "next").value, 8.0); // the others still computed
}

TEST(ScalarRequests, NegativeReferenceIsNaNWithAMessage) {
  Results results = sample_results();
  compute_scalars({value_at("y", ScalarTime::of_scalar("panel.time_of_first_contact")),
                   request("z", Statistic::time_of_min, {}, ScalarTime::of_scalar("panel.time_of_first_contact")),
                   // A NaN case scalar used as a time is no time either.
                   value_at("w", ScalarTime::of_scalar("y"))},
                  results);
  EXPECT_TRUE(std::isnan(scalar(results, "y").value));
  EXPECT_TRUE(std::isnan(scalar(results, "z").value));
  EXPECT_EQ(scalar(results, "z").unit, "s");
  EXPECT_TRUE(std::isnan(scalar(results, "w").value));
  ASSERT_EQ(results.messages.size(), 3u);
  EXPECT_EQ(results.messages[0], "case scalar \"y\": \"at\" refers to scalar \"panel.time_of_first_contact\", which is "
                                 "-1 (negative: the event did not happen in the run); its value is NaN");
  EXPECT_EQ(results.messages[1], "case scalar \"z\": \"to\" refers to scalar \"panel.time_of_first_contact\", which is "
                                 "-1 (negative: the event did not happen in the run); its value is NaN");
  EXPECT_EQ(results.messages[2], "case scalar \"w\": \"at\" refers to scalar \"y\", which is nan; its value is NaN");
}

TEST(ScalarRequests, UnknownChannelIsNaNWithAMessage) {
  Results results = sample_results();
  ScalarRequest unknown = request("z", Statistic::max);
  unknown.channel = "spine.extension";
  ScalarRequest timed = request("t", Statistic::time_of_max);
  timed.channel = "spine.extension";
  compute_scalars({unknown, timed}, results);
  EXPECT_TRUE(std::isnan(scalar(results, "z").value));
  EXPECT_EQ(scalar(results, "z").unit, "");
  EXPECT_EQ(scalar(results, "t").unit, "s");
  ASSERT_EQ(results.messages.size(), 2u);
  EXPECT_EQ(results.messages[0], "case scalar \"z\": no channel \"spine.extension\" in the results; its value is NaN");
}

TEST(ScalarRequests, OtherRunTimeProblemsAreNaNWithAMessage) {
  Results results = sample_results();
  const auto s = ScalarTime::at_seconds;
  compute_scalars({
                      // The contact (0.45 s) comes after 0.3 s: the window is reversed.
                      request("reversed", Statistic::max, ScalarTime::of_scalar("honeycomb.time_of_first_contact"), s(0.3)),
                      value_at("late", s(1.5)),
                      request("outside", Statistic::max, s(1.5), s(2.0)),
                      // Named like a scalar the results hold already: left out.
                      request("honeycomb.time_of_first_contact", Statistic::max),
                  },
                  results);
  EXPECT_TRUE(std::isnan(scalar(results, "reversed").value));
  EXPECT_TRUE(std::isnan(scalar(results, "late").value));
  EXPECT_TRUE(std::isnan(scalar(results, "outside").value));
  EXPECT_EQ(scalar(results, "honeycomb.time_of_first_contact").value, 0.45);
  EXPECT_EQ(results.scalars.size(), 5u);
  ASSERT_EQ(results.messages.size(), 4u);
  EXPECT_EQ(results.messages[0],
            "case scalar \"reversed\": the window ends (0.3 s) before it starts (0.45 s); its value is NaN");
  EXPECT_EQ(results.messages[1], "case scalar \"late\": \"at\" 1.5 s is outside the sampled time 0 to 1 s; its value is NaN");
  EXPECT_EQ(results.messages[3], "case scalar \"honeycomb.time_of_first_contact\": the results already hold a scalar of "
                                 "this name; the case scalar is left out");

  // No samples at all.
  Results empty;
  empty.channels.push_back({"spine.flexion", "deg", "", "", {}});
  compute_scalars({request("m", Statistic::max)}, empty);
  EXPECT_TRUE(std::isnan(scalar(empty, "m").value));
  EXPECT_EQ(empty.messages.at(0), "case scalar \"m\": the results hold no samples; its value is NaN");
}

// End to end: a case's scalars go through run_case into the results file. The compound pendulum
// of cases/verification passes the vertical (largest kinetic energy) at 0.737316 s.
TEST(ScalarRequests, RunCaseWritesTheCaseScalars) {
  const fs::path directory = fs::temp_directory_path() / ("cvs_scalar_requests_" + std::to_string(::getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  nlohmann::json text = test::committed_case_copy("verification/compound_pendulum");
  text["solver"]["output_interval"] = 0.001;
  text["scalars"] = nlohmann::json::parse(R"([
    {"name": "t_vertical", "channel": "energy.kinetic", "statistic": "time_of_max"},
    {"name": "pitch_at_vertical", "channel": "pendulum.pitch", "statistic": "value_at", "at": "t_vertical",
     "description": "pitch when the pendulum hangs straight"},
    {"name": "lowest_pitch", "channel": "pendulum.pitch", "statistic": "min", "from": 0, "to": "t_vertical"},
    {"name": "after_contact", "channel": "pendulum.pitch", "statistic": "max", "from": "wall.time_of_first_contact"}
  ])");
  const fs::path case_file = directory / "pendulum.json", results_file = directory / "pendulum.h5";
  std::ofstream(case_file) << text.dump(2);
  const CaseRun run = run_case(case_file, results_file);
  ASSERT_TRUE(run.succeeded) << run.error;
  const Results results = read_results_file(results_file);
  fs::remove_all(directory);
  // The case's four, after the engine's own (its energy balance).
  ASSERT_GE(results.scalars.size(), 4u);
  const std::vector<Scalar> scalars(results.scalars.end() - 4, results.scalars.end());
  EXPECT_EQ(scalars[0].name, "t_vertical");
  EXPECT_NEAR(scalars[0].value, 0.737316, 0.001);
  EXPECT_EQ(scalars[0].unit, "s");
  EXPECT_EQ(scalars[1].name, "pitch_at_vertical");
  EXPECT_NEAR(scalars[1].value, 0.0, 0.1); // deg, within one sample of the vertical
  EXPECT_EQ(scalars[1].unit, "deg");
  EXPECT_EQ(scalars[1].description, "pitch when the pendulum hangs straight");
  EXPECT_NEAR(scalars[2].value, -54.0, 1e-6);
  EXPECT_TRUE(std::isnan(scalars[3].value));
  for (std::size_t k = 0; k + 4 < results.scalars.size(); ++k)
    EXPECT_EQ(results.scalars[k].name.rfind("energy.", 0), 0u) << results.scalars[k].name;
  ASSERT_EQ(results.messages.size(), 1u);
  EXPECT_EQ(results.messages[0], "case scalar \"after_contact\": \"from\" refers to scalar \"wall.time_of_first_contact\", "
                                 "which the results do not hold; its value is NaN");
}

} // namespace
} // namespace cvs

namespace {

// A damped sine exp(-a t) sin(2 pi f t) sampled at 10 kHz: its frequency statistic is f, its
// peak ratio exp(a / (2 f)) (successive extremes are half a period apart).
TEST(ScalarRequestsOscillation, FrequencyAndPeakRatioOfADampedSine) {
  cvs::Results results;
  cvs::Channel channel;
  channel.name = "x";
  channel.unit = "deg";
  const double f = 7.0, a = 3.0;
  for (int k = 0; k <= 10000; ++k) {
    const double t = k * 1e-4;
    results.time.push_back(t);
    channel.values.push_back(std::exp(-a * t) * std::sin(2 * std::numbers::pi * f * t));
  }
  results.channels.push_back(channel);
  cvs::ScalarRequest frequency;
  frequency.name = "f";
  frequency.channel = "x";
  frequency.statistic = cvs::scalar_statistic("frequency");
  cvs::ScalarRequest ratio = frequency;
  ratio.name = "ratio";
  ratio.statistic = cvs::scalar_statistic("peak_ratio");
  cvs::compute_scalars({frequency, ratio}, results);
  EXPECT_EQ(results.scalars.at(0).unit, "Hz");
  EXPECT_NEAR(results.scalars.at(0).value, f, 1e-3);
  EXPECT_NEAR(results.scalars.at(1).value, std::exp(a / (2 * f)), 2e-3);
}

} // namespace

namespace cvs {
namespace {

// A square pulse of 50 g for 20 ms in m/s^2, sampled every 0.1 ms: HIC unlimited and HIC36 are the
// closed form 0.02 * 50^2.5 (the whole pulse), HIC15 0.015 * 50^2.5, the severity index the same
// as the unlimited HIC for a square pulse, trapezoids on the samples giving the ends' half steps.
TEST(CaseScalars, InjuryStatisticsOfASquarePulseMatchTheirClosedFormsAnalytic) {
  Results results;
  std::vector<double> values;
  for (int k = 0; k <= 1000; ++k) {
    results.time.push_back(k * 1e-4);
    values.push_back(k >= 300 && k <= 500 ? 50.0 * 9.80665 : 0.0);
  }
  results.channels.push_back({"head.accel.r", "m/s^2", "r", "", values});
  std::vector<ScalarRequest> requests;
  for (auto [name, statistic] : {std::pair{"hic", Statistic::hic}, std::pair{"hic15", Statistic::hic15},
                                 std::pair{"hic36", Statistic::hic36}, std::pair{"hsi", Statistic::severity_index}}) {
    ScalarRequest r;
    r.name = name;
    r.channel = "head.accel.r";
    r.statistic = statistic;
    requests.push_back(r);
  }
  compute_scalars(requests, results);
  const double level = std::pow(50.0, 2.5);
  EXPECT_NEAR(scalar(results, "hic").value, 0.02 * level, 1e-9 * level);
  EXPECT_NEAR(scalar(results, "hic36").value, 0.02 * level, 1e-9 * level);
  EXPECT_NEAR(scalar(results, "hic15").value, 0.015 * level, 1e-9 * level);
  // Trapezoids: the 200 intervals inside plus half of each ramp interval at the ends.
  EXPECT_NEAR(scalar(results, "hsi").value, 0.0201 * level, 1e-9 * level);
  EXPECT_EQ(scalar(results, "hic").unit, "1");
  // A channel that is not an acceleration gives NaN and says why.
  results.channels.push_back({"head.x", "m", "x", "", values});
  ScalarRequest wrong = requests[0];
  wrong.name = "wrong";
  wrong.channel = "head.x";
  compute_scalars({wrong}, results);
  EXPECT_TRUE(std::isnan(scalar(results, "wrong").value));
  EXPECT_NE(results.messages.back().find("not an acceleration"), std::string::npos);
}

} // namespace
} // namespace cvs
