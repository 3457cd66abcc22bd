#include "pipeline/measured/iso_mme.hpp"

#include "pipeline/measured/measured_data_error.hpp"
#include "pipeline/measured/measured_text.hpp"
#include "tests/test_support/error_message.hpp"
#include "tests/test_support/same_values.hpp"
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

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// "Key<padded to 28>:value\n", as ISO-MME files are written.
std::string field(const std::string& key, const std::string& value) {
  std::string line = key;
  if (line.size() < 28) line.append(28 - line.size(), ' ');
  return line + ":" + value + "\n";
}

using test::expect_same_values;

// Each test works in its own fresh directory under the system temporary directory.
class IsoMmeTest : public test::ScratchDirectoryTest {
 protected:
  // A test folder "<directory>/<folder>" with test name "t": the .mme, the .chn and the channel files.
  fs::path write_folder(const std::string& folder, const std::string& chn, const std::vector<std::string>& channels,
                        const std::string& mme = field("Data format edition number", "1.6")) {
    write_file(folder + "/t.mme", mme);
    write_file(folder + "/Channel/t.chn", chn);
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const std::string number = std::string(i + 1 < 10 ? "00" : "0") + std::to_string(i + 1);
      write_file(folder + "/Channel/t." + number, channels[i]);
    }
    return directory_ / folder;
  }

  // A .chn listing `names` ("<code> / <name>").
  static std::string chn_of(const std::vector<std::string>& names) {
    std::string text = field("Instrumentation standard", "SAE J211") + field("Number of channels", std::to_string(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i)
      text += field("Name of channel 00" + std::to_string(i + 1), names[i]);
    return text;
  }
};

MeasuredDataset three_channel_dataset() {
  MeasuredDataset dataset;
  dataset.test_name = "AK3T02SI";
  dataset.attributes = {{"Laboratory name", "Test lab"},
                        {"Title", "Sled test, 50 km/h"},
                        {"Comments", "first comment\nsecond comment"},
                        {"Instrumentation standard", "SAE J211, issued 1995"}};
  MeasuredChannel head;
  head.name = "Head acceleration X";
  head.iso_code = "11HEAD0000H3ACXA";
  head.unit = "g";
  head.sampling_interval = 1e-4;
  head.first_time = -0.01;
  head.values = {0.0, 0.5, 1.25, nan, 3.0, -2.5, 1e-7, 42.0};
  head.filter_class = "CFC1000";
  head.source = "transducer";
  head.attributes = {{"Data status", "ok"}, {"Laboratory channel code", "LAB-HEAD-X"}};
  MeasuredChannel neck = head;
  neck.name = "Upper neck moment Y";
  neck.iso_code = "11NECKUP00H3MOYB";
  neck.unit = "N-m";
  neck.values = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0};
  neck.filter_class = "CFC600";
  neck.attributes = {};
  MeasuredChannel chest;
  chest.name = "Chest deflection";
  chest.iso_code = "11CHST0000H3DSX0";
  chest.unit = "mm";
  chest.sampling_interval = 2e-4;
  chest.first_time = 0.0;
  chest.values = {0.0, -1.5, -3.25};
  chest.filter_class = "none";
  chest.source = "calculated";
  dataset.channels = {head, neck, chest};
  return dataset;
}

