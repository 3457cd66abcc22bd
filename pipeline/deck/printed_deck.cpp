#include "pipeline/deck/printed_deck.hpp"

#include "pipeline/deck/fortran_number.hpp"

#include <cctype>

namespace cvs {

namespace {

// Characters of the longest line read (the appendices' tab-separated echoes reach about 300).
constexpr std::size_t longest_line = 2000;

// A UTF-8 continuation byte does not start a character.
bool starts_character(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

std::vector<DeckToken> tokens_of(const std::string& text) {
  std::vector<DeckToken> tokens;
  int column = 0;
  DeckToken current;
  for (char c : text) {
    if (starts_character(c)) ++column;
    if (c == ' ' || c == '\t' || c == '\r') {
      if (!current.text.empty()) tokens.push_back(current);
      current = {};
      continue;
    }
    if (current.text.empty()) current.column = column;
    current.text += c;
  }
  if (!current.text.empty()) tokens.push_back(current);
  return tokens;
}

} // namespace

PrintedDeck::PrintedDeck(std::string_view text, std::string file_name) : file_name_(std::move(file_name)) {
  std::size_t start = 0;
  int number = 1;
  while (start < text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    DeckLine line;
    line.number = number++;
    line.text = std::string(text.substr(start, end - start));
    if (!line.text.empty() && line.text.back() == '\r') line.text.pop_back();
    // A printed card is at most a line printer's 132 columns; far longer lines are no deck.
    if (line.text.size() > longest_line)
      throw DeckError(file_name_ + ":" + std::to_string(line.number) + ": a line of " + std::to_string(line.text.size()) +
                      " characters, longer than a printed deck's (" + std::to_string(longest_line) + ")");
    line.tokens = tokens_of(line.text);
    lines_.push_back(std::move(line));
    start = end + 1;
  }
  read_as_.assign(lines_.size(), {});
}

int PrintedDeck::next_filled(int index) const {
  while (index < size() && is_blank(index)) ++index;
  return index;
}

std::string PrintedDeck::normalized(int index) const {
  std::string text;
  for (const DeckToken& token : lines_[index].tokens) {
    if (!text.empty()) text += ' ';
    for (char c : token.text) text += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return text;
}

bool PrintedDeck::starts_with(int index, std::string_view prefix) const {
  return index < size() && normalized(index).rfind(prefix, 0) == 0;
}

void PrintedDeck::read(int index, const std::string& card) { read_as_[index] = card; }

void PrintedDeck::report(int index, const std::string& reason, int token) {
  const DeckLine& line = lines_[index];
  DeckNotice notice;
  notice.line = line.number;
  notice.column = line.tokens.empty() ? 1 : line.tokens[std::min<std::size_t>(token, line.tokens.size() - 1)].column;
  notice.text = normalized(index);
  notice.reason = reason;
  notices_.push_back(notice);
  read_as_[index] = "not imported";
}

void PrintedDeck::fail(int index, std::size_t token, const std::string& message) const {
  const DeckLine& line = lines_[index];
  const int column = line.tokens.empty() ? 1 : line.tokens[std::min(token, line.tokens.size() - 1)].column;
  throw DeckError(file_name_ + ":" + std::to_string(line.number) + ":" + std::to_string(column) + ": " + message);
}

const std::string& PrintedDeck::token_text(int index, std::size_t token, const std::string& what) const {
  const DeckLine& line = lines_[index];
  if (token >= line.tokens.size()) fail(index, token, what + ": missing (the line ends before it)");
  return line.tokens[token].text;
}

double PrintedDeck::number(int index, std::size_t token, const std::string& what) const {
  const std::string& text = token_text(index, token, what);
  const auto value = read_fortran_number(text);
  if (!value) fail(index, token, what + ": \"" + text + "\" is not a number");
  return *value;
}

long PrintedDeck::integer(int index, std::size_t token, const std::string& what) const {
  const std::string& text = token_text(index, token, what);
  const auto value = read_fortran_integer(text);
  if (!value) fail(index, token, what + ": \"" + text + "\" is not an integer");
  return *value;
}

long PrintedDeck::digits(int index, const std::string& text, const std::string& what) const {
  const auto value = read_fortran_integer(text);
  if (!value || *value > 1000000000L || *value < -1000000000L) fail(index, 0, what + ": \"" + text + "\" is not a usable number");
  return *value;
}

std::vector<double> PrintedDeck::numbers(int index, std::size_t first, std::size_t count, const std::string& what) const {
  const DeckLine& line = lines_[index];
  if (line.tokens.size() < first + count)
    fail(index, line.tokens.size(),
         what + ": expected " + std::to_string(count) + " numbers, found " +
             std::to_string(line.tokens.size() > first ? line.tokens.size() - first : 0));
  std::vector<double> values;
  for (std::size_t k = first; k < line.tokens.size(); ++k)
    values.push_back(number(index, k, what + ", field " + std::to_string(k - first + 1)));
  return values;
}

} // namespace cvs
