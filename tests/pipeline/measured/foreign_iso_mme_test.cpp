// ISO-MME folders as other labs' tools write them (tests/pipeline/measured/foreign_iso_mme/, made
// for these tests): every header field and sample read back, text in Windows-1252, UTF-8 with a
// BOM and ISO-8859-1 decoded right and its encoding recorded, and a folder missing its Channel/
// folder or its .chn index named as such.
#include "pipeline/measured/iso_mme.hpp"

#include "pipeline/measured/measured_data_error.hpp"
#include "pipeline/measured/measured_text.hpp"
#include "tests/test_support/same_values.hpp"
#include "tests/test_support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace cvs {
namespace {

namespace fs = std::filesystem;

const fs::path fixtures = fs::path(CVS_SOURCE_DIR) / "tests/pipeline/measured/foreign_iso_mme";

TEST(ForeignIsoMme, Windows1252FolderWithCrlfTabsAndNovalueReadsEveryFieldRight) {
  const MeasuredDataset test = read_iso_mme(fixtures / "windows_1252");
  EXPECT_EQ(test.test_name, "WIN1252");
  EXPECT_EQ(test.text_encoding, "Windows-1252");
  // „ “ – … € — are 0x84 0x93 0x96 0x85 0x80 0x97 in Windows-1252, control characters in ISO-8859-1.
  EXPECT_EQ(test.attributes.at("Laboratory name"), "Crash-Labor \u201ES\u00FCd\u201C \u2013 Halle 3");
  EXPECT_EQ(test.attributes.at("Title"), "Schlitten 50 km/h \u2026 Pr\u00FCfung");
  EXPECT_EQ(test.attributes.at("Comments"), "Kosten 1.200 \u20AC\nzweiter Kommentar \u2014 Ende");
  EXPECT_EQ(test.attributes.at("Data format edition number"), "1.6");
  EXPECT_EQ(test.attributes.at("Number of media"), "NOVALUE");
  EXPECT_EQ(test.attributes.at("Instrumentation standard"), "SAE J211") << "the .chn's fields join the test's";
  ASSERT_EQ(test.channels.size(), 2u);
  const MeasuredChannel& head = test.channels[0];
  EXPECT_EQ(head.iso_code, "11HEAD0000H3ACXA");
  EXPECT_EQ(head.name, "Kopfbeschleunigung X \u2013 Sensor \u201EA\u201C");
  EXPECT_EQ(head.unit, "g");
  EXPECT_EQ(head.filter_class, "CFC1000");
  EXPECT_EQ(head.source, "Messung \u2013 roh");
  EXPECT_EQ(head.attributes.at("Laboratory channel code"), "K1");
  EXPECT_EQ(head.text_encoding, "Windows-1252");
  EXPECT_EQ(head.first_time, -0.001);
  EXPECT_EQ(head.sampling_interval, 0.0005);
  test::expect_same_values({0.0, 1.25, std::nan(""), -25.0, 3.75}, head.values);
  const MeasuredChannel& chest = test.channels[1];
  EXPECT_EQ(chest.iso_code, "11CHST0000H3DSXC");
  EXPECT_EQ(chest.name, "Brusteindr\u00FCckung");
  EXPECT_EQ(chest.unit, "mm");
  EXPECT_EQ(chest.filter_class, "CFC180");
  test::expect_same_values({1.0, 2.5, -0.125}, chest.values);
}

TEST(ForeignIsoMme, Utf8WithAByteOrderMarkKeepsItsTextAndSaysSo) {
  const MeasuredDataset test = read_iso_mme(fixtures / "utf8_bom");
  EXPECT_EQ(test.text_encoding, "UTF-8 with BOM");
  EXPECT_EQ(test.attributes.at("Data format edition number"), "1.6") << "the BOM is not part of the first key";
  EXPECT_EQ(test.attributes.at("Laboratory name"), "Laboratoire d\u2019essais \u2014 Lyon");
  EXPECT_EQ(test.attributes.at("Title"), "Pendule 6,7 m/s \u00B7 23 \u00B0C");
  ASSERT_EQ(test.channels.size(), 1u);
  const MeasuredChannel& neck = test.channels[0];
  EXPECT_EQ(neck.text_encoding, "UTF-8 with BOM");
  EXPECT_EQ(neck.iso_code, "11NECKUP00H3FOZB");
  EXPECT_EQ(neck.name, "Effort cou \u2013 haut (\u00B5-capteur)");
  EXPECT_EQ(neck.unit, "kN");
  EXPECT_EQ(neck.filter_class, "CFC600");
  EXPECT_EQ(neck.sampling_interval, 1e-4);
  test::expect_same_values({0.5, 1.5, std::nan(""), -0.25}, neck.values);
}

TEST(ForeignIsoMme, TextWithAByteWindows1252LeavesUndefinedIsReadAsIso8859_1) {
  const MeasuredDataset test = read_iso_mme(fixtures / "iso_8859_1");
  EXPECT_EQ(test.text_encoding, "ISO-8859-1");
  EXPECT_EQ(test.attributes.at("Laboratory name"), "Pr\u00FCfstand G\u00F6teborg");
  EXPECT_EQ(test.attributes.at("Comments"), "Ger\u00E4t \u008D \u00BD Messung");
  ASSERT_EQ(test.channels.size(), 1u);
  EXPECT_EQ(test.channels[0].text_encoding, "UTF-8") << "its own file is plain ASCII";
  EXPECT_EQ(test.channels[0].name, "Oberschenkel links");
  test::expect_same_values({100.0, -50.5}, test.channels[0].values);
}

TEST(ForeignIsoMme, DecodingTriesUtf8ThenWindows1252ThenIso8859_1) {
  EXPECT_EQ(decode_text("plain").encoding, "UTF-8");
  EXPECT_EQ(decode_text("\xEF\xBB\xBFplain").text, "plain");
  const DecodedText euro = decode_text("\x80 \x9F");
  EXPECT_EQ(euro.encoding, "Windows-1252");
  EXPECT_EQ(euro.text, "\u20AC \u0178");
  const DecodedText control = decode_text("\x81\xE9");
  EXPECT_EQ(control.encoding, "ISO-8859-1");
  EXPECT_EQ(control.text, "\u0081\u00E9");
}

class ForeignIsoMmeFolders : public test::ScratchDirectoryTest {};

TEST_F(ForeignIsoMmeFolders, AMissingChannelFolderOrIndexIsNamedAsSuch) {
  fs::copy(fixtures / "utf8_bom", directory_ / "no_chn", fs::copy_options::recursive);
  fs::remove(directory_ / "no_chn" / "Channel" / "UTF8BOM.chn");
  try {
    read_iso_mme(directory_ / "no_chn");
    ADD_FAILURE() << "read a folder without its .chn";
  } catch (const MeasuredDataError& error) {
    EXPECT_NE(std::string(error.what()).find("no Channel/UTF8BOM.chn (the index of the test's channels"), std::string::npos)
        << error.what();
  }
  fs::copy(fixtures / "utf8_bom", directory_ / "no_channels", fs::copy_options::recursive);
  fs::remove_all(directory_ / "no_channels" / "Channel");
  try {
    read_iso_mme(directory_ / "no_channels");
    ADD_FAILURE() << "read a folder without Channel/";
  } catch (const MeasuredDataError& error) {
    EXPECT_NE(std::string(error.what()).find("no Channel/ folder"), std::string::npos) << error.what();
  }
}

} // namespace
} // namespace cvs