TEST_F(IsoMmeTest, RoundTripOfThreeChannels) {
  const MeasuredDataset written = three_channel_dataset();
  const fs::path directory = directory_ / "AK3T02SI";
  write_iso_mme(written, directory);
  EXPECT_TRUE(fs::is_regular_file(directory / "AK3T02SI.mme"));
  EXPECT_TRUE(fs::is_regular_file(directory / "Channel" / "AK3T02SI.chn"));
  EXPECT_TRUE(fs::is_regular_file(directory / "Channel" / "AK3T02SI.003"));

  const MeasuredDataset read = read_iso_mme(directory);
  EXPECT_EQ(read.test_name, "AK3T02SI");
  EXPECT_EQ(read.attributes.at("Laboratory name"), "Test lab");
  EXPECT_EQ(read.attributes.at("Title"), "Sled test, 50 km/h");
  EXPECT_EQ(read.attributes.at("Comments"), "first comment\nsecond comment");
  EXPECT_EQ(read.attributes.at("Instrumentation standard"), "SAE J211, issued 1995");
  EXPECT_EQ(read.attributes.at("Data format edition number"), "1.6");
  ASSERT_EQ(read.channels.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const MeasuredChannel& expected = written.channels[k];
    const MeasuredChannel& actual = read.channels[k];
    SCOPED_TRACE(expected.name);
    EXPECT_EQ(actual.name, expected.name);
    EXPECT_EQ(actual.iso_code, expected.iso_code);
    EXPECT_EQ(actual.unit, expected.unit);
    EXPECT_EQ(actual.sampling_interval, expected.sampling_interval);
    EXPECT_EQ(actual.first_time, expected.first_time);
    EXPECT_EQ(actual.filter_class, expected.filter_class);
    EXPECT_EQ(actual.source, expected.source);
    expect_same_values(expected.values, actual.values);
    ASSERT_EQ(actual.time.size(), expected.values.size());
    for (std::size_t i = 0; i < actual.time.size(); ++i)
      EXPECT_EQ(actual.time[i], expected.first_time + static_cast<double>(i) * expected.sampling_interval);
  }
  EXPECT_EQ(read.channels[0].attributes.at("Data status"), "ok");
  EXPECT_EQ(read.channels[0].attributes.at("Laboratory channel code"), "LAB-HEAD-X");
  EXPECT_EQ(read.channels[0].attributes.at("Unit"), "g");
  EXPECT_EQ(read.channels[1].attributes.at("Unit"), "Nm");      // the ISO-MME spelling on disk
  EXPECT_EQ(read.channels[0].attributes.at("First global maximum value"), "42");
  EXPECT_EQ(read.channels[0].attributes.at("Time of minimum value"), format_decimal(-0.01 + 5 * 1e-4));
  EXPECT_EQ(entries(), std::vector<std::string>{"AK3T02SI"}); // no temporary folder left

  // Writing again replaces the folder as a whole: no stale channel file survives.
  MeasuredDataset smaller = written;
  smaller.channels.resize(1);
  write_iso_mme(smaller, directory);
  EXPECT_FALSE(fs::exists(directory / "Channel" / "AK3T02SI.002"));
  EXPECT_EQ(read_iso_mme(directory).channels.size(), 1u);
  EXPECT_EQ(entries(), std::vector<std::string>{"AK3T02SI"});
}

TEST_F(IsoMmeTest, WritesPaddedKeysAndIsoUnitSpelling) {
  MeasuredDataset dataset = three_channel_dataset();
  dataset.channels[0].unit = "m/s^2";
  dataset.channels[0].attributes.clear();
  write_iso_mme(dataset, directory_ / "out");
  std::ifstream stream(directory_ / "out" / "Channel" / "AK3T02SI.001");
  std::string first_line;
  std::getline(stream, first_line);
  EXPECT_EQ(first_line + "\n", field("Channel code", "11HEAD0000H3ACXA"));
  EXPECT_EQ(first_line, "Channel code                :11HEAD0000H3ACXA"); // 28 characters, then ':'
  std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\n" + field("Unit", "m/(s*s)")), std::string::npos);
  EXPECT_NE(text.find("\nNOVALUE\n"), std::string::npos);
  std::ifstream chn(directory_ / "out" / "Channel" / "AK3T02SI.chn");
  std::string chn_text((std::istreambuf_iterator<char>(chn)), std::istreambuf_iterator<char>());
  EXPECT_NE(chn_text.find(field("Name of channel 001", "11HEAD0000H3ACXA / Head acceleration X")), std::string::npos);
}

