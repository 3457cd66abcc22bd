// A run leaving for a lab's tools (pipeline/run/results_export, `cvs export`): the head/neck
// pendulum's results exported as an ISO-MME 1.6 folder and a CSV read back identical, every value
// and time bit for bit, its head channels carrying the committed ISO/TS 13499 codes; a mapping
// with a bad code is named with its file and JSON pointer.
#include "pipeline/run/results_export.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/measured/iso_mme.hpp"
#include "pipeline/measured/measured_csv.hpp"
#include "pipeline/run/results_file.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/run_cvs.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace cvs {
namespace {

class ResultsExport : public test::ScratchDirectoryTest {};

TEST_F(ResultsExport, ARunExportedAsIsoMmeAndCsvReadsBackIdenticalWithItsCodes) {
  const Results results = simulate(load_case(test::committed_case_file("head_neck_pendulum/head_0deg_test8")).model);
  write_results_file(results, {}, directory_ / "run.h5");
  const std::string codes = (test::source_directory / "cases/models/iso_13499_channel_codes.json").string();
  const test::CommandOutcome exported = test::run_cvs("export '" + (directory_ / "run.h5").string() + "' --iso-mme '" +
                                                      (directory_ / "lab").string() + "' --csv '" + (directory_ / "run.csv").string() +
                                                      "' --codes '" + codes + "'");
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_NE(exported.output.find("with ISO 13499 codes"), std::string::npos) << exported.output;
  for (const MeasuredDataset& back : {read_iso_mme(directory_ / "lab"), read_measured_csv(directory_ / "run.csv")}) {
    ASSERT_EQ(back.channels.size(), results.channels.size());
    for (std::size_t c = 0; c < results.channels.size(); ++c) {
      const MeasuredChannel& channel = back.channels[c];
      EXPECT_EQ(channel.name, results.channels[c].name);
      EXPECT_EQ(channel.unit, results.channels[c].unit) << channel.name;
      EXPECT_EQ(channel.values, results.channels[c].values) << channel.name << ": bit for bit";
      ASSERT_EQ(sample_times(channel).size(), results.time.size()) << channel.name;
      for (std::size_t i = 0; i < results.time.size(); ++i)
        ASSERT_NEAR(sample_times(channel)[i], results.time[i], 1e-12) << channel.name << " sample " << i;
    }
  }
  const MeasuredDataset lab = read_iso_mme(directory_ / "lab");
  const auto head = std::find_if(lab.channels.begin(), lab.channels.end(), [](const MeasuredChannel& c) { return c.name == "head.accel.x"; });
  ASSERT_NE(head, lab.channels.end());
  EXPECT_EQ(head->iso_code, "11HEAD0000H2ACX0");
  EXPECT_EQ(head->filter_class, "none");
  const auto pendulum = std::find_if(lab.channels.begin(), lab.channels.end(), [](const MeasuredChannel& c) { return c.name == "pendulum.pitch"; });
  ASSERT_NE(pendulum, lab.channels.end());
  EXPECT_EQ(pendulum->iso_code, "") << "a channel the mapping does not name keeps its name only";
  // A lab's tool finds the head channel by code: as cvs score does.
  const test::CommandOutcome score = test::run_cvs("score '" + (directory_ / "lab").string() + ":11HEAD0000H2ACX0' '" +
                                                   (directory_ / "run.h5").string() + ":head.accel.x' --json");
  ASSERT_EQ(score.exit_code, 0) << score.output;
  // The folder's implicit times against the run's own: the same to rounding.
  EXPECT_GT(nlohmann::json::parse(score.output)["iso18571"]["overall"].get<double>(), 0.99999);
}

TEST_F(ResultsExport, AMappingWithABadCodeIsNamedWithItsFileAndPointer) {
  const auto file = directory_ / "codes.json";
  std::ofstream(file) << R"({"codes": {"head.accel.x": "11HEAD0000H2ACX0", "head.accel.z": "11head0000h2acz0"}})";
  try {
    read_channel_codes(file);
    ADD_FAILURE() << "read a lower-case code";
  } catch (const CaseError& error) {
    EXPECT_EQ(std::string(error.what()), file.string() + ": /codes/head.accel.z: expected a 16-character code of upper-case letters and digits");
  }
  EXPECT_EQ(read_channel_codes(test::source_directory / "cases/models/iso_13499_channel_codes.json").at("chest.accel.r"), "11CHST0000H2ACR0");
}

} // namespace
} // namespace cvs
