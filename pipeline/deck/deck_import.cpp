#include "pipeline/deck/deck_import.hpp"

#include "core/rotation.hpp"
#include "pipeline/deck/deck_sections.hpp"
#include "pipeline/deck/fortran_number.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <regex>

namespace cvs {

namespace deck {

std::string line_span(const PrintedDeck& deck, int first, int last) {
  const int a = deck.line(first).number, b = deck.line(last).number;
  return a == b ? "line " + std::to_string(a) : "lines " + std::to_string(a) + "-" + std::to_string(b);
}

std::string key_of(std::string_view printed) {
  std::string key;
  for (char c : printed) {
    if (std::isalnum(static_cast<unsigned char>(c))) key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!key.empty() && key.back() != '_') key += '_';
  }
  while (!key.empty() && key.back() == '_') key.pop_back();
  return key;
}

namespace {

constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// Lines that title the report's pages and the deck's groups of cards, read as layout.
bool is_heading(const PrintedDeck& deck, int i) {
  static const char* headings[] = {"APPENDIX", "EXAMPLE INPUTS", "OF TORSO", "TEST OF TORSO", "CALSPAN 3-D CRASH VICTIM",
                                   "CARDS ", "CARD ", "JOINT TORQUE CHARACTERISTICS", "FLEXURAL SPRING CHARACTERISTICS",
                                   "TORSIONAL SPRING CHARACTERISTICS", "JOINT VISCOUS CHARACTERISTICS",
                                   "SEGMENT INTEGRATION CONVERGENCE TEST INPUT", "VEHICLE DECELERATION INPUTS",
                                   "PLANE INPUTS", "ALLOWED CONTACTS AND ASSOCIATED FUNCTIONS", "SUBROUTINE INITIAL INPUT",
                                   "INITIAL POSITIONS", "INITIAL ANGULAR ROTATION", "PASSENGER COMPARTMENT DISPLACEMENT",
                                   "ANALYTICAL HALF-SINE WAVE", "BODY SEGMENT SYMMETRY INPUT"};
  static const std::regex page_mark(R"(^[A-Z]-\d+$)");
  const std::string text = deck.normalized(i);
  if (std::regex_match(text, page_mark)) return true;
  for (const char* heading : headings)
    if (text.rfind(heading, 0) == 0) return true;
  return false;
}

// "KEY = value" of a card echo (UNITL = IN., DT = 0.010000), from its plain-digit text.
std::optional<std::string> field_after(const std::string& text, const std::string& key) {
  const std::regex pattern("(^|\\s)" + key + "\\s*=\\s*([^\\s,]+)");
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) return std::nullopt;
  return match[2].str();
}

// Header lines of a table up to its first row (a line starting with the integer 1).
int skip_to_first_row(ImportState& state, int i, const std::string& card) {
  PrintedDeck& deck = state.deck;
  for (int k = 0; k < 4 && i < deck.size(); ++k) {
    i = deck.next_filled(i);
    if (i >= deck.size()) break;
    if (deck.line(i).tokens[0].text == "1") return i;
    deck.read(i, card);
    ++i;
  }
  return i;
}

// Where a table's rows were and the line after them.
struct TableRows {
  int first = 0, last = 0, next = 0;
};

// A table from its heading line at `heading`: the heading and the column titles read as `card`,
// then rows k = 1, 2, ... each handed to `row(i, k)`. A table without rows is a damaged card.
template <typename Row>
TableRows read_table(ImportState& state, int heading, const std::string& card, Row row) {
  PrintedDeck& deck = state.deck;
  deck.read(heading, card);
  int i = skip_to_first_row(state, heading + 1, card);
  TableRows rows;
  rows.first = -1;
  for (long k = 1;; ++k) {
    const int next = deck.next_filled(i);
    if (next >= deck.size() || read_fortran_integer(deck.line(next).tokens[0].text) != k) break;
    row(next, static_cast<int>(k));
    deck.read(next, card);
    if (rows.first < 0) rows.first = next;
    rows.last = next;
    i = next + 1;
  }
  if (rows.first < 0) deck.fail(std::min(i, deck.size() - 1), 0, card + ": the table has no rows (numbered from 1)");
  rows.next = i;
  return rows;
}

nlohmann::ordered_json vector_of(const std::vector<double>& values, std::size_t first) {
  return nlohmann::ordered_json::array({values[first], values[first + 1], values[first + 2]});
}

int segment_index(ImportState& state, int i, std::size_t token, long number, const std::string& what) {
  if (number < 1 || number > static_cast<long>(state.segment_names.size()))
    state.deck.fail(i, token, what + ": segment " + std::to_string(number) + " is not one of the deck's " +
                                  std::to_string(state.segment_names.size()) + " segments");
  return static_cast<int>(number - 1);
}

// Cards B.2 (B.1 and B.2 in Appendix C): weight, principal moments, ellipsoid, [principal axes].
int read_segments(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  auto& segments = state.json["segments"] = nlohmann::ordered_json::array();
  const TableRows rows = read_table(state, i, "segments (cards B.2)", [&](int row, int) {
    const auto& tokens = deck.line(row).tokens;
    const std::size_t numbers = tokens.size() >= 2 ? tokens.size() - 2 : 0;
    const std::size_t from = (numbers == 11 || numbers == 14) ? 3 : 2;
    const std::vector<double> v = deck.numbers(row, from, 10, "segment row (weight, 3 moments, 3 semi-axes, 3 centre)");
    if (v.size() != 10 && v.size() != 13)
      deck.fail(row, from + std::min<std::size_t>(v.size(), 13), "segment row: expected 10 numbers, or 13 with the principal axes");
    const std::string name = tokens[1].text;
    state.segment_names.push_back(name);
    nlohmann::ordered_json segment{{"name", name}, {"weight", v[0]}, {"inertia", vector_of(v, 1)}};
    if (v.size() == 13 && (v[10] != 0.0 || v[11] != 0.0 || v[12] != 0.0)) segment["principal_axes_ypr"] = vector_of(v, 10);
    segment["ellipsoids"] = nlohmann::ordered_json::array({{{"name", name + "_ellipsoid"}, {"semi_axes", vector_of(v, 4)}, {"center", vector_of(v, 7)}}});
    segments.push_back(segment);
  });
  state.notes.push_back("Cards B.2 (" + line_span(deck, rows.first, rows.last) + "): " + std::to_string(state.segment_names.size()) +
                        " segments to /segments: weight (lb), principal moments (lb-s^2-in), one contact ellipsoid each, named <segment>_ellipsoid, its semi-axes and centre (in); the plot symbols are not used.");
  return rows.next;
}

// CVS's joint code (Table 3-5's legend): |PIN| 1 a pin, 3 or 4 an Euler joint, else a ball;
// negative: initially locked.
int read_joints(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  auto& joints = state.json["joints"] = nlohmann::ordered_json::array();
  bool run_together = false, extra_column = false;
  const TableRows rows = read_table(state, i, "joints (cards B.2)", [&](int row, int j) {
    const auto& tokens = deck.line(row).tokens;
    // Number, name, plot symbol, then JNT and PIN (or "JNT-PIN" run together), then the numbers.
    if (tokens.size() < 5) deck.fail(row, tokens.size(), "joint row: expected its number, name, plot symbol, JNT, PIN and 12 numbers");
    long parent = 0, pin = 0;
    static const std::regex together(R"(^(\d+)-(\d+)$)");
    std::smatch match;
    const std::string code_text = plain_digits(tokens[3].text);
    std::size_t numbers_from = 5;
    if (std::regex_match(code_text, match, together)) {
      // "1-1": JNT and a negative PIN printed without a blank between them.
      parent = deck.digits(row, match[1].str(), "joint row: JNT");
      pin = -deck.digits(row, match[2].str(), "joint row: PIN");
      run_together = true;
      numbers_from = 4;
    } else {
      parent = deck.integer(row, 3, "joint row: JNT");
      pin = deck.integer(row, 4, "joint row: PIN");
    }
    std::vector<double> v = deck.numbers(row, numbers_from, 12, "joint row (two locations, two frames)");
    if (v.size() == 13) {
      // Appendix B prints a 13th column, zero in every row, between the locations and the frames.
      if (v[6] != 0.0) deck.fail(row, numbers_from + 6, "joint row: 13 numbers whose 7th is not 0; expected 12 (two locations, two frames)");
      v.erase(v.begin() + 6);
      extra_column = true;
    } else if (v.size() != 12) {
      deck.fail(row, numbers_from + 12, "joint row: expected 12 numbers (two locations, two frames), found " + std::to_string(v.size()));
    }
    const int parent_index = segment_index(state, row, 3, parent, "joint row: JNT");
    const std::string name = tokens[1].text;
    state.joint_names.push_back(name);
    const long code = std::labs(pin);
    if (code == 3 || code == 4) deck.fail(row, 3, "joint row: Euler joints (PIN " + std::to_string(pin) + ") need the centres of symmetry, which this layout does not print; not imported");
    const std::string child = j < static_cast<int>(state.segment_names.size()) ? state.segment_names[j] : "reference";
    nlohmann::ordered_json joint{{"name", name}, {"type", code == 1 ? "pin" : "ball"}, {"parent", state.segment_names[parent_index]}, {"child", child}};
    if (pin < 0) joint["locked"] = true;
    joint["location_in_parent"] = vector_of(v, 0);
    joint["location_in_child"] = vector_of(v, 3);
    joint["frame_in_parent_ypr"] = vector_of(v, 6);
    joint["frame_in_child_ypr"] = vector_of(v, 9);
    joints.push_back(joint);
  });
  std::string note = "Cards B.2 (" + line_span(deck, rows.first, rows.last) + "): " + std::to_string(state.joint_names.size()) +
                     " joints to /joints: joint J joins segment JNT(J) (parent) to segment J + 1 (child; the reference when J + 1 is past the last segment); PIN 1 a pin, 0 or 2 a ball, negative initially locked (Table 3-5); locations (in) and the joint frames' yaw, pitch, roll (deg) in both segments.";
  if (extra_column) note += " Its rows print 13 numbers; the 7th, 0 in every row, is not a field of the joint card and is not read.";
  if (run_together) note += " Its JNT and PIN are printed run together (\"1-1\"), read as JNT 1 and PIN -1, as Fortran's I fields would read them.";
  state.notes.push_back(note);
  return rows.next;
}

int joint_row_index(ImportState& state, int row, const std::string& what) {
  const std::string& name = state.deck.line(row).tokens.at(1).text;
  for (std::size_t j = 0; j < state.joint_names.size(); ++j)
    if (state.joint_names[j] == name) return static_cast<int>(j);
  state.deck.fail(row, 1, what + ": joint " + name + " is not in the joint table");
}

// Cards B.4: flexural and torsional springs (in-lb/deg^J, energy dissipation, stop deg).
int read_springs(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const TableRows rows = read_table(state, i, "joint springs (cards B.4)", [&](int row, int) {
    const int j = joint_row_index(state, row, "spring row");
    const std::vector<double> v = deck.numbers(row, 2, 10, "spring row (flexure: 3 coefficients, dissipation, stop; torsion: the same)");
    auto& joint = state.json["joints"][j];
    auto spring = [&](std::size_t at) {
      return nlohmann::ordered_json{{"linear", v[at]}, {"quadratic", v[at + 1]}, {"cubic", v[at + 2]}, {"energy_dissipation", v[at + 3]}, {"stop", v[at + 4]}};
    };
    joint["flexure"] = spring(0);
    if (joint["type"] == "ball") joint["torsion"] = spring(5);
    else if (v[5] != 0.0 || v[6] != 0.0 || v[7] != 0.0 || v[8] != 0.0 || v[9] != 0.0)
      deck.report(row, "the torsional spring of pin joint " + joint["name"].get<std::string>() + " is not imported: a pin has no torsion", 7);
  });
  state.notes.push_back("Cards B.4 (" + line_span(deck, rows.first, rows.last) + "): each joint's flexural and, for ball joints, torsional spring to /joints/*/flexure and /torsion (linear, quadratic, cubic in in-lb/deg^J, energy dissipation coefficient, stop in deg).");
  return rows.next;
}

// Cards B.5: viscous and Coulomb damping and the locking conditions.
int read_damping(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const TableRows rows = read_table(state, i, "joint damping (cards B.5)", [&](int row, int) {
    const int j = joint_row_index(state, row, "damping row");
    const std::vector<double> v = deck.numbers(row, 2, 7, "damping row (viscous, Coulomb, full-friction speed, locked and unlocked torques, unlock speed, restitution)");
    state.json["joints"][j]["damping"] = {{"viscous", v[0]}, {"coulomb", v[1]}, {"full_coulomb_speed", v[2]}, {"locked_max_torque", v[3]},
                                          {"unlocked_min_torque", v[4]}, {"unlocked_min_speed", v[5] * degrees_per_radian}, {"restitution", v[6]}};
  });
  state.notes.push_back("Cards B.5 (" + line_span(deck, rows.first, rows.last) + "): viscous (in-lb-s/deg) and Coulomb (in-lb) damping, full-friction speed (deg/s), locked and unlocked torques (in-lb), restitution to /joints/*/damping; the unlock speed, printed in rad/s, converted to deg/s.");
  return rows.next;
}

// Card B.6: CVS-IV's own convergence test per segment, which has no counterpart here.
int read_convergence_test(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const TableRows rows = read_table(state, i, "convergence test (card B.6)", [&](int row, int) {
    deck.report(row, "CVS-IV's per-segment convergence test (card B.6) is not imported: the case's integrator (CVODE) works to the solver's relative and absolute tolerances instead", 2);
  });
  return rows.next;
}

// Card A: units and gravity; the integration card.
void read_units(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const std::string text = plain_digits(deck.normalized(i));
  const auto length = field_after(text, "UNITL"), mass = field_after(text, "UNITM"), time = field_after(text, "UNITT");
  if (!length || !mass || !time) deck.fail(i, 0, "units card: expected UNITL, UNITM and UNITT");
  if (*length != "IN." || *mass != "LB." || *time != "SEC.")
    deck.fail(i, 0, "units card: only CVS-IV's IN., LB., SEC. are imported, not " + *length + " " + *mass + " " + *time);
  static const std::regex gravity(R"(GRAVITY VECTOR = \(\s*([^,\s]+)\s*,\s*([^,\s]+)\s*,\s*([^,\s\)]+)\s*\))");
  std::smatch match;
  if (!std::regex_search(text, match, gravity)) deck.fail(i, 0, "units card: expected GRAVITY VECTOR = (x, y, z)");
  nlohmann::ordered_json vector = nlohmann::ordered_json::array();
  for (int k = 1; k <= 3; ++k) {
    const auto value = read_fortran_number(match[k].str());
    if (!value) deck.fail(i, 0, "units card: gravity component \"" + match[k].str() + "\" is not a number");
    vector.push_back(*value);
  }
  state.json["gravity"] = vector;
  deck.read(i, "units (card A)");
  state.notes.push_back("Card A (" + line_span(deck, i, i) + "): units in, lb, s (angles deg) to /units; the gravity vector (in/s^2) to /gravity.");
}

void read_integration(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const std::string text = plain_digits(deck.normalized(i));
  auto value = [&](const std::string& key) {
    const auto field = field_after(text, key);
    const auto number = field ? read_fortran_number(*field) : std::nullopt;
    if (!number) deck.fail(i, 0, "integration card: expected " + key + " = <number>");
    return *number;
  };
  const double steps = value("NSTEPS"), dt = value("DT"), h0 = value("H0"), hmax = value("HMAX");
  value("HMIN"); // read, so that the card is checked whole; not used (below)
  auto& solver = state.json["solver"];
  solver["end_time"] = steps * dt;
  if (h0 > 0.0) solver["initial_step"] = h0;
  if (hmax > 0.0) solver["max_step"] = hmax;
  deck.read(i, "integration (card A)");
  state.notes.push_back("Card A (" + line_span(deck, i, i) + "): NSTEPS x DT to /solver/end_time (s); H0 and HMAX to initial_step and max_step. HMIN is not used: CVODE's steps through the honeycomb's stiff onset are shorter than CVS-IV's floor (as min_step, 0.125 ms stopped Appendix B's run at 7 ms). DT, CVS-IV's print interval, and NDINT are not used: the case samples every 0.1 ms.");
}

// Cards G.2 and G.3: positions and velocities (used for free segments only), attitudes.
int read_positions(ImportState& state, int i, std::vector<std::vector<double>>& positions) {
  PrintedDeck& deck = state.deck;
  const TableRows rows = read_table(state, i, "initial positions (cards G.2)", [&](int row, int k) {
    segment_index(state, row, 0, k, "position row");
    positions.push_back(deck.numbers(row, 2, 6, "position row (x, y, z in, velocity x, y, z in/s)"));
  });
  return rows.next;
}

int read_attitudes(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  auto& segments = state.json["initial_state"]["segments"];
  const TableRows rows = read_table(state, i, "initial attitudes (cards G.3)", [&](int row, int k) {
    const int s = segment_index(state, row, 0, k, "attitude row");
    const std::vector<double> v = deck.numbers(row, 2, 6, "attitude row (yaw, pitch, roll deg, angular velocity x, y, z deg/s)");
    // IVPR: the order the angles turn the segment, 1 yaw, 2 pitch, 3 roll (default 1 2 3).
    int order[3] = {1, 2, 3};
    if (v.size() >= 9)
      for (int a = 0; a < 3; ++a) {
        if (v[6 + a] != 1.0 && v[6 + a] != 2.0 && v[6 + a] != 3.0) deck.fail(row, 8 + a, "attitude row: IVPR entries are 1, 2 or 3");
        order[a] = static_cast<int>(v[6 + a]);
      }
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    for (int a = 0; a < 3; ++a) {
      const double angle = v[order[a] - 1] / degrees_per_radian;
      if (order[a] == 1) d = d * passive_z(angle);
      else if (order[a] == 2) d = d * passive_y(angle);
      else d = d * passive_x(angle);
    }
    const Eigen::Vector3d ypr = ypr_angles(d) * degrees_per_radian;
    auto rounded = [](double angle) { return std::abs(angle) < 1e-12 ? 0.0 : angle; };
    segments[state.segment_names[s]] = {{"orientation_ypr", {rounded(ypr[0]), rounded(ypr[1]), rounded(ypr[2])}},
                                        {"angular_velocity", vector_of(v, 3)}};
  });
  state.notes.push_back("Cards G.3 (" + line_span(deck, rows.first, rows.last) + "): attitudes and angular velocities (deg/s) to /initial_state/segments. The printed angles turn the segment in the order IVPR gives (1 yaw, 2 pitch, 3 roll, default 1 2 3), D = R(first) R(second) R(third), and are rewritten as this format's yaw, pitch, roll (D = Rx(roll) Ry(pitch) Rz(yaw)): a roll of 180 deg flips the pitch's sign, as the deck's own time-zero printout shows (Appendix B: G.3 pitch +3.3852 deg for LT, MAIN3D -3.3852 deg).");
  return rows.next;
}

} // namespace

} // namespace deck

