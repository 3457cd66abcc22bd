#include "pipeline/measured/measured_csv.hpp"

#include "pipeline/json/case_error.hpp"
#include "pipeline/measured/measured_data_error.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/error_message.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace cvs {
namespace {

namespace fs = std::filesystem;

constexpr double missing_sample = std::numeric_limits<double>::quiet_NaN();

// Each test works in its own fresh directory under the system temporary directory.
class MeasuredCsvTest : public test::ScratchDirectoryTest {};

// The message of the error reading `file` raises (MeasuredDataError for curves).
std::string csv_error(const fs::path& file) {
  return test::error_message<MeasuredDataError>([&] { read_measured_csv(file); }, "MeasuredDataError");
}

TEST_F(MeasuredCsvTest, RoundTrip) {
  MeasuredDataset written;
  written.test_name = "run25";
  written.attributes = {{"source", "synthetic, from a stated truth"}};
  MeasuredChannel head;
  head.name = "head_ax";
  head.unit = "g";
  head.first_time = -0.001;
  head.sampling_interval = 0.0005;
  head.values = {0.0, 1.5, missing_sample, -2.25, 1e-9};
  MeasuredChannel neck = head;
  neck.name = "11NECKUP00H3MOYB";
  neck.unit = "N-m";
  neck.values = {10.0, 20.0, 30.0, 40.0, 50.0};
  written.channels = {head, neck};
  const fs::path file = directory_ / "run25.csv";
  write_measured_csv(written, file);
  EXPECT_EQ(entries(), std::vector<std::string>{"run25.csv"}); // no temporary file left

  const MeasuredDataset read = read_measured_csv(file);
  EXPECT_EQ(read.test_name, "run25");
  ASSERT_EQ(read.channels.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const MeasuredChannel& expected = written.channels[k];
    const MeasuredChannel& actual = read.channels[k];
    SCOPED_TRACE(expected.name);
    EXPECT_EQ(actual.name, expected.name);
    EXPECT_EQ(actual.unit, expected.unit);
    EXPECT_EQ(actual.time, sample_times(expected));
    ASSERT_EQ(actual.values.size(), expected.values.size());
    for (std::size_t i = 0; i < expected.values.size(); ++i) {
      if (std::isnan(expected.values[i])) EXPECT_TRUE(std::isnan(actual.values[i]));
      else EXPECT_EQ(actual.values[i], expected.values[i]);
    }
    EXPECT_DOUBLE_EQ(actual.sampling_interval, 0.0005);
    EXPECT_EQ(actual.first_time, -0.001);
    EXPECT_EQ(actual.filter_class, "unknown");
    EXPECT_EQ(actual.source, file.string() + " column " + std::to_string(k + 2));
  }
  EXPECT_EQ(read.channels[0].iso_code, "");
  EXPECT_EQ(read.channels[1].iso_code, "11NECKUP00H3MOYB");

  std::ifstream stream(file);
  std::string line;
  std::getline(stream, line);
  EXPECT_EQ(line, "# test: run25");
  std::getline(stream, line);
  EXPECT_EQ(line, "# source: synthetic, from a stated truth");
  std::getline(stream, line);
  EXPECT_EQ(line, "time [s],head_ax [g],11NECKUP00H3MOYB [N-m]");
  std::getline(stream, line);
  EXPECT_EQ(line, "-0.001,0,10");
}

TEST_F(MeasuredCsvTest, MillisecondTimeColumnIsConvertedToSeconds) {
  const fs::path file = write_file("ms.csv", "time [ms],a [m/(s*s)],b [deg]\n0,1,5\n0.5,2,6\n1.0,3,7\n");
  const MeasuredDataset dataset = read_measured_csv(file);
  ASSERT_EQ(dataset.channels.size(), 2u);
  const MeasuredChannel& a = dataset.channels[0];
  ASSERT_EQ(a.time.size(), 3u);
  EXPECT_DOUBLE_EQ(a.time[0], 0.0);
  EXPECT_DOUBLE_EQ(a.time[1], 0.0005);
  EXPECT_DOUBLE_EQ(a.time[2], 0.001);
  EXPECT_DOUBLE_EQ(a.sampling_interval, 0.0005);
  EXPECT_EQ(a.unit, "m/s^2"); // the project's name; values are not rescaled
  EXPECT_EQ(a.attributes.at("Unit"), "m/(s*s)");
  EXPECT_EQ(a.values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(dataset.channels[1].unit, "deg");
}

TEST_F(MeasuredCsvTest, CommentAndBlankLinesAreSkipped) {
  const fs::path file = write_file("comments.csv",
                              "# digitised from Figure 4-3\r\n"
                              "  # by hand\r\n"
                              "\r\n"
                              "time [s], x [mm] \r\n"
                              "0, 1\r\n"
                              "# a gap in the figure\r\n"
                              "0.1, NaN\r\n"
                              "\r\n"
                              "0.3, 3\r\n"
                              "# end\r\n");
  const MeasuredDataset dataset = read_measured_csv(file);
  ASSERT_EQ(dataset.channels.size(), 1u);
  const MeasuredChannel& x = dataset.channels[0];
  EXPECT_EQ(x.name, "x");
  EXPECT_EQ(x.time, (std::vector<double>{0.0, 0.1, 0.3}));
  ASSERT_EQ(x.values.size(), 3u);
  EXPECT_TRUE(std::isnan(x.values[1]));
  EXPECT_TRUE(std::isnan(x.sampling_interval)); // not uniform
}

TEST_F(MeasuredCsvTest, UnitlessHeaderIsAnErrorNamingTheColumnAndTheWaysToGiveIt) {
  const fs::path file = write_file("unitless.csv", "# a comment\ntime [s],head_ax\n0,1\n");
  EXPECT_EQ(csv_error(file), file.string() + ":2: column 2 \"head_ax\": no unit: write it \"head_ax [<unit>]\", \"head_ax (<unit>)\" or "
                                             "\"head_ax_<unit>\", or give it (--unit head_ax=<unit>)");
  // Given, it reads.
  const MeasuredDataset given = read_measured_csv(file, {.units = {{"head_ax", "g"}}});
  EXPECT_EQ(given.channels.at(0).unit, "g");
  const fs::path empty_unit = write_file("empty_unit.csv", "time [s],head_ax []\n0,1\n");
  EXPECT_EQ(csv_error(empty_unit), empty_unit.string() + ":1: column 2 \"head_ax []\": missing unit in the brackets");
}

TEST_F(MeasuredCsvTest, UnknownUnitIsAnError) {
  const fs::path file = write_file("unit.csv", "time [s],x [furlong]\n0,1\n");
  const std::string message = csv_error(file);
  EXPECT_EQ(message.rfind(file.string() + ":1: column 2 \"x [furlong]\": unknown unit \"furlong\" (known units: ", 0), 0u)
      << message;
}

TEST_F(MeasuredCsvTest, FirstColumnMustBeTime) {
  const fs::path file = write_file("time.csv", "t [g],x [g]\n0,1\n");
  EXPECT_EQ(csv_error(file), file.string() + ":1: column 1 \"t [g]\": expected the time column first: \"time [s]\", \"time (ms)\", \"time_s\", ...");
}

TEST_F(MeasuredCsvTest, HeadersAsPeopleWriteThemBracketsParenthesesOrUnderscore) {
  for (const char* header : {"time [s],force [N]", "time (s),force (N)", "time_s,force_N", "Time [ms],force_kN", "TIME_ms,force (lb)"}) {
    const fs::path file = write_file("headers.csv", std::string(header) + "\n0,1.5\n2,2.5\n");
    const MeasuredDataset dataset = read_measured_csv(file);
    ASSERT_EQ(dataset.channels.size(), 1u) << header;
    const MeasuredChannel& force = dataset.channels[0];
    EXPECT_EQ(force.name, "force") << header;
    const bool milliseconds = std::string(header).find("ms") != std::string::npos;
    EXPECT_EQ(force.time.at(1), milliseconds ? 0.002 : 2.0) << header;
    EXPECT_EQ(force.values.at(1), 2.5) << header;
  }
  // An underscore before something that is not a unit is part of the name.
  const MeasuredDataset named = read_measured_csv(write_file("named.csv", "time_s,head_ax [g]\n0,1\n"));
  EXPECT_EQ(named.channels.at(0).name, "head_ax");
}

TEST_F(MeasuredCsvTest, ASemicolonSeparatedEuropeanExportTakesItsDecimalComma) {
  const fs::path file = write_file("european.csv", "Time [ms];Kraft [N];Weg (mm)\n0,0;12,5;-0,25\n0,1;13;1,5\n");
  const MeasuredDataset dataset = read_measured_csv(file);
  ASSERT_EQ(dataset.channels.size(), 2u);
  EXPECT_EQ(dataset.channels[0].name, "Kraft");
  EXPECT_EQ(dataset.channels[0].values, (std::vector<double>{12.5, 13.0}));
  EXPECT_EQ(dataset.channels[1].values, (std::vector<double>{-0.25, 1.5}));
  EXPECT_EQ(dataset.channels[0].time, (std::vector<double>{0.0, 0.0001}));
  // A point in a decimal-comma file is refused, not misread.
  const fs::path mixed = write_file("mixed.csv", "time [s];x [g]\n0;1.5\n");
  EXPECT_EQ(csv_error(mixed), mixed.string() + ":2: column 2 \"x [g]\": expected a number, got \"1.5\"");
  // Set by hand: tabs with a decimal point.
  const fs::path tabs = write_file("tabs.csv", "time [s]\tx [g]\n0\t1.5\n");
  EXPECT_EQ(read_measured_csv(tabs).channels.at(0).values.at(0), 1.5);
  EXPECT_EQ(read_measured_csv(mixed, {.decimal = '.'}).channels.at(0).values.at(0), 1.5);
}

TEST_F(MeasuredCsvTest, BadNumberNamesLineAndColumn) {
  const fs::path file = write_file("number.csv", "time [s],x [g],y [N]\n0,1,2\n0.1,1,two\n");
  EXPECT_EQ(csv_error(file), file.string() + ":3: column 3 \"y [N]\": expected a number, got \"two\"");
}

TEST_F(MeasuredCsvTest, WrongCellCountNamesTheRow) {
  const fs::path file = write_file("cells.csv", "time [s],x [g]\n0,1\n0.1,1,2\n");
  EXPECT_EQ(csv_error(file), file.string() + ":3: row: expected 2 cells, got 3");
}

TEST_F(MeasuredCsvTest, TimeMustIncrease) {
  const fs::path file = write_file("order.csv", "time [ms],x [g]\n0,1\n2,1\n2,1\n");
  EXPECT_EQ(csv_error(file), file.string() + ":4: column 1 \"time [ms]\": time must increase (2 follows 2)");
}

TEST_F(MeasuredCsvTest, DuplicateChannelIsAnError) {
  const fs::path file = write_file("duplicate.csv", "time [s],x [g],x [N]\n0,1,2\n");
  EXPECT_EQ(csv_error(file), file.string() + ":1: column 3 \"x [N]\": duplicate channel name");
}

TEST_F(MeasuredCsvTest, WriterRejectsChannelsWithDifferentTimes) {
  MeasuredDataset dataset;
  dataset.test_name = "mixed";
  MeasuredChannel a;
  a.name = "a";
  a.unit = "g";
  a.first_time = 0.0;
  a.sampling_interval = 0.001;
  a.values = {1, 2, 3};
  MeasuredChannel b = a;
  b.name = "b";
  b.sampling_interval = 0.002;
  dataset.channels = {a, b};
  EXPECT_THROW(write_measured_csv(dataset, directory_ / "mixed.csv"), std::invalid_argument);
  dataset.channels = {a};
  dataset.channels[0].name = "a,b";
  EXPECT_THROW(write_measured_csv(dataset, directory_ / "mixed.csv"), std::invalid_argument);
  EXPECT_TRUE(entries().empty());
}

// ---- scalar files -----------------------------------------------------------------------------

// The message of the error reading the scalar file `file` raises.
std::string scalars_error(const fs::path& file) {
  return test::error_message<CaseError>([&] { read_measured_scalars(file); }, "CaseError");
}

TEST(MeasuredReportScalars, EveryFileOfTheReportsNumbersReadsAndTheAirbagSledsAreAsPrinted) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(test::source_directory / "measured/report")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    EXPECT_FALSE(read_measured_scalars(entry.path()).empty()) << entry.path();
  }
  EXPECT_GE(files, 5u);
  // Section 5.2 (seed line 2590): HIC 1109 from the test, 2120 from CVS-IV; 0 to 1.3 psi in 2 ms at about 66 ms.
  const std::vector<MeasuredScalar> sled = read_measured_scalars(test::source_directory / "measured/report/section_5_2_airbag_sled.json");
  ASSERT_EQ(sled.size(), 5u);
  EXPECT_EQ(sled[0].name, "test.head_hic");
  EXPECT_EQ(sled[0].value, 1109);
  EXPECT_EQ(sled[1].value, 2120);
  EXPECT_EQ(sled[2].value, 66);
  EXPECT_EQ(sled[2].unit, "ms");
  EXPECT_EQ(sled[3].value, 1.3);
  EXPECT_EQ(sled[3].unit, "psi");
}

