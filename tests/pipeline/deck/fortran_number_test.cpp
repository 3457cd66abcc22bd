// Fortran fixed-format numbers read exactly: the correctly rounded double of the decimal text
// (Fortran 77, 13.5.9: F, E and D editing, implied decimals, BZ), printed look-alike digits.
#include "pipeline/deck/fortran_number.hpp"

#include <gtest/gtest.h>

namespace cvs {
namespace fortran_number_test {

TEST(FortranNumber, DecimalTextReadsAsItsCorrectlyRoundedDouble) {
  EXPECT_EQ(read_fortran_number("0.1"), 0.1);
  EXPECT_EQ(read_fortran_number("-193.7481"), -193.7481);
  EXPECT_EQ(read_fortran_number("+72.350"), 72.35);
  EXPECT_EQ(read_fortran_number("5."), 5.0);
  EXPECT_EQ(read_fortran_number(".25"), 0.25);
}

TEST(FortranNumber, ExponentsWithEOrDOrASignAlone) {
  EXPECT_EQ(read_fortran_number("1.98036D+00"), 1.98036);
  EXPECT_EQ(read_fortran_number("3.64890D-02"), 3.64890e-2);
  EXPECT_EQ(read_fortran_number("2.5E3"), 2500.0);
  EXPECT_EQ(read_fortran_number("1.5-3"), 1.5e-3);
  EXPECT_EQ(read_fortran_number("7d1"), 70.0);
}

TEST(FortranNumber, ImpliedDecimalsApplyOnlyWithoutAPoint) {
  EXPECT_EQ(read_fortran_number("12345", {2, false}), 123.45);
  EXPECT_EQ(read_fortran_number("123.45", {3, false}), 123.45);
  EXPECT_EQ(read_fortran_number("125E1", {2, false}), 12.5);
}

TEST(FortranNumber, BlanksAreZerosUnderBzAndIgnoredOtherwise) {
  EXPECT_EQ(read_fortran_number("1 2"), 12.0);
  EXPECT_EQ(read_fortran_number("1 2", {0, true}), 102.0);
  EXPECT_EQ(read_fortran_number("  3.5  ", {0, true}), 3.5);
  EXPECT_EQ(read_fortran_number("     "), 0.0);
  EXPECT_EQ(read_fortran_integer(" 1 ", {0, true}), 1);
  EXPECT_EQ(read_fortran_integer("1 0", {0, true}), 100);
}

TEST(FortranNumber, PrintedSlashedZerosAndScannedSuperscriptsAreTheirDigits) {
  EXPECT_EQ(read_fortran_number("\xCE\xB8.\xCE\xB8"), 0.0);       // θ.θ
  EXPECT_EQ(read_fortran_number("1.\xC3\x98\xC3\x98\xC3\x98"), 1.0); // 1.ØØØ
  EXPECT_EQ(read_fortran_integer("\xC2\xB2"), 2);                 // ²
  EXPECT_EQ(read_fortran_integer("\xE2\x81\xB4"), 4);             // ⁴
}

TEST(FortranNumber, WhatIsNotANumberIsRefused) {
  EXPECT_EQ(read_fortran_number("72.3S0"), std::nullopt);
  EXPECT_EQ(read_fortran_number("1.0E"), std::nullopt);
  EXPECT_EQ(read_fortran_number("E5"), std::nullopt);
  EXPECT_EQ(read_fortran_number("-"), std::nullopt);
  EXPECT_EQ(read_fortran_number("PEND"), std::nullopt);
  EXPECT_EQ(read_fortran_integer("0.010"), std::nullopt);
  EXPECT_EQ(read_fortran_integer("1-"), std::nullopt);
}

} // namespace fortran_number_test
} // namespace cvs
