// The case scalars as the loader reads them.
#include "tests/pipeline/case/case_loader_test_support.hpp"

namespace cvs::case_test {
namespace {

// ---- Case scalars -----------------------------------------------------------------------------

TEST_F(CaseLoaderTest, ReadsScalars) {
  json text = json::parse(honeycomb_case);
  text["units"]["time"] = "ms";
  text["solver"] = json::parse(R"({"end_time": 200})");
  text["outputs"] = json::parse(R"([{"name": "pendulum", "kind": "segment_orientation", "segment": "PEND"}])");
  text["scalars"] = json::parse(R"([
    {"name": "peak_pitch", "channel": "pendulum.pitch", "statistic": "max", "description": "largest pitch",
     "notes": "whole run"},
    {"name": "early_min", "channel": "pendulum.pitch", "statistic": "min", "from": 10, "to": 50.5},
    {"name": "t_low", "channel": "pendulum.pitch", "statistic": "time_of_min",
     "from": "honeycomb.time_of_first_contact", "to": 200},
    {"name": "pitch_at_low", "channel": "pendulum.pitch", "statistic": "value_at", "at": "t_low"},
    {"name": "t_high", "channel": "pendulum.pitch", "statistic": "time_of_max", "to": "t_low"}
  ])");
  const LoadedCase loaded = load_case(write("case.json", text));
  using Statistic = ScalarRequest::Statistic;
  using Kind = ScalarTime::Kind;
  ASSERT_EQ(loaded.scalars.size(), 5u);
  const ScalarRequest& peak = loaded.scalars[0];
  EXPECT_EQ(peak.name, "peak_pitch");
  EXPECT_EQ(peak.channel, "pendulum.pitch");
  EXPECT_EQ(peak.statistic, Statistic::max);
  EXPECT_EQ(peak.description, "largest pitch");
  EXPECT_EQ(peak.from.kind, Kind::none); // the start of the run
  EXPECT_EQ(peak.to.kind, Kind::none);   // the end of the run
  const ScalarRequest& early = loaded.scalars[1];
  EXPECT_EQ(early.statistic, Statistic::min);
  EXPECT_EQ(early.from.kind, Kind::seconds);
  EXPECT_NEAR(early.from.seconds, 0.010, 1e-15); // case time units: ms
  EXPECT_NEAR(early.to.seconds, 0.0505, 1e-15);
  EXPECT_EQ(early.description, "");
  const ScalarRequest& low = loaded.scalars[2];
  EXPECT_EQ(low.statistic, Statistic::time_of_min);
  EXPECT_EQ(low.from.kind, Kind::scalar);
  EXPECT_EQ(low.from.scalar, "honeycomb.time_of_first_contact");
  EXPECT_NEAR(low.to.seconds, 0.2, 1e-15);
  const ScalarRequest& at_low = loaded.scalars[3];
  EXPECT_EQ(at_low.statistic, Statistic::value_at);
  EXPECT_EQ(at_low.at.kind, Kind::scalar);
  EXPECT_EQ(at_low.at.scalar, "t_low");
  EXPECT_EQ(loaded.scalars[4].statistic, Statistic::time_of_max);
  EXPECT_EQ(loaded.scalars[4].to.scalar, "t_low");
  EXPECT_EQ(loaded.scalars[4].from.kind, Kind::none);

  // No "scalars": none.
  text.erase("scalars");
  EXPECT_TRUE(load_case(write("case.json", text)).scalars.empty());
}

TEST_F(CaseLoaderTest, ScalarErrors) {
  auto error_with_scalars = [this](const char* scalars) {
    json text = json::parse(honeycomb_case);
    text["solver"] = json::parse(R"({"end_time": 0.2})");
    text["scalars"] = json::parse(scalars);
    return error_of(write("case.json", text));
  };
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "mean"}])"),
            file_prefix() + "/scalars/0/statistic: unknown value \"mean\"; expected one of: min, max, value_at, "
                            "time_of_min, time_of_max, frequency, peak_ratio, hic, hic15, hic36, severity_index");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c"}])"),
            file_prefix() + "/scalars/0: missing required field \"statistic\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max"},
                                   {"name": "v", "channel": "c", "statistic": "value_at"}])"),
            file_prefix() + "/scalars/1: missing required field \"at\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "at": 0.1}])"),
            file_prefix() + "/scalars/0/at: \"at\" is only for statistic value_at (a window is \"from\" and \"to\")");
  EXPECT_EQ(error_with_scalars(R"([{"name": "v", "channel": "c", "statistic": "value_at", "at": 0.1, "to": 0.2}])"),
            file_prefix() + "/scalars/0/to: \"to\" sets a window; statistic value_at takes only \"at\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max"},
                                   {"name": "s", "channel": "d", "statistic": "min"}])"),
            file_prefix() + "/scalars/1/name: duplicate scalar name");
  EXPECT_EQ(error_with_scalars(R"([{"name": "honeycomb.time_of_first_contact", "channel": "c", "statistic": "max"}])"),
            file_prefix() + "/scalars/0/name: scalar name \"honeycomb.time_of_first_contact\" is taken by the "
                            "first-contact time of contact \"honeycomb\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "a/b", "channel": "c", "statistic": "max"}])"),
            file_prefix() + "/scalars/0/name: expected a non-empty name without '/'");
  EXPECT_EQ(error_with_scalars(R"([{"channel": "c", "statistic": "max"}])"),
            file_prefix() + "/scalars/0: missing required field \"name\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "statistic": "max"}])"),
            file_prefix() + "/scalars/0: missing required field \"channel\"");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "window": [0, 1]}])"),
            file_prefix() + "/scalars/0/window: unknown key; allowed here: name, channel, statistic, from, to, at, "
                            "description, notes");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": 0.15, "to": 0.1}])"),
            file_prefix() + "/scalars/0/to: the window ends before it starts (\"from\" is later)");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "to": 0.3}])"),
            file_prefix() + "/scalars/0/to: expected a time within the run (0 to the solver's end_time)");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": -0.1}])"),
            file_prefix() + "/scalars/0/from: expected a time within the run (0 to the solver's end_time)");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": true}])"),
            file_prefix() + "/scalars/0/from: expected a time (a number) or the name of a scalar");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": "s"}])"),
            file_prefix() + "/scalars/0/from: a scalar cannot refer to itself");
  EXPECT_EQ(error_with_scalars(R"([{"name": "s", "channel": "c", "statistic": "max", "from": "t"},
                                   {"name": "t", "channel": "c", "statistic": "time_of_max"}])"),
            file_prefix() + "/scalars/0/from: scalar \"t\" comes later in \"scalars\" (/scalars/1); scalars are "
                            "computed in order");
  EXPECT_EQ(error_with_scalars(R"({"name": "s"})"), file_prefix() + "/scalars: expected an array");

  // Only the case itself may ask for scalars.
  write("model.json", json::parse(R"({"name": "m", "units": {"length": "in", "force": "lb", "time": "s", "angle": "deg"},
                                       "scalars": []})"));
  json text = json::parse(pendulum_case);
  text["include"] = json::array({"model.json"});
  EXPECT_EQ(error_of(write("case.json", text)),
            (directory_ / "model.json").string() + ": /scalars: only the top-level case may set this (this file is included)");
}

} // namespace
} // namespace cvs::case_test
