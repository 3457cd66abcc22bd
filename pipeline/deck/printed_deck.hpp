// A deck as CVS-IV printed it (the report's Appendices B and C): its lines, each cut into
// whitespace-separated tokens with their columns, and a record of which lines an import has
// read, so that every line is either read into the case or reported with its reason.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cvs {

struct DeckToken {
  std::string text;
  int column = 1; // 1-based, in characters (a tab counts one)
};

struct DeckLine {
  int number = 1; // 1-based line of the deck file
  std::string text;
  std::vector<DeckToken> tokens;
};

// A line of the deck the import did not bring into the case, and why.
struct DeckNotice {
  int line = 1;
  int column = 1;
  std::string text;   // the line, trimmed
  std::string reason;
};

// A damaged card: "<file>:<line>:<column>: <what was expected>".
class DeckError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class PrintedDeck {
public:
  PrintedDeck(std::string_view text, std::string file_name);

  const std::string& file_name() const { return file_name_; }
  int size() const { return static_cast<int>(lines_.size()); }
  const DeckLine& line(int index) const { return lines_[index]; }
  bool is_blank(int index) const { return lines_[index].tokens.empty(); }
  // The next line at or after `index` that is not blank; size() if none.
  int next_filled(int index) const;
  // Whether the line's text, in upper case with single spaces, starts with `prefix` (upper case).
  bool starts_with(int index, std::string_view prefix) const;
  // The line's text in upper case with single spaces.
  std::string normalized(int index) const;

  // Marks the line read, as part of `card`.
  void read(int index, const std::string& card);
  bool was_read(int index) const { return !read_as_[index].empty(); }
  const std::string& read_as(int index) const { return read_as_[index]; }
  void report(int index, const std::string& reason, int token = 0);
  const std::vector<DeckNotice>& notices() const { return notices_; }

  // Token `token` of a line as a number, or the error naming the line, column and `what`.
  double number(int index, std::size_t token, const std::string& what) const;
  long integer(int index, std::size_t token, const std::string& what) const;
  // Every token from `first` on as numbers; fails unless there are at least `count`.
  std::vector<double> numbers(int index, std::size_t first, std::size_t count, const std::string& what) const;
  // Digits matched in a line's text (a count, a code run together) as a number, or the error
  // when they do not fit one.
  long digits(int index, const std::string& text, const std::string& what) const;
  [[noreturn]] void fail(int index, std::size_t token, const std::string& message) const;

private:
  // Token `token` of a line, or the error that the line ends before it.
  const std::string& token_text(int index, std::size_t token, const std::string& what) const;

  std::string file_name_;
  std::vector<DeckLine> lines_;
  std::vector<std::string> read_as_;
  std::vector<DeckNotice> notices_;
};

} // namespace cvs
