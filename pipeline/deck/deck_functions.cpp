// Cards E (the force-deflection and coefficient functions) and F.1 (the allowed contacts) of a
// printed deck.
#include "pipeline/deck/deck_sections.hpp"
#include "pipeline/deck/fortran_number.hpp"

#include <cmath>
#include <regex>

namespace cvs::deck {

namespace {

// N numbers, one per filled line from `i` on; returns the line after the last.
int column_of_numbers(PrintedDeck& deck, int i, long count, std::vector<double>& values, const std::string& what) {
  for (long n = 0; n < count; ++n) {
    i = deck.next_filled(i);
    if (i >= deck.size()) deck.fail(deck.size() - 1, 0, what + ": expected " + std::to_string(count) + " values");
    values.push_back(deck.number(i, 0, what));
    deck.read(i, "function (cards E)");
    ++i;
  }
  return i;
}

} // namespace

// "FUNCTION NO. k [title]", its NTI, D0-D4 (in a row or one per line), then "FUNCTION IS
// CONSTANT c" or "FIRST PART OF FUNCTION - N TABULAR POINTS" and the table (in pairs, or a column
// of D and a column of F(D)).
int read_function(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const std::string card = "function (cards E)";
  const int start = i;
  const long number = deck.integer(i, 2, "function card: FUNCTION NO.");
  const auto& tokens = deck.line(i).tokens;
  std::string title;
  for (std::size_t k = 3; k < tokens.size(); ++k) title += (title.empty() ? "" : " ") + tokens[k].text;
  deck.read(i++, card);
  if (title.empty()) {
    const int next = deck.next_filled(i);
    if (next < deck.size() && !deck.starts_with(next, "NTI(")) {
      title = deck.normalized(next);
      deck.read(next, card);
      i = next + 1;
    }
  }
  double d[5] = {0, 0, 0, 0, 0};
  int d_read = 0;
  std::optional<double> constant;
  std::vector<double> abscissae, values;
  int last = start;
  for (;;) {
    i = deck.next_filled(i);
    if (i >= deck.size()) break;
    const std::string line = plain_digits(deck.normalized(i));
    static const std::regex single_d(R"(^D[0-4]$)"), tabular(R"(^FIRST PART OF FUNCTION - (\d+) TABULAR POINTS)");
    std::smatch match;
    if (line.rfind("NTI(", 0) == 0 || line == "CARDS E" || line == "CARDS F" || line == "CARD E") {
      deck.read(i, card);
      last = i++;
    } else if (line == "D0 D1 D2 D3 D4") {
      deck.read(i, card);
      const int row = deck.next_filled(i + 1);
      if (row >= deck.size()) deck.fail(i, 0, "function card: the D0-D4 values are missing");
      const std::vector<double> v = deck.numbers(row, 0, 5, "function card D0-D4");
      for (int k = 0; k < 5; ++k) d[k] = v[k];
      d_read = 5;
      deck.read(row, card);
      last = row;
      i = row + 1;
    } else if (std::regex_match(line, single_d)) {
      deck.read(i, card);
      const int row = deck.next_filled(i + 1);
      if (row >= deck.size()) deck.fail(i, 0, "function card: the value of " + line + " is missing");
      d[line[1] - '0'] = deck.number(row, 0, "function card " + line);
      ++d_read;
      deck.read(row, card);
      last = row;
      i = row + 1;
    } else if (line.rfind("FUNCTION IS CONSTANT", 0) == 0) {
      constant = deck.number(i, 3, "function card: the constant");
      deck.read(i, card);
      last = i++;
      break;
    } else if (std::regex_search(line, match, tabular)) {
      const long count = deck.digits(i, match[1].str(), "function card: the number of tabular points");
      deck.read(i, card);
      int k = deck.next_filled(i + 1);
      if (k >= deck.size()) deck.fail(i, 0, "function card: the table is missing");
      const std::string header = deck.normalized(k);
      deck.read(k, card);
      if (header == "D F(D)") {
        for (long n = 0; n < count; ++n) {
          k = deck.next_filled(k + 1);
          if (k >= deck.size()) deck.fail(deck.size() - 1, 0, "function table: expected " + std::to_string(count) + " points");
          const std::vector<double> pair = deck.numbers(k, 0, 2, "function table point (D, F(D))");
          if (pair.size() != 2) deck.fail(k, 2, "function table point: expected two numbers, D and F(D)");
          abscissae.push_back(pair[0]);
          values.push_back(pair[1]);
          deck.read(k, card);
        }
        i = k + 1;
      } else if (header == "D") {
        k = column_of_numbers(deck, k + 1, count, abscissae, "function table D");
        k = deck.next_filled(k);
        if (k >= deck.size() || deck.normalized(k) != "F(D)") deck.fail(std::min(k, deck.size() - 1), 0, "function table: expected the F(D) column after the D column");
        deck.read(k, card);
        i = column_of_numbers(deck, k + 1, count, values, "function table F(D)");
      } else {
        deck.fail(k, 0, "function table: expected the header \"D F(D)\" or \"D\"");
      }
      last = i - 1;
      break;
    } else {
      break;
    }
  }
  if (!constant && abscissae.empty()) deck.fail(start, 0, "function card: neither \"FUNCTION IS CONSTANT\" nor a table follows");
  const std::string key = "function_" + std::to_string(number);
  nlohmann::ordered_json function;
  std::string meaning;
  if (constant) {
    function["constant"] = *constant;
    if (d_read && *constant != d[2]) deck.fail(start, 2, "function card: the printed constant differs from its D2");
    meaning = "the constant " + std::to_string(*constant) + " (D2)";
  } else {
    nlohmann::ordered_json table = nlohmann::ordered_json::array();
    for (std::size_t n = 0; n < abscissae.size(); ++n) {
      if (n > 0 && !(abscissae[n] > abscissae[n - 1])) deck.fail(start, 2, "function table: its D values must rise");
      table.push_back({abscissae[n], values[n]});
    }
    function["table"] = table;
    meaning = "a table of " + std::to_string(abscissae.size()) + " points";
    // D1 < 0 marks a table and prints its extent, -D1 the last D.
    if (d[1] < 0.0 && std::abs(-d[1] - abscissae.back()) > 1e-9 * std::abs(d[1]))
      deck.report(start, "function " + std::to_string(number) + ": D1 = " + std::to_string(d[1]) + " is not minus its table's last D; D1 is not imported", 2);
  }
  if (d[0] != 0.0 || d[3] != 0.0 || d[4] != 0.0)
    deck.report(start, "function " + std::to_string(number) + ": non-zero D0, D3 or D4 are not imported (the report does not say what they do in this layout)", 2);
  function["notes"] = "deck function " + std::to_string(number) + ", \"" + title + "\"";
  state.json["functions"][key] = function;
  state.functions[static_cast<int>(number)] = {static_cast<int>(number), title, key};
  state.notes.push_back("Cards E (" + line_span(deck, start, last) + "): function " + std::to_string(number) + " \"" + title + "\" to /functions/" + key + ", " + meaning + ".");
  return i;
}

// Card F.1 rows: "<plane>- <n> <name> <segment>- <n> <name> <force> <spike> <R> <G> <friction>",
// each function a number (0 or Ø for none) followed by the title it prints.
int read_contacts(ImportState& state, int i) {
  PrintedDeck& deck = state.deck;
  const std::string card = "contacts (card F.1)";
  deck.read(i++, card);
  static const std::regex numbered(R"(^(\d+)-(\d*)$)");
  const int first = deck.next_filled(i);
  int last = first;
  for (;;) {
    i = deck.next_filled(i);
    if (i >= deck.size()) break;
    const auto& tokens = deck.line(i).tokens;
    std::smatch match;
    const std::string head = plain_digits(tokens[0].text);
    if (!std::regex_match(head, match, numbered)) break;
    const long plane = deck.digits(i, match[1].str(), "contact row: the plane");
    if (plane < 1 || plane > static_cast<long>(state.plane_names.size()))
      deck.fail(i, 0, "contact row: plane " + std::to_string(plane) + " is not one of the deck's planes");
    std::size_t k = 1;
    std::string segment_code;
    for (; k < tokens.size(); ++k) {
      const std::string t = plain_digits(tokens[k].text);
      if (std::regex_match(t, match, numbered)) {
        segment_code = match[1].str();
        break;
      }
    }
    if (segment_code.empty()) deck.fail(i, tokens.size(), "contact row: expected the segment's number (\"<n>-\")");
    const std::size_t segment_token = k;
    const long segment = deck.digits(i, segment_code, "contact row: the segment");
    if (segment < 1 || segment > static_cast<long>(state.segment_names.size()))
      deck.fail(i, segment_token, "contact row: segment " + segment_code + " is not one of the deck's segments");
    // Skip the segment code's second number, then collect the function numbers.
    std::vector<int> functions;
    for (k = segment_token + 2; k < tokens.size(); ++k) {
      const auto value = read_fortran_integer(tokens[k].text);
      if (value && *value >= 0 && (*value == 0 || state.functions.count(static_cast<int>(*value)))) functions.push_back(static_cast<int>(*value));
    }
    if (functions.size() != 5)
      deck.fail(i, segment_token, "contact row: expected five function numbers (force-deflection, inertial spike, R, G, friction; 0 for none), found " + std::to_string(functions.size()));
    if (functions[0] == 0) deck.fail(i, segment_token, "contact row: the force-deflection function is 0");
    const std::string& plane_name = state.plane_names[plane - 1];
    const std::string& segment_name = state.segment_names[segment - 1];
    nlohmann::ordered_json contact{{"name", plane_name}, {"type", "ellipsoid_plane"}, {"plane", plane_name}, {"segment", segment_name},
                                   {"ellipsoid", segment_name + "_ellipsoid"}, {"force_deflection", state.functions[functions[0]].key}};
    for (const auto& contact_so_far : state.json.value("contacts", nlohmann::ordered_json::array()))
      if (contact_so_far["name"] == plane_name) contact["name"] = plane_name + "_" + key_of(segment_name);
    if (functions[2]) contact["energy_absorption"] = state.functions[functions[2]].key;
    if (functions[3]) contact["permanent_set"] = state.functions[functions[3]].key;
    if (functions[4]) contact["friction"] = state.functions[functions[4]].key;
    if (functions[1]) deck.report(i, "contact " + contact["name"].get<std::string>() + ": its inertial spike (function " + std::to_string(functions[1]) + ") is not imported", segment_token);
    else deck.read(i, card);
    state.json["contacts"].push_back(contact);
    last = i++;
  }
  if (state.json.contains("contacts"))
    state.notes.push_back("Card F.1 (" + line_span(deck, first, last) + "): " + std::to_string(state.json["contacts"].size()) +
                          " contacts to /contacts, each named after its plane: the segment's ellipsoid on the plane with its force-deflection, R, G and friction functions.");
  return i;
}

} // namespace cvs::deck
