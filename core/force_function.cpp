#include "core/force_function.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace cvs {

namespace {

// Index k >= 1 of the table segment (x[k-1], x[k]] holding `at`; x.size() when `at` lies above
// the last point. Below x[1] it is the first segment, extrapolated downward (ATB EVALFD_TABLE:
// the first point with x >= the abscissa, searched from the second point).
std::size_t table_segment(const std::vector<double>& x, double at) {
  return static_cast<std::size_t>(std::lower_bound(x.begin() + 1, x.end(), at) - x.begin());
}

double table_value(const FunctionPart& part, double at) {
  const std::size_t k = table_segment(part.x, at);
  if (k == part.x.size()) return part.y.back(); // hold the last value above the table (EVALFD_TABLE)
  const double x0 = part.x[k - 1], x1 = part.x[k];
  // Linear interpolation, the same formula extrapolating the first segment (EVALFD_TABLE).
  return ((at - x0) * part.y[k] + (x1 - at) * part.y[k - 1]) / (x1 - x0);
}

double table_slope(const FunctionPart& part, double at) {
  const std::size_t k = table_segment(part.x, at);
  if (k == part.x.size()) return 0.0; // held value: flat
  return (part.y[k] - part.y[k - 1]) / (part.x[k] - part.x[k - 1]);
}

double polynomial_value(const std::array<double, 6>& c, double at) {
  double value = c[5];
  for (int i = 4; i >= 0; --i) value = value * at + c[static_cast<std::size_t>(i)];
  return value;
}

double polynomial_slope(const std::array<double, 6>& c, double at) {
  double value = 5.0 * c[5];
  for (int i = 4; i >= 1; --i) value = value * at + i * c[static_cast<std::size_t>(i)];
  return value;
}

// Antiderivative sum c_i x^(i+1)/(i+1), zero at x = 0 (ATB EVALFD_INTEGRAL uses the same form).
double polynomial_primitive(const std::array<double, 6>& c, double at) {
  double value = c[5] / 6.0;
  for (int i = 4; i >= 0; --i) value = value * at + c[static_cast<std::size_t>(i)] / (i + 1.0);
  return value * at;
}

double part_value(const FunctionPart& part, double at) {
  switch (part.kind) {
  case FunctionPart::Kind::constant: return part.value;
  case FunctionPart::Kind::polynomial: return polynomial_value(part.coefficients, at);
  case FunctionPart::Kind::table: return table_value(part, at);
  }
  return 0.0;
}

double part_slope(const FunctionPart& part, double at) {
  switch (part.kind) {
  case FunctionPart::Kind::constant: return 0.0;
  case FunctionPart::Kind::polynomial: return polynomial_slope(part.coefficients, at);
  case FunctionPart::Kind::table: return table_slope(part, at);
  }
  return 0.0;
}

// Exact integral of one part's own formula over [a, b], a <= b.
double part_integral(const FunctionPart& part, double a, double b) {
  switch (part.kind) {
  case FunctionPart::Kind::constant: return part.value * (b - a);
  case FunctionPart::Kind::polynomial:
    return polynomial_primitive(part.coefficients, b) - polynomial_primitive(part.coefficients, a);
  case FunctionPart::Kind::table: {
    // The table is continuous and linear between its points (and beyond them): trapezoids
    // between consecutive break points are exact.
    double sum = 0.0, left = a, left_value = table_value(part, a);
    for (std::size_t k = table_segment(part.x, a); k < part.x.size() && part.x[k] < b; ++k) {
      if (part.x[k] <= left) continue;
      const double right_value = part.y[k];
      sum += 0.5 * (left_value + right_value) * (part.x[k] - left);
      left = part.x[k];
      left_value = right_value;
    }
    return sum + 0.5 * (left_value + table_value(part, b)) * (b - left);
  }
  }
  return 0.0;
}

// The part holding x: the first whose end is >= x; nullptr above the last end.
const FunctionPart* part_at(const ForceFunction& function, double x) {
  for (const FunctionPart& part : function.parts)
    if (x <= part.end) return &part;
  return nullptr;
}

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("force function: " + message);
}

} // namespace