TEST_F(IsoMmeTest, ImplicitTimeStartsAtFirstSampleAndEndsOneStepBeforeNTimesDt) {
  // pyisomme's 6000-sample channel: t0 = -0.1 s, dt = 0.1 ms.
  std::string channel = field("Channel code", "24NECKUP00P2MOZP") + field("Name of the channel", "Neck Upper Moment Z") +
                        field("Reference channel", "implicit") + field("Sampling interval", "0.0001") +
                        field("Unit", "Nm") + field("Time of first sample", "-0.1") + field("Number of samples", "6000");
  for (int i = 0; i < 6000; ++i) channel += "-6.774550E-4\n";
  const fs::path directory = write_folder("implicit", chn_of({"24NECKUP00P2MOZP / Neck Upper Moment Z"}), {channel});
  const MeasuredDataset dataset = read_iso_mme(directory);
  ASSERT_EQ(dataset.channels.size(), 1u);
  const MeasuredChannel& neck = dataset.channels[0];
  ASSERT_EQ(neck.time.size(), 6000u);
  EXPECT_EQ(neck.time.front(), -0.1);
  EXPECT_DOUBLE_EQ(neck.time.back(), -0.1 + 5999 * 1e-4); // 0.4999, not 0.5 (n * dt)
  EXPECT_LT(neck.time.back(), 0.4999 + 1e-12);
  EXPECT_DOUBLE_EQ(neck.time[1000], 0.0);
  EXPECT_EQ(neck.unit, "N-m");
  EXPECT_EQ(neck.attributes.at("Unit"), "Nm");
  EXPECT_EQ(neck.iso_code, "24NECKUP00P2MOZP");
  EXPECT_EQ(neck.filter_class, "none"); // code's filter P: prefiltered only
  EXPECT_DOUBLE_EQ(neck.values.back(), -6.774550E-4);
}

TEST_F(IsoMmeTest, NovalueIsMissingSampleAndIsWrittenBack) {
  const std::string channel = field("Channel code", "11CHST0000H3DSXP") + field("Name of the channel", "Chest") +
                              field("Reference channel", "implicit") + field("Channel frequency class", "600") +
                              field("Unit", "mm") + field("Time of first sample", "-0.0005") +
                              field("Sampling interval", "0.0001") + field("Number of samples", "4") +
                              "1.5\nNOVALUE\n  2.5E+01 \n-3\n";
  const fs::path directory = write_folder("novalue", chn_of({"11CHST0000H3DSXP / Chest"}), {channel});
  const MeasuredChannel chest = read_iso_mme(directory).channels.at(0);
  expect_same_values({1.5, nan, 25.0, -3.0}, chest.values);
  EXPECT_EQ(chest.filter_class, "CFC600");

  MeasuredDataset dataset = read_iso_mme(directory);
  write_iso_mme(dataset, directory_ / "again");
  expect_same_values({1.5, nan, 25.0, -3.0}, read_iso_mme(directory_ / "again").channels.at(0).values);
}

TEST_F(IsoMmeTest, Iso8859FileIsReadAsUtf8) {
  // "µ" is 0xB5 and "°" 0xB0 in ISO-8859-1; "ü" 0xFC.
  const std::string channel = field("Channel code", "11HEAD0000H3ANYP") +
                              field("Name of the channel", "Kopfwinkel \xB5-Sensor (\xB0)") +
                              field("Reference channel", "implicit") + field("Unit", "\xB0") +
                              field("Time of first sample", "0") + field("Sampling interval", "0.001") +
                              field("Number of samples", "2") + "1\n2\n";
  const std::string deflection = field("Channel code", "11CHST0000H3DSXP") + field("Name of the channel", "Brust") +
                                 field("Unit", "\xB5m") + field("Time of first sample", "0") +
                                 field("Sampling interval", "0.001") + field("Number of samples", "1") + "35\n";
  const fs::path directory =
      write_folder("latin1", chn_of({"11HEAD0000H3ANYP / Kopfwinkel", "11CHST0000H3DSXP / Brust"}), {channel, deflection},
                   field("Data format edition number", "1.6") + field("Laboratory name", "M\xFCnchen"));
  const MeasuredDataset dataset = read_iso_mme(directory);
  EXPECT_EQ(dataset.attributes.at("Laboratory name"), "M\xC3\xBCnchen");
  const MeasuredChannel& angle = dataset.channels.at(0);
  EXPECT_EQ(angle.name, "Kopfwinkel \xC2\xB5-Sensor (\xC2\xB0)");
  EXPECT_EQ(angle.unit, "deg");
  EXPECT_EQ(angle.attributes.at("Unit"), "\xC2\xB0");
  EXPECT_EQ(dataset.channels.at(1).unit, "um");
  EXPECT_EQ(dataset.channels.at(1).attributes.at("Unit"), "\xC2\xB5m");

  // Written back as UTF-8, with the original spelling of the unit.
  write_iso_mme(dataset, directory_ / "utf8");
  std::ifstream stream(directory_ / "utf8" / "Channel" / "t.001", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(field("Unit", "\xC2\xB0")), std::string::npos);
  EXPECT_EQ(read_iso_mme(directory_ / "utf8").channels.at(0).name, "Kopfwinkel \xC2\xB5-Sensor (\xC2\xB0)");
}

