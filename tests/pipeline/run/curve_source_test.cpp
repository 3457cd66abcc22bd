// A command's curve from anywhere (pipeline/run/curve_source): a CSV, an ISO-MME folder or an HDF5
// results file, one channel picked by its ISO code, name or number; and the commands on them: a
// half-sine written as a lab's ISO-MME folder and as a run's results file scores 1 against itself
// across the formats, and its HIC is the same from each.
#include "pipeline/run/curve_source.hpp"

#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/run/results_file.hpp"
#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cvs {
namespace {

// A 60 g, 10 ms half-sine head pulse sampled at 10 kHz over 30 ms, and a flat chest channel.
std::vector<double> pulse_times() {
  std::vector<double> time;
  for (int i = 0; i <= 300; ++i) time.push_back(i * 1e-4);
  return time;
}
std::vector<double> pulse_values() {
  std::vector<double> values;
  for (double t : pulse_times()) values.push_back(t >= 0.005 && t <= 0.015 ? 60.0 * std::sin(std::numbers::pi * (t - 0.005) / 0.01) : 0.0);
  return values;
}

class CurveSourceFiles : public test::ScratchDirectoryTest {
 protected:
  void SetUp() override {
    test::ScratchDirectoryTest::SetUp();
    MeasuredDataset lab;
    lab.test_name = "LAB01";
    for (const auto& [code, name] : {std::pair{"11HEAD0000H3ACRA", "Head acceleration resultant"}, {"11CHST0000H3ACRA", "Chest acceleration resultant"}}) {
      MeasuredChannel channel;
      channel.iso_code = code;
      channel.name = name;
      channel.unit = "g";
      channel.sampling_interval = 1e-4;
      channel.first_time = 0.0;
      channel.values = std::string(code).find("HEAD") != std::string::npos ? pulse_values() : std::vector<double>(301, 1.0);
      channel.filter_class = "CFC1000";
      lab.channels.push_back(channel);
    }
    write_iso_mme(lab, directory_ / "LAB01");
    Results run;
    run.case_name = "pulse";
    run.time = pulse_times();
    run.channels.push_back({"head.accel.r", "g", "head resultant", "segment HEAD", pulse_values()});
    run.channels.push_back({"chest.accel.r", "g", "chest resultant", "segment UT", std::vector<double>(301, 1.0)});
    write_results_file(run, {}, directory_ / "run.h5");
  }
  std::string at(const std::string& relative) const { return (directory_ / relative).string(); }
};

TEST_F(CurveSourceFiles, AChannelIsPickedByItsCodeItsNameOrItsNumberInEveryFormat) {
  for (const std::string& selector : {"11HEAD0000H3ACRA", "11head0000h3acra", "Head acceleration resultant", "1"}) {
    const MeasuredDataset picked = read_curve_source(at("LAB01") + ":" + selector);
    ASSERT_EQ(picked.channels.size(), 1u) << selector;
    EXPECT_EQ(picked.channels[0].iso_code, "11HEAD0000H3ACRA") << selector;
    EXPECT_EQ(picked.channels[0].values, pulse_values()) << selector;
  }
  EXPECT_EQ(read_curve_source(at("LAB01") + ":2").channels.at(0).iso_code, "11CHST0000H3ACRA");
  const MeasuredDataset results = read_curve_source(at("run.h5") + ":head.accel.r");
  ASSERT_EQ(results.channels.size(), 1u);
  EXPECT_EQ(results.channels[0].values, pulse_values());
  EXPECT_EQ(results.channels[0].time, pulse_times());
  EXPECT_NEAR(results.channels[0].sampling_interval, 1e-4, 1e-15);
  EXPECT_EQ(read_curve_source(at("run.h5") + ":2").channels.at(0).name, "chest.accel.r");
  EXPECT_EQ(read_curve_source(at("run.h5")).channels.size(), 2u) << "no selector: every channel";
  write_measured_csv(read_curve_source(at("run.h5")), directory_ / "run.csv");
  EXPECT_EQ(read_curve_source(at("run.csv") + ":chest.accel.r").channels.at(0).values, std::vector<double>(301, 1.0));
}

TEST_F(CurveSourceFiles, ASelectorThatMatchesNothingListsTheChannelsAndAMissingPathIsNamed) {
  try {
    read_curve_source(at("LAB01") + ":11FEMRLE00H3FOZB");
    ADD_FAILURE() << "found a channel the folder lacks";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no channel \"11FEMRLE00H3FOZB\" (its channels: 1 11HEAD0000H3ACRA (Head acceleration resultant), 2 11CHST0000H3ACRA"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(read_curve_source(at("nowhere.csv")), std::runtime_error);
  EXPECT_THROW(read_curve_source(at("run.h5") + ":"), std::runtime_error);
  EXPECT_THROW(read_curve_source(at("run.h5") + ":3"), std::runtime_error);
}

TEST_F(CurveSourceFiles, ScoreFilterAndInjuryTakeIsoMmeAndResultsFiles) {
  const test::CommandOutcome score = test::run_cvs("score '" + at("LAB01") + ":11HEAD0000H3ACRA' '" + at("run.h5") + ":head.accel.r' --json");
  ASSERT_EQ(score.exit_code, 0) << score.output;
  EXPECT_EQ(nlohmann::json::parse(score.output)["iso18571"]["overall"].get<double>(), 1.0) << "the same curve in two formats";
  const test::CommandOutcome lab = test::run_cvs("injury '" + at("LAB01") + ":1' --json");
  const test::CommandOutcome run = test::run_cvs("injury '" + at("run.h5") + ":head.accel.r' --json");
  ASSERT_EQ(lab.exit_code, 0) << lab.output;
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const double hic = nlohmann::json::parse(lab.output)["hic36"]["value"].get<double>();
  EXPECT_EQ(hic, nlohmann::json::parse(run.output)["hic36"]["value"].get<double>());
  EXPECT_GT(hic, 100.0);
  const test::CommandOutcome several = test::run_cvs("injury '" + at("LAB01") + "'");
  EXPECT_NE(several.exit_code, 0);
  EXPECT_NE(several.output.find("2 channels: name one"), std::string::npos) << several.output;
  const test::CommandOutcome filter = test::run_cvs("filter --cfc 60 '" + at("run.h5") + ":head.accel.r' '" + at("filtered.csv") + "'");
  ASSERT_EQ(filter.exit_code, 0) << filter.output;
  const MeasuredDataset filtered = read_measured_csv(directory_ / "filtered.csv");
  ASSERT_EQ(filtered.channels.size(), 1u);
  EXPECT_LT(filtered.channels[0].values[100], 60.0) << "CFC 60 rounds the 10 ms peak down";
  EXPECT_GT(filtered.channels[0].values[100], 40.0);
}

} // namespace
} // namespace cvs
