// Numbers of Fortran's fixed-format input (the F, E and D edit descriptors of a card deck), read
// exactly: an optional sign, digits with or without a decimal point, and an exponent written
// with E or D, or with its sign alone ("1.5-3" is 1.5e-3). Without a decimal point a field of
// format Fw.d has d implied decimals ("12345" in F5.2 is 123.45); under BZ, blanks inside the
// field are zeros, otherwise they are ignored (Fortran 77, 13.5.9). Printed decks also show the
// line printer's slashed zero (θ, Ø, ø, as scanned) and digits scanned as superscripts; both read
// as the digits they stand for.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cvs {

struct FortranField {
  int implied_decimals = 0;   // d of Fw.d, used only when the field has no decimal point
  bool blanks_are_zeros = false; // BZ: blanks inside the field are zeros
};

// The field's text with printed and scanned look-alike characters made plain ASCII digits.
std::string plain_digits(std::string_view field);

// The number a field holds; nullopt if it is not one (a blank field is 0, as Fortran reads it).
// The value is the correctly rounded double of the decimal text (strtod), so "0.1" is 0.1.
std::optional<double> read_fortran_number(std::string_view field, FortranField format = {});

// The integer a field holds (I edit descriptor); nullopt if it is not an integer.
std::optional<long> read_fortran_integer(std::string_view field, FortranField format = {});

} // namespace cvs