namespace deck {
namespace {

// Card B.1's occupant line: "CRASH VICTIM <name> <n> SEGMENTS <m> JOINTS", over up to 3 lines.
int read_occupant(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  std::string text;
  int last = i;
  for (int k = i; k < deck.size() && k < i + 6; ++k) {
    if (deck.is_blank(k)) continue;
    text += (text.empty() ? "" : " ") + deck.normalized(k);
    deck.read(k, "occupant (card B.1)");
    last = k;
    if (text.find("JOINTS") != std::string::npos) break;
  }
  static const std::regex counts(R"(^CRASH VICTIM\s*(.*?)\s*(\d+) SEGMENTS\s*(\d+) JOINTS)");
  std::smatch match;
  if (!std::regex_search(text, match, counts)) deck.fail(i, 0, "occupant card: expected \"CRASH VICTIM <name> <n> SEGMENTS <m> JOINTS\"");
  state.json["description"] = state.json["description"].get<std::string>() + " Occupant: " + match[1].str() + ".";
  state.declared_segments = static_cast<int>(deck.digits(i, match[2].str(), "occupant card: the segments"));
  state.declared_joints = static_cast<int>(deck.digits(i, match[3].str(), "occupant card: the joints"));
  state.occupant_line = i;
  state.notes.push_back("Card B.1 (" + line_span(deck, i, last) + "): the occupant's name to /description; " + match[2].str() +
                        " segments and " + match[3].str() + " joints, checked against the tables.");
  return last + 1;
}

int read_plane(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const auto& tokens = deck.line(i).tokens;
  const long number = deck.integer(i, 2, "plane card: PLANE NO.");
  if (number != static_cast<long>(state.plane_names.size()) + 1) deck.fail(i, 2, "plane card: expected plane " + std::to_string(state.plane_names.size() + 1));
  std::string printed;
  for (std::size_t k = 3; k < tokens.size(); ++k) printed += (printed.empty() ? "" : " ") + tokens[k].text;
  const std::string name = printed.empty() ? "plane_" + std::to_string(number) : key_of(printed);
  deck.read(i, "plane (card D.2)");
  nlohmann::ordered_json corners = nlohmann::ordered_json::array();
  int k = i + 1, last = i;
  while (corners.size() < 3) {
    k = deck.next_filled(k);
    if (k >= deck.size()) deck.fail(last, 0, "plane card: expected three POINT rows");
    if (deck.normalized(k) == "X Y Z") {
      deck.read(k, "plane (card D.2)");
      ++k;
      continue;
    }
    if (!deck.starts_with(k, "POINT " + std::to_string(corners.size() + 1)))
      deck.fail(k, 0, "plane card: expected POINT " + std::to_string(corners.size() + 1) + " x y z");
    corners.push_back(vector_of(deck.numbers(k, 2, 3, "plane point (x, y, z in)"), 0));
    deck.read(k, "plane (card D.2)");
    last = k++;
  }
  state.plane_names.push_back(name);
  state.json["planes"].push_back({{"name", name}, {"corners", corners}});
  state.notes.push_back("Card D.2 (" + line_span(deck, i, last) + "): plane " + std::to_string(number) + " \"" + printed + "\" to /planes as " + name + ", its three points (in).");
  return last + 1;
}

// The values line under a header line: every field a number; returns them.
std::vector<double> values_under(ImportState& state, int header, const std::string& card, int& values_line) {
  PrintedDeck& deck = state.deck;
  deck.read(header, card);
  values_line = deck.next_filled(header + 1);
  if (values_line >= deck.size()) deck.fail(header, 0, card + ": its values line is missing");
  const auto& tokens = deck.line(values_line).tokens;
  return deck.numbers(values_line, 0, tokens.size(), card);
}

} // namespace
} // namespace deck