TEST_F(IsoMmeTest, ExplicitTimeThroughTheReferenceChannel) {
  // A time channel in ms (no reference, no sampling interval) and a channel referring to it by code.
  const std::string time = field("Channel code", "11TIRS000000TIRP") + field("Name of the channel", "Time reference") +
                           field("Data source", "calculated") + field("Unit", "ms") + field("Number of samples", "4") +
                           "-0.5\n0\n0.25\n1.5\n";
  const std::string head = field("Channel code", "11HEADCG0000ACXP") + field("Name of the channel", "Head CG X") +
                           field("Reference channel", "explicit") + field("Reference channel name", "11TIRS000000TIRP") +
                           field("Channel frequency class", "1000") + field("Unit", "g") +
                           field("Number of samples", "4") + "0\n6.5\n13\n19\n";
  const std::string by_name = field("Channel code", "11HEADCG0000ACYP") + field("Reference channel", "explicit") +
                              field("Reference channel name", "Time reference") + field("Unit", "g") +
                              field("Number of samples", "4") + "1\n2\n3\n4\n";
  const fs::path directory = write_folder(
      "explicit", chn_of({"11TIRS000000TIRP / Time reference", "11HEADCG0000ACXP / Head CG X", "11HEADCG0000ACYP / Head CG Y"}),
      {time, head, by_name});
  const MeasuredDataset dataset = read_iso_mme(directory);
  ASSERT_EQ(dataset.channels.size(), 3u);
  const std::vector<double> expected_time{-0.5e-3, 0.0, 0.25e-3, 1.5e-3};
  for (const auto& channel : dataset.channels) {
    SCOPED_TRACE(channel.name);
    ASSERT_EQ(channel.time.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(channel.time[i], expected_time[i]);
    EXPECT_DOUBLE_EQ(channel.first_time, -0.5e-3);
    EXPECT_TRUE(std::isnan(channel.sampling_interval));
  }
  EXPECT_EQ(dataset.channels[0].unit, "ms");
  EXPECT_EQ(dataset.channels[1].filter_class, "CFC1000");
  EXPECT_EQ(dataset.channels[2].name, "Head CG Y"); // from the .chn when the file has no name

  // Written back, the channels still refer to the time channel, not to a generated one.
  write_iso_mme(dataset, directory_ / "again");
  const MeasuredDataset again = read_iso_mme(directory_ / "again");
  ASSERT_EQ(again.channels.size(), 3u);
  EXPECT_EQ(again.channels[1].attributes.at("Reference channel"), "explicit");
  EXPECT_EQ(again.channels[1].attributes.at("Reference channel name"), "11TIRS000000TIRP");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(again.channels[2].time[i], expected_time[i]);
}

TEST_F(IsoMmeTest, NonUniformTimeWithoutTimeChannelGetsAGeneratedOne) {
  MeasuredDataset dataset;
  dataset.test_name = "digitised";
  MeasuredChannel curve;
  curve.name = "Head acceleration";
  curve.unit = "g";
  curve.time = {0.0, 0.001, 0.0015, 0.004};
  curve.values = {0.0, 10.0, 12.0, 3.0};
  curve.filter_class = "unknown";
  dataset.channels = {curve};
  write_iso_mme(dataset, directory_ / "digitised");
  const MeasuredDataset read = read_iso_mme(directory_ / "digitised");
  ASSERT_EQ(read.channels.size(), 2u);
  EXPECT_EQ(read.channels[1].name, "Time reference 1");
  EXPECT_EQ(read.channels[0].time, curve.time);
  expect_same_values(curve.values, read.channels[0].values);
  EXPECT_EQ(read.channels[0].iso_code, "");
  EXPECT_EQ(read.channels[0].filter_class, "unknown");
}

// ---- errors: "<file>:<line>: <field>: <what>" --------------------------------------------------

// The message of the MeasuredDataError that reading `directory` raises.
std::string read_error(const fs::path& directory) {
  return test::error_message<MeasuredDataError>([&] { read_iso_mme(directory); }, "MeasuredDataError");
}

// Lines 1-6 of a channel header; line 7 is "Number of samples" unless left out.
std::string header_lines_1_to_6(const std::string& unit = "g") {
  return field("Channel code", "11HEAD0000H3ACXA") + field("Name of the channel", "Head") +
         field("Reference channel", "implicit") + field("Unit", unit) + field("Time of first sample", "0") +
         field("Sampling interval", "0.001");
}

TEST_F(IsoMmeTest, MissingNumberOfSamplesNamesFileLineAndField) {
  const fs::path directory = write_folder("missing", chn_of({"11HEAD0000H3ACXA / Head"}), {header_lines_1_to_6() + "1\n2\n"});
  EXPECT_EQ(read_error(directory),
            (directory / "Channel" / "t.001").string() + ":7: Number of samples: missing mandatory key");
}

TEST_F(IsoMmeTest, SampleCountMismatchNamesFileLineAndField) {
  const fs::path directory = write_folder("count", chn_of({"11HEAD0000H3ACXA / Head"}),
                                          {header_lines_1_to_6() + field("Number of samples", "3") + "1\n2\n"});
  EXPECT_EQ(read_error(directory),
            (directory / "Channel" / "t.001").string() + ":7: Number of samples: header says 3, the file has 2 values");
}

TEST_F(IsoMmeTest, BadNumberNamesFileLineAndField) {
  const fs::path directory = write_folder("number", chn_of({"11HEAD0000H3ACXA / Head"}),
                                          {header_lines_1_to_6() + field("Number of samples", "3") + "1\n2,5\n3\n"});
  EXPECT_EQ(read_error(directory),
            (directory / "Channel" / "t.001").string() + ":9: sample 1: expected a number or NOVALUE, got \"2,5\"");
}

TEST_F(IsoMmeTest, BadHeaderNumberNamesFileLineAndField) {
  std::string channel = header_lines_1_to_6() + field("Number of samples", "1") + "1\n";
  channel.replace(channel.find(":0.001"), 6, ":fast");
  const fs::path directory = write_folder("header", chn_of({"11HEAD0000H3ACXA / Head"}), {channel});
  EXPECT_EQ(read_error(directory),
            (directory / "Channel" / "t.001").string() + ":6: Sampling interval: expected a number, got \"fast\"");
}

TEST_F(IsoMmeTest, UnknownUnitNamesFileLineAndField) {
  const fs::path directory = write_folder("unit", chn_of({"11HEAD0000H3ACXA / Head"}),
                                          {header_lines_1_to_6("furlong") + field("Number of samples", "1") + "1\n"});
  const std::string message = read_error(directory);
  EXPECT_EQ(message.rfind((directory / "Channel" / "t.001").string() + ":4: Unit: unknown unit \"furlong\" (known units: ", 0), 0u)
      << message;
}

TEST_F(IsoMmeTest, MissingReferenceChannelNamesFileLineAndField) {
  const std::string channel = field("Channel code", "11HEADCG0000ACXP") + field("Reference channel", "explicit") +
                              field("Reference channel name", "11TIRS000000TIRP") + field("Unit", "g") +
                              field("Number of samples", "1") + "1\n";
  const fs::path directory = write_folder("reference", chn_of({"11HEADCG0000ACXP / Head"}), {channel});
  EXPECT_EQ(read_error(directory), (directory / "Channel" / "t.001").string() +
                                       ":3: Reference channel name: no channel of this test has the code or name "
                                       "\"11TIRS000000TIRP\"");
}

TEST_F(IsoMmeTest, ChannelCountMismatchInChnNamesFileLineAndField) {
  std::string chn = chn_of({"11HEAD0000H3ACXA / Head"});
  chn.replace(chn.find(":1\n"), 3, ":2\n");
  const fs::path directory =
      write_folder("chn", chn, {header_lines_1_to_6() + field("Number of samples", "1") + "1\n"});
  EXPECT_EQ(read_error(directory),
            (directory / "Channel" / "t.chn").string() + ":2: Number of channels: says 2, the file lists 1 channels");
}

TEST_F(IsoMmeTest, WriterRejectsUnknownUnitAndLeavesNothingBehind) {
  MeasuredDataset dataset = three_channel_dataset();
  dataset.channels[2].unit = "furlong";
  EXPECT_THROW(write_iso_mme(dataset, directory_ / "bad"), std::invalid_argument);
  EXPECT_TRUE(entries().empty());
}

} // namespace
} // namespace cvs
