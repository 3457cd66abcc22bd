// Text handling shared by the measured-data formats (ISO-MME, CSV): decoding files as UTF-8 with
// an ISO-8859-1 fallback, splitting lines, strict number parsing, round-trip number formatting and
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

// ISO-8859-1 bytes re-encoded as UTF-8 (each byte is the code point of the same value).
std::string latin1_to_utf8(std::string_view bytes);

// A file's text as UTF-8: kept as is when it is valid UTF-8 (a BOM is dropped), else read as
// ISO-8859-1 and converted. Throws MeasuredDataError "<file>: file: cannot read it (...)" for a file
// missing or unreadable.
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