TEST_F(MeasuredCsvTest, ScalarsAreRead) {
  const fs::path file = write_file("scalars.json", R"({
    "source": "CVS report, Table 4-1",
    "notes": "peak values of the pendulum runs",
    "scalars": [
      {"name": "run25.peak_head_acceleration", "value": 61.2, "unit": "g", "uncertainty": 0.5, "source": "Table 4-1, run 25"},
      {"name": "run25.contact_time", "value": 12.5, "unit": "ms"},
      {"name": "run25.peak_moment", "value": -40, "unit": "Nm", "uncertainty": null}
    ]
  })");
  const std::vector<MeasuredScalar> scalars = read_measured_scalars(file);
  ASSERT_EQ(scalars.size(), 3u);
  EXPECT_EQ(scalars[0].name, "run25.peak_head_acceleration");
  EXPECT_EQ(scalars[0].value, 61.2);
  EXPECT_EQ(scalars[0].unit, "g");
  EXPECT_EQ(scalars[0].uncertainty, 0.5);
  EXPECT_EQ(scalars[0].source, "Table 4-1, run 25");
  EXPECT_TRUE(std::isnan(scalars[1].uncertainty));
  EXPECT_EQ(scalars[1].source, "CVS report, Table 4-1"); // the file's source by default
  EXPECT_EQ(scalars[2].unit, "N-m");
  EXPECT_TRUE(std::isnan(scalars[2].uncertainty));
}

