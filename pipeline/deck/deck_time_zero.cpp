// The program's own printout at time zero (MAIN3D), which the report's Appendix B keeps after its
// cards: read into named values for the comparison with a run of the imported case.
#include "pipeline/deck/deck_sections.hpp"
#include "pipeline/deck/fortran_number.hpp"

namespace cvs::deck {

namespace {

enum class Table { none, angular, linear, external, joints };

void add(ImportState& state, int i, const std::string& channel, double value) {
  state.imported.time_zero.push_back({channel, value, state.deck.line(i).number});
}

bool is_segment(const ImportState& state, const std::string& name) {
  for (const std::string& segment : state.segment_names)
    if (segment == name) return true;
  return false;
}

} // namespace

int read_time_zero(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const std::string card = "time-zero printout (MAIN3D)";
  deck.read(i++, card);
  Table table = Table::none;
  static const char* xyz[] = {"x", "y", "z"};
  static const char* ypr[] = {"yaw", "pitch", "roll"};
  for (;;) {
    i = deck.next_filled(i);
    if (i >= deck.size()) break;
    const std::string line = deck.normalized(i);
    const auto& tokens = deck.line(i).tokens;
    if (line.rfind("SEGMENT ANGULAR ROTATION", 0) == 0) table = Table::angular;
    else if (line.rfind("SEGMENT LINEAR POSITION", 0) == 0) table = Table::linear;
    else if (line.rfind("SEGMENT U1 ARRAY", 0) == 0) table = Table::external;
    else if (line.rfind("JOINT IPIN", 0) == 0) table = Table::joints;
    else if (line.rfind("YAW PITCH ROLL", 0) == 0 || line.rfind("X Y Z", 0) == 0) {
      // column titles
    } else if (table != Table::none && read_fortran_integer(tokens[0].text) && tokens.size() >= 2) {
      const std::string name = tokens[1].text;
      if (table == Table::joints) {
        // Forces x, y, z and torques x, y: the printout drops some zero columns after them.
        const std::vector<double> v = deck.numbers(i, 3, 5, "time-zero joint row");
        for (int k = 0; k < 3; ++k) add(state, i, "joint." + name + ".force." + xyz[k], v[k]);
        for (int k = 0; k < 2; ++k) add(state, i, "joint." + name + ".torque." + xyz[k], v[3 + k]);
      } else if (is_segment(state, name) && table != Table::external) {
        const std::vector<double> v = deck.numbers(i, 2, 9, "time-zero segment row");
        for (int k = 0; k < 3; ++k) {
          if (table == Table::angular) {
            add(state, i, name + ".orientation." + ypr[k], v[k]);
            add(state, i, name + ".angular_velocity." + xyz[k], v[3 + k]);
            add(state, i, name + ".angular_accel." + xyz[k], v[6 + k]);
          } else {
            add(state, i, name + ".position." + xyz[k], v[k]);
            add(state, i, name + ".velocity." + xyz[k], v[3 + k]);
            add(state, i, name + ".accel." + xyz[k], v[6 + k]);
          }
        }
      }
    } else {
      break;
    }
    deck.read(i++, card);
  }
  state.notes.push_back("The program's time-zero printout (MAIN3D) is output, not input: it is kept for the comparison with the imported case's run at time zero (cvs import-deck prints it beside the run; the test of the appendix decks checks it).");
  return i;
}

} // namespace cvs::deck
