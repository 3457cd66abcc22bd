// `cvs import-deck`: a CVS-IV deck in the printed layout of the report's Appendices B and C
// (cards A to G as the program echoes them) made a JSON case of this project's format. Every line
// is read into the case, with a note saying which card went where, or reported as a notice with
// its line, column and reason; a damaged card (a number that is not one, a row too short, a
// reference to a segment or function the deck does not define) stops the import with a DeckError
// naming the file, line and column.
#pragma once

#include "pipeline/deck/printed_deck.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace cvs {

// A value of the program's own time-zero printout (MAIN3D), named as the imported case's channel
// ("UT.accel.x", "joint.PP.torque.y") in the unit the printout uses.
struct PrintedValue {
  std::string channel;
  double value = 0.0;
  int line = 0;
};

struct ImportedDeck {
  nlohmann::ordered_json case_json;      // the case, in the deck's units
  std::vector<DeckNotice> notices;       // lines not brought into the case, with their reasons
  std::vector<PrintedValue> time_zero;   // the deck's time-zero printout, if it has one
};

// `case_name` names the case (the deck file's stem, say).
ImportedDeck import_printed_deck(std::string_view text, const std::string& file_name, const std::string& case_name);

} // namespace cvs