void validate(const ForceFunction& function) {
  require(std::isfinite(function.start), "start (D0) is not finite");
  require(!function.parts.empty(), "no parts");
  double previous_end = -std::numeric_limits<double>::infinity();
  for (const FunctionPart& part : function.parts) {
    require(!std::isnan(part.end) && part.end > previous_end, "part ends must increase");
    previous_end = part.end;
    switch (part.kind) {
    case FunctionPart::Kind::constant: require(std::isfinite(part.value), "constant is not finite"); break;
    case FunctionPart::Kind::polynomial:
      for (double c : part.coefficients) require(std::isfinite(c), "polynomial coefficient is not finite");
      break;
    case FunctionPart::Kind::table:
      require(part.x.size() >= 2, "a table needs at least two points");
      require(part.x.size() == part.y.size(), "table x and y differ in length");
      for (std::size_t i = 0; i < part.x.size(); ++i) {
        require(std::isfinite(part.x[i]) && std::isfinite(part.y[i]), "table value is not finite");
        if (i > 0) require(part.x[i] > part.x[i - 1], "table x must increase strictly");
      }
      break;
    }
  }
  // Above the last end the value at that end is held, so a last polynomial part must end.
  const FunctionPart& last = function.parts.back();
  require(last.kind != FunctionPart::Kind::polynomial || std::isfinite(last.end),
          "a polynomial part needs a finite end");
}

ForceFunction constant_function(double value) {
  FunctionPart part;
  part.kind = FunctionPart::Kind::constant;
  part.value = value;
  ForceFunction function;
  function.parts.push_back(std::move(part));
  validate(function);
  return function;
}

FunctionPart table_part(std::vector<double> x, std::vector<double> y, double end) {
  FunctionPart part;
  part.kind = FunctionPart::Kind::table;
  part.x = std::move(x);
  part.y = std::move(y);
  part.end = end;
  return part;
}

FunctionPart polynomial_part(const std::array<double, 6>& coefficients, double end) {
  FunctionPart part;
  part.kind = FunctionPart::Kind::polynomial;
  part.coefficients = coefficients;
  part.end = end;
  return part;
}

ForceFunction table_function(std::vector<double> x, std::vector<double> y) {
  require(!x.empty(), "empty table");
  ForceFunction function;
  function.start = x.front();
  const double end = x.back();
  function.parts.push_back(table_part(std::move(x), std::move(y), end));
  validate(function);
  return function;
}

ForceFunction polynomial_function(const std::array<double, 6>& coefficients, double start, double end) {
  ForceFunction function;
  function.start = start;
  function.parts.push_back(polynomial_part(coefficients, end));
  validate(function);
  require(end > start, "polynomial end must exceed its start");
  return function;
}

double evaluate(const ForceFunction& function, double x) {
  if (const FunctionPart* part = part_at(function, x)) return part_value(*part, x);
  // Above the last part: the value at its end is held (as EVALFD_TABLE holds a table's last
  // value, and EVALFD_INTEGRAL continues every kind of part with its end value).
  const FunctionPart& last = function.parts.back();
  return part_value(last, last.end);
}

double slope(const ForceFunction& function, double x) {
  if (const FunctionPart* part = part_at(function, x)) return part_slope(*part, x);
  return 0.0; // held end value
}

double integral(const ForceFunction& function, double from, double to) {
  if (to < from) return -integral(function, to, from);
  double sum = 0.0;
  double lower = -std::numeric_limits<double>::infinity();
  for (const FunctionPart& part : function.parts) {
    const double a = std::max(from, lower), b = std::min(to, part.end);
    if (b > a) sum += part_integral(part, a, b);
    lower = part.end;
  }
  // Beyond the last end the integral continues with the end value (EVALFD_INTEGRAL).
  if (to > lower) sum += evaluate(function, lower) * (to - std::max(from, lower));
  return sum;
}

} // namespace cvs
