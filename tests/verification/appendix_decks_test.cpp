// The report's two printed decks (cases/decks/) through cvs import-deck: Appendix B's imported
// case reproduces CVS-IV's own time-zero printout within the hand-written case's half percent and
// runs as the hand-written run-25 case does, to 1e-9; Appendix C imports and runs.
#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/deck/deck_import.hpp"
#include "pipeline/deck/time_zero_comparison.hpp"
#include "tests/test_support/committed_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace cvs {
namespace appendix_decks_test {

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ImportedDeck imported(const std::string& deck) {
  const auto file = test::source_directory / "cases/decks" / (deck + ".txt");
  return import_printed_deck(text_of(file), file.string(), deck);
}

// A case's JSON loaded as if it were the file `path` (for its includes).
Model model_of(const nlohmann::ordered_json& json, const std::filesystem::path& path) {
  return load_case(path, json.dump()).model;
}

TEST(ReportAppendixB, ImportedDeckTimeZeroAgreesWithCvsIvOutputWithinHalfAPercent) {
  const ImportedDeck deck = imported("appendix_b_torso_rubber_spine_run25");
  Model model = model_of(deck.case_json, test::source_directory / "cases/decks/appendix_b.json");
  model.solver.end_time = model.solver.output_interval;
  const Results results = simulate(model);
  int compared = 0;
  for (const TimeZeroRow& row : compare_time_zero(deck.time_zero, results)) {
    // Positions and linear velocities are left out: the printed ones put the pivot 0.47 in off
    // joint PT's 36.63 in vector (cases/verification/torso_pendulum_run25_t0.json).
    if (row.channel.find(".position.") != std::string::npos || row.channel.find(".velocity.") != std::string::npos) continue;
    // Printed zeros, and the angular accelerations of PEND and LT, small differences of large terms.
    const bool small = row.printed == 0.0 || row.channel == "PEND.angular_accel.y" || row.channel == "LT.angular_accel.y";
    const double tolerance = small ? 0.001 : 0.005 * std::abs(row.printed);
    EXPECT_NEAR(row.simulated, row.printed, tolerance) << row.channel << " (deck line " << row.line << ")";
    ++compared;
  }
  // Attitudes, angular velocities and accelerations (4 segments x 9), linear accelerations (4 x 3),
  // joint forces and two torques (4 x 5).
  EXPECT_EQ(compared, 36 + 12 + 20);
}

TEST(ReportAppendixB, ImportedDeckRunsAsTheHandWrittenRun25CaseToOneInABillion) {
  const ImportedDeck deck = imported("appendix_b_torso_rubber_spine_run25");
  const auto hand_file = test::committed_case_file("torso_pendulum/rubber_spine_run25");
  nlohmann::ordered_json hand = nlohmann::ordered_json::parse(text_of(hand_file));
  nlohmann::ordered_json from_deck = deck.case_json;
  // The same solver (the deck's HMAX is 5 ms, the hand-written case's 0.5 ms) and the same
  // channels, named by segments, joints and contacts alike in both.
  from_deck["solver"] = hand["solver"];
  // Card A's gravity, 386.0880 in/s^2, is 1.5e-6 below the standard 9.80665 m/s^2 (386.0886 in/s^2)
  // that the hand-written case takes by default; that alone moves the run by about 1e-5.
  from_deck.erase("gravity");
  nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
  for (const char* segment : {"PEND", "LT", "CT", "UT"}) {
    outputs.push_back({{"name", std::string(segment) + ".position"}, {"kind", "segment_position"}, {"segment", segment}});
    outputs.push_back({{"name", std::string(segment) + ".orientation"}, {"kind", "segment_orientation"}, {"segment", segment}});
    outputs.push_back({{"name", std::string(segment) + ".accel"}, {"kind", "segment_acceleration"}, {"segment", segment}});
  }
  for (const char* joint : {"PP", "P", "W", "PT"}) outputs.push_back({{"name", std::string("joint.") + joint}, {"kind", "joint_force"}, {"joint", joint}});
  for (const char* contact : {"honeycomb", "friction_panel"})
    outputs.push_back({{"name", contact}, {"kind", "contact"}, {"contact", contact}, {"components", {"force", "friction", "deflection"}}});
  from_deck["outputs"] = hand["outputs"] = outputs;
  const Results a = simulate(model_of(from_deck, test::source_directory / "cases/decks/appendix_b.json"));
  const Results b = simulate(model_of(hand, hand_file));
  ASSERT_EQ(a.time.size(), b.time.size());
  ASSERT_EQ(a.channels.size(), b.channels.size());
  double largest = 0.0;
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    double scale = 0.0;
    for (double v : b.channels[c].values) scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < a.time.size(); ++k)
      largest = std::max(largest, std::abs(a.channels[c].values[k] - b.channels[c].values[k]) / std::max(scale, 1e-12));
  }
  EXPECT_LE(largest, 1e-9);
  // The honeycomb is struck: the comparison covers the impact, not only the swing.
  double peak = 0.0;
  for (double v : b.find_channel("honeycomb.force")->values) peak = std::max(peak, v);
  EXPECT_GT(peak, 4000.0); // N: its 960-1000 lb plateau
}

TEST(ReportAppendixC, PinSpineDeckImportsAndRunsWithItsJointCodesReadAsPrinted) {
  const ImportedDeck deck = imported("appendix_c_torso_pin_spine");
  const Model model = model_of(deck.case_json, test::source_directory / "cases/decks/appendix_c.json");
  const Results results = simulate(model);
  EXPECT_TRUE(results.solver.stopped_early.empty()) << results.solver.stopped_early;
  EXPECT_NEAR(results.time.back(), 0.2, 1e-12);
  // Its segments, planes and functions are the hand-written pin-spine model's.
  const Model hand = load_case(test::committed_case_file("torso_pendulum/pin_spine_run8")).model;
  ASSERT_EQ(model.segments.size(), hand.segments.size());
  for (std::size_t s = 0; s < hand.segments.size(); ++s) {
    EXPECT_EQ(model.segments[s].mass, hand.segments[s].mass) << hand.segments[s].name;
    EXPECT_EQ(model.segments[s].principal_moments, hand.segments[s].principal_moments) << hand.segments[s].name;
  }
  // "1-1": JNT 1 and PIN -1, every joint a locked pin, where the hand-written model reads the
  // report's text (PDLT and UTGS locked, LTUT and PPIN free); the notes say so.
  for (const auto& joint : deck.case_json["joints"]) EXPECT_EQ(joint.value("locked", false), true) << joint["name"];
  bool noted = false;
  for (const auto& note : deck.case_json["notes"]) noted |= note.get<std::string>().find("printed run together") != std::string::npos;
  EXPECT_TRUE(noted);
}

} // namespace appendix_decks_test
} // namespace cvs
