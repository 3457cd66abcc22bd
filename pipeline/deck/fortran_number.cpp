#include "pipeline/deck/fortran_number.hpp"

#include <cctype>
#include <cstdlib>
#include <utility>

namespace cvs {

namespace {

// UTF-8 look-alikes of digits in printed and scanned decks, with the digit each stands for.
const std::pair<std::string_view, char> look_alikes[] = {
    {"\xCE\xB8", '0'},     {"\xCE\x98", '0'},     {"\xC3\x98", '0'},     {"\xC3\xB8", '0'}, // θ Θ Ø ø
    {"\xE2\x81\xB0", '0'}, {"\xC2\xB9", '1'},     {"\xC2\xB2", '2'},     {"\xC2\xB3", '3'}, // ⁰ ¹ ² ³
    {"\xE2\x81\xB4", '4'}, {"\xE2\x81\xB5", '5'}, {"\xE2\x81\xB6", '6'}, {"\xE2\x81\xB7", '7'},
    {"\xE2\x81\xB8", '8'}, {"\xE2\x81\xB9", '9'}};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The field's characters as Fortran reads them: plain digits, outer blanks dropped, inner blanks
// zeros under BZ and dropped otherwise; empty for a blank field.
std::string field_text(std::string_view field, FortranField format) {
  const std::string plain = plain_digits(field);
  const auto first = plain.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = plain.find_last_not_of(" \t");
  std::string text;
  for (std::size_t i = first; i <= last; ++i) {
    if (plain[i] == ' ' || plain[i] == '\t') {
      if (format.blanks_are_zeros) text += '0';
    } else {
      text += plain[i];
    }
  }
  return text;
}

} // namespace

std::string plain_digits(std::string_view field) {
  std::string plain;
  plain.reserve(field.size());
  for (std::size_t i = 0; i < field.size();) {
    bool replaced = false;
    for (const auto& [look_alike, digit] : look_alikes) {
      if (field.substr(i, look_alike.size()) == look_alike) {
        plain += digit;
        i += look_alike.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) plain += field[i++];
  }
  return plain;
}

std::optional<double> read_fortran_number(std::string_view field, FortranField format) {
  const std::string text = field_text(field, format);
  if (text.empty()) return 0.0;
  std::size_t i = 0;
  std::string sign;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) sign = text[i++] == '-' ? "-" : "";
  std::string whole, fraction;
  while (i < text.size() && is_digit(text[i])) whole += text[i++];
  const bool has_point = i < text.size() && text[i] == '.';
  if (has_point) {
    ++i;
    while (i < text.size() && is_digit(text[i])) fraction += text[i++];
  }
  if (whole.empty() && fraction.empty()) return std::nullopt;
  long exponent = 0;
  if (i < text.size()) {
    // E or D with an optional sign, or a sign alone, then at least one digit.
    if (text[i] == 'E' || text[i] == 'e' || text[i] == 'D' || text[i] == 'd') ++i;
    else if (text[i] != '+' && text[i] != '-') return std::nullopt;
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    if (i == text.size()) return std::nullopt;
    std::string digits;
    while (i < text.size() && is_digit(text[i])) digits += text[i++];
    if (digits.empty() || i != text.size() || digits.size() > 6) return std::nullopt;
    exponent = std::strtol(digits.c_str(), nullptr, 10) * (negative ? -1 : 1);
  }
  // Fw.d without a point: the last d digits are the fraction.
  if (!has_point && format.implied_decimals > 0) exponent -= format.implied_decimals;
  const std::string normalized = sign + (whole.empty() ? "0" : whole) + "." + fraction + "e" + std::to_string(exponent);
  return std::strtod(normalized.c_str(), nullptr);
}

std::optional<long> read_fortran_integer(std::string_view field, FortranField format) {
  const std::string text = field_text(field, format);
  if (text.empty()) return 0;
  std::size_t i = (text[0] == '+' || text[0] == '-') ? 1 : 0;
  if (i == text.size() || text.size() - i > 18) return std::nullopt;
  for (std::size_t k = i; k < text.size(); ++k)
    if (!is_digit(text[k])) return std::nullopt;
  return std::strtol(text.c_str(), nullptr, 10);
}

} // namespace cvs
