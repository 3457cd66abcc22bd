// Text handling shared by the measured-data formats (ISO-MME, CSV): decoding files as UTF-8, else
// Windows-1252, else ISO-8859-1 (glibc's iconv), splitting lines, strict number parsing, round-trip number formatting and
// atomic file writes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cvs {

// True if `bytes` is well-formed UTF-8 (no overlongs, surrogates or code points above U+10FFFF).
bool is_valid_utf8(std::string_view bytes);

// Text decoded to UTF-8, and the encoding it was read in.
struct DecodedText {
  std::string text;
  std::string encoding; // "UTF-8", "UTF-8 with BOM", "Windows-1252" or "ISO-8859-1"
};

// Bytes as UTF-8: kept as they are when they are valid UTF-8 (a BOM dropped); else read as
// Windows-1252, the usual encoding of text written on Windows (0x80-0x9F are € ‚ „ “ ” … – — ...),
// as other ISO-MME tools do; else, where a byte is one Windows-1252 leaves undefined (0x81, 0x8D,
// 0x8F, 0x90, 0x9D), as ISO-8859-1, where every byte is a character.
DecodedText decode_text(std::string_view bytes);

// A file's text decoded so. Throws MeasuredDataError "<file>: file: cannot read it (...)" for a
// file missing or unreadable.
DecodedText read_text_decoded(const std::filesystem::path& file);
std::string read_text_as_utf8(const std::filesystem::path& file);

// Lines of a text without their terminators ("\n", "\r\n" or "\r"); no empty last line for a final newline.
std::vector<std::string> split_lines(const std::string& text);

// `text` without leading and trailing blanks (space, tab, CR, LF).
std::string_view trim_blanks(std::string_view text);

// The whole of `text` (blanks around it ignored) as a decimal number, e.g. "-6.77455E-4", "+1", "3.";
// nullopt if anything else is there. "nan" and "inf" are not numbers here.
std::optional<double> parse_decimal(std::string_view text);

// The shortest text that reads back as exactly `value` (finite values; "nan", "inf" otherwise).
std::string format_decimal(double value);


} // namespace cvs
