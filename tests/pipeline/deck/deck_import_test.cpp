// The printed-deck importer on damaged copies of the report's Appendix B deck: every damaged card
// stops the import with the file, line, column and what was expected; a line the importer does
// not know is reported, never dropped.
#include "pipeline/deck/deck_import.hpp"
#include "tests/test_support/committed_cases.hpp"
#include "tests/test_support/error_message.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace cvs {
namespace deck_import_test {

const std::string deck_name = "appendix_b.txt";

std::string appendix_b() {
  std::ifstream in(test::source_directory / "cases/decks/appendix_b_torso_rubber_spine_run25.txt", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Appendix B with the first occurrence of `from` replaced by `to`.
std::string damaged(const std::string& from, const std::string& to) {
  std::string text = appendix_b();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string import_error(const std::string& text) {
  return test::error_message<DeckError>([&] { import_printed_deck(text, deck_name, "b"); }, "DeckError");
}

TEST(DeckImport, TheWholeAppendixBDeckIsReadOrReportedLineByLine) {
  const ImportedDeck imported = import_printed_deck(appendix_b(), deck_name, "b");
  EXPECT_EQ(imported.case_json["segments"].size(), 4u);
  EXPECT_EQ(imported.case_json["joints"].size(), 4u);
  EXPECT_EQ(imported.case_json["functions"].size(), 6u);
  EXPECT_EQ(imported.case_json["contacts"].size(), 2u);
  // The print control, the convergence test's four rows and the plot card.
  ASSERT_EQ(imported.notices.size(), 7u);
  EXPECT_EQ(imported.notices[0].line, 20);
  EXPECT_EQ(imported.notices.back().line, 311);
  EXPECT_NE(imported.notices.back().reason.find("plot"), std::string::npos);
  // 23 time-zero printout rows: 5 angular and linear rows of 4 segments at 9 values, 4 joints at 5.
  EXPECT_EQ(imported.time_zero.size(), 2u * 4u * 9u + 4u * 5u);
}

TEST(DeckImport, ABadNumberNamesItsLineColumnAndCard) {
  EXPECT_EQ(import_error(damaged("1 PEND P\t72.350", "1 PEND P\t72.3S0")),
            "appendix_b.txt:29:10: segment row (weight, 3 moments, 3 semi-axes, 3 centre), field 1: \"72.3S0\" is not a number");
}

TEST(DeckImport, AShortJointRowSaysHowManyNumbersItNeeds) {
  const std::string message = import_error(damaged("2 P P 2 0\t-5.00\t0.0\t-5.15\t0.0\t0.0\t2.70\t0.0\t0.0", "2 P P 2 0\t-5.00\t0.0\t-5.15\t0.0\t0.0\t2.70"));
  EXPECT_NE(message.find("appendix_b.txt:37:"), std::string::npos) << message;
  EXPECT_NE(message.find("joint row (two locations, two frames): expected 12 numbers, found 11"), std::string::npos) << message;
}

TEST(DeckImport, AJointOnASegmentTheDeckLacksIsRefused) {
  const std::string message = import_error(damaged("3 W O 3 0", "3 W O 7 0"));
  EXPECT_NE(message.find("appendix_b.txt:38:"), std::string::npos) << message;
  EXPECT_NE(message.find("segment 7 is not one of the deck's 4 segments"), std::string::npos) << message;
}

TEST(DeckImport, AContactOnAFunctionTheDeckLacksIsRefused) {
  const std::string message = import_error(damaged("Ø\t3 CONSTANT = 0.010\t4 CONSTANT = 0.954", "Ø\t9 CONSTANT = 0.010\t4 CONSTANT = 0.954"));
  EXPECT_NE(message.find("appendix_b.txt:303:"), std::string::npos) << message;
  EXPECT_NE(message.find("expected five function numbers"), std::string::npos) << message;
  EXPECT_NE(message.find("found 4"), std::string::npos) << message;
}

TEST(DeckImport, CountsThatDisagreeWithTheTablesAreRefused) {
  const std::string message = import_error(damaged("4 SEGMENTS 4 JOINTS", "5 SEGMENTS 4 JOINTS"));
  EXPECT_NE(message.find("appendix_b.txt:23:1: occupant card: it declares 5 segments and 4 joints, the tables hold 4 and 4"), std::string::npos) << message;
}

TEST(DeckImport, UnitsOtherThanCvsIvsOwnAreRefused) {
  const std::string message = import_error(damaged("UNITL = IN.", "UNITL = M."));
  EXPECT_NE(message.find("appendix_b.txt:15:1: units card: only CVS-IV's IN., LB., SEC. are imported"), std::string::npos) << message;
}

TEST(DeckImport, AFunctionWhoseConstantDisagreesWithItsD2IsRefused) {
  const std::string message = import_error(damaged("FUNCTION IS CONSTANT 0.954000", "FUNCTION IS CONSTANT 0.950000"));
  EXPECT_NE(message.find("the printed constant differs from its D2"), std::string::npos) << message;
}

TEST(DeckImport, AnUnknownLineIsReportedWithItsLineAndReason) {
  const ImportedDeck imported = import_printed_deck(damaged("CARDS D.2", "SPECIAL WIDGET CARD 7\n\nCARDS D.2"), deck_name, "b");
  bool found = false;
  for (const DeckNotice& notice : imported.notices)
    if (notice.text == "SPECIAL WIDGET CARD 7") {
      found = true;
      EXPECT_EQ(notice.line, 96);
      EXPECT_EQ(notice.column, 1);
      EXPECT_EQ(notice.reason, "not a card of the printed layout this importer reads");
    }
  EXPECT_TRUE(found);
  // And the case's notes say so too.
  bool noted = false;
  for (const auto& note : imported.case_json["notes"])
    noted |= note.get<std::string>().find("line 96 column 1 (SPECIAL WIDGET CARD 7)") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(DeckImport, AnAttitudeOrderOtherThanOneTwoAndThreeIsRefused) {
  std::ifstream in(test::source_directory / "cases/decks/appendix_c_torso_pin_spine.txt", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string deck = text.str();
  const std::string row = "2 LT\t0.0\t2.65000\t180.00000\t0.0\t-68.54338\t0.0\t1\t2\t3";
  const auto at = deck.find(row);
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, row.size(), "2 LT\t0.0\t2.65000\t180.00000\t0.0\t-68.54338\t0.0\t1\t2\t1e300");
  const std::string message = test::error_message<DeckError>([&] { import_printed_deck(deck, "c.txt", "c"); }, "DeckError");
  EXPECT_NE(message.find("attitude row: IVPR entries are 1, 2 or 3"), std::string::npos) << message;
}

TEST(DeckImport, CountsTooLargeForANumberAndOverlongLinesAreRefused) {
  const std::string counts = import_error(damaged("4 SEGMENTS 4 JOINTS", "99999999999999999999 SEGMENTS 4 JOINTS"));
  EXPECT_NE(counts.find("occupant card: the segments: \"99999999999999999999\" is not a usable number"), std::string::npos) << counts;
  const std::string line = import_error(damaged("CARDS D.2", std::string(5000, 'x')));
  EXPECT_EQ(line, "appendix_b.txt:96: a line of 5000 characters, longer than a printed deck's (2000)");
}

TEST(DeckImport, TextThatIsNoDeckIsRefused) {
  EXPECT_EQ(import_error("hello\nworld\n"), "appendix_b.txt: no segment table (SEGMENT I SYM PLOT ...): not a deck of the printed layout");
}

} // namespace deck_import_test
} // namespace cvs
