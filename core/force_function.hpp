// A CVS function of one variable (report cards E; ATB INPUT_FUNCTIONS, EVALFD, EVALFD_TABLE,
// EVALFD_INTEGRAL): force-deflection, R, G, friction and inertial-spike functions of contacts.
// The functions are unit-agnostic: the loader converts their arguments and values to SI.
#pragma once

#include <array>
#include <limits>
#include <vector>

namespace cvs {

// One part of a function, valid for arguments up to `end` (and above the previous part's end).
// Card E.2 encodes it in the sign of D1/D2 (0: constant D2 / absent, > 0: polynomial, < 0: table
// to |D|); the engine keeps the decoded form.
struct FunctionPart {
  enum class Kind { constant, polynomial, table };
  Kind kind = Kind::constant;
  double value = 0.0;                      // constant: the value at every argument
  std::array<double, 6> coefficients{};    // polynomial: F = sum c_i x^i (card E.3), x itself
  std::vector<double> x, y;                // table: points, x strictly increasing (card E.4)
  double end = std::numeric_limits<double>::infinity(); // last argument of this part
};

// A function of one variable: parts[0] covers arguments up to parts[0].end (and, extended,
// below the start), parts[i] covers (parts[i-1].end, parts[i].end]; above the last end the
// value at that end is held. CVS uses one or two parts.
struct ForceFunction {
  double start = 0.0;              // D0: where the function starts (AREA and the G factor use it)
  std::vector<FunctionPart> parts; // one or two in a CVS deck
};

// Throws std::invalid_argument unless the function has parts with increasing ends, tables of
// at least two points with strictly increasing x and matching sizes, and finite numbers.
void validate(const ForceFunction& function);

// The constant c at every argument (card E.2 with D1 = 0: "FUNCTION IS CONSTANT").
ForceFunction constant_function(double value);

// A table of (x, y) points, one part ending at the last x; the start D0 is x.front() (set
// `start` afterwards for another D0). Throws std::invalid_argument on a bad table.
ForceFunction table_function(std::vector<double> x, std::vector<double> y);

// A 5th-degree polynomial sum c_i x^i starting at D0 = start and ending at `end` (D1 > 0).
ForceFunction polynomial_function(const std::array<double, 6>& coefficients, double start, double end);

// Parts for building two-part functions (card E.2 D2 != 0): push_back onto `parts`.
FunctionPart table_part(std::vector<double> x, std::vector<double> y, double end);
FunctionPart polynomial_part(const std::array<double, 6>& coefficients, double end);

// Value at x. Allocation-free: safe inside the integrator's right-hand side.
double evaluate(const ForceFunction& function, double x);

// dF/dx at x; at a table point it is the slope of the segment ending there (ATB EVALFD_TABLE
// takes the first point with x <= its abscissa), 0 where the value is held.
double slope(const ForceFunction& function, double x);

// Exact integral of evaluate() from `from` to `to` (negative when to < from).
double integral(const ForceFunction& function, double from, double to);

} // namespace cvs