ImportedDeck import_printed_deck(std::string_view text, const std::string& file_name, const std::string& case_name) {
  using namespace deck;
  PrintedDeck printed(text, file_name);
  ImportedDeck imported;
  auto& json = imported.case_json;
  json["name"] = case_name;
  json["description"] = "Imported by cvs import-deck from " + file_name + ", a CVS-IV deck in the report's printed layout.";
  json["notes"] = nlohmann::ordered_json::array();
  json["units"] = {{"length", "in"}, {"force", "lb"}, {"time", "s"}, {"angle", "deg"}};
  ImportState state{printed, imported, json};
  std::vector<std::vector<double>> positions;
  bool title_next = false;
  bool has_units = false;
  static const std::regex run_header(R"(^\d+ APR|^\d+ [A-Z]{3} \d{4} IRSIN)");
  for (int i = 0; i < printed.size();) {
    if (printed.is_blank(i)) {
      ++i;
      continue;
    }
    const std::string line = printed.normalized(i);
    const std::string plain = plain_digits(line);
    if (line.rfind("MAIN3D FUNCTIONS FOR TIME", 0) == 0) {
      i = read_time_zero(state, i);
    } else if (line == "CARDS A") {
      printed.read(i++, "heading");
      title_next = true;
    } else if (title_next) {
      // Card A's two title lines (the second may be missing at the deck's end).
      const int next = printed.next_filled(i + 1);
      const bool two = next < printed.size();
      const int second = two ? next : i;
      json["description"] = json["description"].get<std::string>() + " Title: " + printed.normalized(i) +
                            (two ? " / " + printed.normalized(second) : std::string()) + ".";
      printed.read(i, "title (card A)");
      if (two) printed.read(second, "title (card A)");
      state.notes.push_back("Card A (" + line_span(printed, i, second) + "): the title to /description.");
      title_next = false;
      i = second + 1;
    } else if (line.rfind("CRASH VICTIM", 0) == 0) {
      i = read_occupant(state, i);
    } else if (plain.rfind("UNITL", 0) == 0) {
      read_units(state, i++);
      has_units = true;
    } else if (plain.rfind("NDINT", 0) == 0) {
      read_integration(state, i++);
    } else if (line.rfind("NPRT ARRAY", 0) == 0) {
      printed.read(i, "print control (card A)");
      int k = i + 1;
      for (int n = 0; n < 2; ++n) {
        k = printed.next_filled(k);
        if (k < printed.size()) printed.report(k, "print control (NPRT, card A): which quantities CVS-IV printed, not part of a case");
        ++k;
      }
      i = k;
    } else if (std::regex_search(line, run_header) || line.find("IRSIN=") != std::string::npos) {
      const auto restart = field_after(plain, "IRSIN");
      if (restart && read_fortran_number(*restart).value_or(0.0) != 0.0) printed.report(i, "a restart from a saved CVS-IV state (IRSIN) cannot be imported");
      else printed.read(i, "run header");
      ++i;
    } else if (line.rfind("SEGMENT I SYM PLOT", 0) == 0) {
      i = read_segments(state, i);
    } else if (line.rfind("JOINT J SYM PLOT", 0) == 0) {
      i = read_joints(state, i);
    } else if (line.rfind("JOINT FLEXURAL SPRING", 0) == 0) {
      i = read_springs(state, i);
    } else if (line.rfind("JOINT VISCOUS COEFFICIENT", 0) == 0) {
      i = read_damping(state, i);
    } else if (line.rfind("SEGMENT NO. SYM ANGULAR VELOCITIES", 0) == 0) {
      i = read_convergence_test(state, i);
    } else if (line == "NO VEHICLE" || line == "VEHICLE TREATED AS GROUND") {
      printed.read(i++, "vehicle (cards C)");
      state.notes.push_back("Cards C (" + line_span(printed, i - 1, i - 1) + "): \"" + line + "\": no vehicle motion, the reference frame is the ground.");
    } else if (line.rfind("YAW PITCH ROLL VIPS", 0) == 0) {
      int values_line = 0;
      const std::vector<double> v = values_under(state, i, "vehicle card (cards C)", values_line);
      if (v.size() < 5 || v[3] != 0.0) printed.report(values_line, "a moving vehicle (VIPS, the initial speed, not 0) is not imported: add a \"vehicle\" object to the case", 3);
      else printed.read(values_line, "vehicle (cards C)");
      i = values_line + 1;
    } else if (plain.rfind("V0 =", 0) == 0 || plain.rfind("V0=", 0) == 0 || plain.rfind("VO =", 0) == 0 || plain.rfind("VO=", 0) == 0) {
      printed.read(i++, "vehicle (cards C)");
    } else if (line.rfind("NPL NBLT NBAG", 0) == 0) {
      int values_line = 0;
      const std::vector<double> v = values_under(state, i, "counts (card D.1)", values_line);
      bool others = false;
      for (std::size_t k = 1; k < v.size(); ++k) others |= v[k] != 0.0;
      if (others) printed.report(values_line, "belts, bags or other elements are counted on card D.1; their cards are not imported", 1);
      else printed.read(values_line, "counts (card D.1)");
      i = values_line + 1;
    } else if (line.rfind("PLANE NO.", 0) == 0) {
      i = read_plane(state, i);
    } else if (line.rfind("SEG NO.", 0) == 0) {
      printed.read(i++, "symmetry (card D.6)");
    } else if (line.rfind("NSYM(J)", 0) == 0) {
      const std::vector<double> v = printed.numbers(i, 1, 1, "symmetry card NSYM(J)");
      bool any = false;
      for (double flag : v) any |= flag != 0.0;
      if (any) printed.report(i, "body symmetry (NSYM) is not imported: give the mirrored segments in full", 1);
      else printed.read(i, "symmetry (card D.6)");
      ++i;
    } else if (line.rfind("FUNCTION NO.", 0) == 0) {
      i = read_function(state, i);
    } else if (line.rfind("PLANE SEGMENT FORCE DEFLECTION", 0) == 0) {
      i = read_contacts(state, i);
    } else if (line.rfind("ZPLT(X)", 0) == 0) {
      int values_line = 0;
      values_under(state, i, "plot card (card G.1)", values_line);
      printed.report(values_line, "the VIEW plot's settings (card G.1) are not part of a case");
      i = values_line + 1;
    } else if (line.rfind("SEGMENT NO. SEG LINEAR POSITION", 0) == 0) {
      i = read_positions(state, i, positions);
    } else if (line.rfind("SEGMENT NO. SEG ANGULAR ROTATION", 0) == 0) {
      i = read_attitudes(state, i);
    } else if (is_heading(printed, i)) {
      printed.read(i++, "heading");
    } else {
      ++i;
    }
  }
  if (!has_units) state.notes.push_back("No units card (card A): CVS-IV's in, lb, s and the standard gravity 386.088 in/s^2 along +z are taken.");
  if (!json.contains("segments")) throw DeckError(file_name + ": no segment table (SEGMENT I SYM PLOT ...): not a deck of the printed layout");
  if (state.occupant_line >= 0 && (state.declared_segments != static_cast<int>(state.segment_names.size()) ||
                                   state.declared_joints != static_cast<int>(state.joint_names.size())))
    printed.fail(state.occupant_line, 0, "occupant card: it declares " + std::to_string(state.declared_segments) + " segments and " +
                                             std::to_string(state.declared_joints) + " joints, the tables hold " +
                                             std::to_string(state.segment_names.size()) + " and " + std::to_string(state.joint_names.size()));
  // G.2: a segment that no joint holds (a free root) starts at its printed position and velocity.
  std::vector<bool> held(state.segment_names.size(), false);
  for (const auto& joint : json.value("joints", nlohmann::ordered_json::array())) {
    for (std::size_t s = 0; s < state.segment_names.size(); ++s)
      if (joint["child"] == state.segment_names[s] || (joint["child"] == "reference" && joint["parent"] == state.segment_names[s])) held[s] = true;
  }
  std::string free_segments;
  for (std::size_t s = 0; s < positions.size() && s < held.size(); ++s) {
    if (held[s]) continue;
    auto& entry = json["initial_state"]["segments"][state.segment_names[s]];
    entry["position"] = vector_of(positions[s], 0);
    entry["velocity"] = vector_of(positions[s], 3);
    free_segments += (free_segments.empty() ? "" : ", ") + state.segment_names[s];
  }
  if (!positions.empty())
    state.notes.push_back("Cards G.2: positions (in) and velocities (in/s) " +
                          (free_segments.empty() ? std::string("not used: every segment hangs on the joint tree, which places it from the attitudes and angular velocities")
                                                 : "to /initial_state for the free segments " + free_segments + "; the others follow from the joint tree") + ".");
  auto& solver = json["solver"];
  solver["method"] = "bdf";
  solver["relative_tolerance"] = 1e-7;
  solver["absolute_tolerance"] = 1e-9;
  if (!solver.contains("end_time")) {
    solver["end_time"] = 0.2;
    state.notes.push_back("No integration card (card A): the run ends at 0.2 s.");
  }
  solver["output_interval"] = 1e-4;
  state.notes.push_back("Solver: BDF at relative 1e-7 and absolute 1e-9 (lengths in m), output every 0.1 ms, as the hand-written pendulum cases run.");
  // What the program printed at time zero, as channels (cvs show --time-zero).
  auto& outputs = json["outputs"] = nlohmann::ordered_json::array();
  for (const std::string& segment : state.segment_names) {
    outputs.push_back({{"name", segment + ".orientation"}, {"kind", "segment_orientation"}, {"segment", segment}, {"unit", "deg"}});
    outputs.push_back({{"name", segment + ".angular_velocity"}, {"kind", "segment_angular_velocity"}, {"segment", segment}, {"axes", "segment"}, {"unit", "rad/s"}});
    outputs.push_back({{"name", segment + ".angular_accel"}, {"kind", "segment_angular_acceleration"}, {"segment", segment}, {"axes", "segment"}, {"unit", "rad/s^2"}});
    outputs.push_back({{"name", segment + ".position"}, {"kind", "segment_position"}, {"segment", segment}, {"components", {"x", "y", "z"}}, {"unit", "in"}});
    outputs.push_back({{"name", segment + ".velocity"}, {"kind", "segment_velocity"}, {"segment", segment}, {"components", {"x", "y", "z"}}, {"unit", "in/s"}});
    outputs.push_back({{"name", segment + ".accel"}, {"kind", "segment_acceleration"}, {"segment", segment}, {"components", {"x", "y", "z"}}, {"unit", "g"}});
  }
  for (const std::string& joint : state.joint_names) {
    outputs.push_back({{"name", "joint." + joint + ".force"}, {"kind", "joint_force"}, {"joint", joint}, {"unit", "lb"}});
    outputs.push_back({{"name", "joint." + joint + ".torque"}, {"kind", "joint_torque"}, {"joint", joint}, {"unit", "in-lb"}});
  }
  for (const auto& contact : json.value("contacts", nlohmann::ordered_json::array()))
    outputs.push_back({{"name", contact["name"]}, {"kind", "contact"}, {"contact", contact["name"]}, {"components", {"force", "friction", "deflection"}}});
  state.notes.push_back("Outputs: every segment's attitude, angular velocity and acceleration (segment axes), position, velocity and acceleration (g), every joint's force and torque and every contact's force: the quantities of CVS-IV's time-zero printout (cvs show --time-zero).");
  // Every other filled line is reported, so that nothing is dropped silently.
  for (int i = 0; i < printed.size(); ++i)
    if (!printed.is_blank(i) && !printed.was_read(i)) printed.report(i, "not a card of the printed layout this importer reads");
  imported.notices = printed.notices();
  std::stable_sort(imported.notices.begin(), imported.notices.end(), [](const DeckNotice& a, const DeckNotice& b) { return a.line < b.line; });
  for (const std::string& note : state.notes) json["notes"].push_back(note);
  for (const DeckNotice& notice : imported.notices)
    json["notes"].push_back("Not imported, line " + std::to_string(notice.line) + " column " + std::to_string(notice.column) + " (" + notice.text + "): " + notice.reason + ".");
  return imported;
}

} // namespace cvs