TEST_F(MeasuredCsvTest, ScalarErrorsNameTheJsonPointer) {
  const std::string head = R"({"source": "report", "scalars": [{"name": "a", "value": 1, "unit": "g"}, {"name": "b", "value": 2, "unit": "g"}, )";
  const fs::path value = write_file("value.json", head + R"({"name": "c", "value": "12", "unit": "g"}]})");
  EXPECT_EQ(scalars_error(value), value.string() + ": /scalars/2/value: expected a number");
  const fs::path unit = write_file("unit.json", head + R"({"name": "c", "value": 12, "unit": "furlong"}]})");
  EXPECT_EQ(scalars_error(unit).rfind(unit.string() + ": /scalars/2/unit: unknown unit \"furlong\" (known units: ", 0), 0u);
  const fs::path missing = write_file("missing.json", head + R"({"name": "c", "value": 12}]})");
  EXPECT_EQ(scalars_error(missing), missing.string() + ": /scalars/2: missing required field \"unit\"");
  const fs::path negative = write_file("negative.json", head + R"({"name": "c", "value": 12, "unit": "g", "uncertainty": -1}]})");
  EXPECT_EQ(scalars_error(negative), negative.string() + ": /scalars/2/uncertainty: expected a number >= 0 (or null when unknown)");
  const fs::path duplicate = write_file("duplicate.json", head + R"({"name": "a", "value": 12, "unit": "g"}]})");
  EXPECT_EQ(scalars_error(duplicate), duplicate.string() + ": /scalars/2/name: duplicate scalar name \"a\"");
  const fs::path unknown_key = write_file("key.json", head + R"({"name": "c", "value": 12, "unit": "g", "units": "g"}]})");
  EXPECT_EQ(scalars_error(unknown_key).rfind(unknown_key.string() + ": /scalars/2/units: unknown key", 0), 0u);
  const fs::path no_source = write_file("source.json", R"({"scalars": []})");
  EXPECT_EQ(scalars_error(no_source), no_source.string() + ": missing required field \"source\"");
  const fs::path syntax = write_file("syntax.json", R"({"source": "x", "scalars": [)");
  EXPECT_EQ(scalars_error(syntax).rfind(syntax.string() + ": invalid JSON: ", 0), 0u);
}

} // namespace
} // namespace cvs
