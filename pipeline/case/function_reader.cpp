#include "pipeline/case/function_reader.hpp"

#include "pipeline/case/case_fields.hpp"

#include <cmath>
#include <stdexcept>

namespace cvs {

namespace {

const std::vector<std::string> function_kinds{"constant", "table", "polynomial", "parts"};
const std::vector<std::string> part_kinds{"constant", "table", "polynomial"};

// The one kind key of a function object (or of one of its parts).
std::string function_kind(const JsonObject& object, const std::vector<std::string>& kinds) {
  std::vector<std::string> present, quoted;
  for (const auto& kind : kinds)
    if (object.has(kind)) {
      present.push_back(kind);
      quoted.push_back(in_quotes(kind));
    }
  if (present.size() == 1) return present.front();
  if (present.empty()) object.fail("expected a function: an object with one of " + joined(kinds));
  object.fail("give exactly one of " + joined(kinds) + " (found " + joined(quoted) + ")");
}

// One part of a function. Tables end at their last x; polynomials need an "end"; a constant
// needs one only when another part follows it.
FunctionPart read_function_part(const JsonObject& object, const std::string& kind, Dimension x, Dimension y,
                                bool in_parts, bool is_last) {
  FunctionPart part;
  if (kind == "constant") {
    part.kind = FunctionPart::Kind::constant;
    part.value = object.quantity("constant", y);
    if (in_parts) {
      if (auto end = object.find("end")) part.end = end->quantity(x);
      else if (!is_last) object.fail("a constant part followed by another part needs an \"end\"");
    }
  } else if (kind == "table") {
    part.kind = FunctionPart::Kind::table;
    const JsonValue table = object.at("table");
    const std::vector<JsonValue> points = table.elements();
    if (points.size() < 2) table.fail("expected at least 2 points [x, y]");
    for (const auto& point : points) {
      if (!point.raw().is_array() || point.raw().size() != 2) point.fail("expected a point [x, y]");
      const std::vector<JsonValue> xy = point.elements();
      const double at = xy[0].quantity(x);
      if (!part.x.empty() && !(at > part.x.back())) xy[0].fail("x must increase strictly along the table");
      part.x.push_back(at);
      part.y.push_back(xy[1].quantity(y));
    }
    part.end = part.x.back();
  } else {
    part.kind = FunctionPart::Kind::polynomial;
    const JsonValue coefficients = object.at("polynomial");
    const std::vector<JsonValue> items = coefficients.elements();
    if (items.empty() || items.size() > 6) coefficients.fail("expected 1 to 6 coefficients c0 .. c5");
    // F = sum c_i x^i: c_i is in units of y / x^i.
    for (std::size_t i = 0; i < items.size(); ++i) {
      const UnitSystem& units = items[i].units();
      part.coefficients[i] = items[i].number() * units.factor(y) / std::pow(units.factor(x), static_cast<double>(i));
    }
    part.end = object.quantity("end", x);
  }
  return part;
}

ForceFunction read_function_object(const JsonValue& value, Dimension x, Dimension y) {
  const JsonObject object = value.object();
  const std::string kind = function_kind(object, function_kinds);
  std::vector<std::string> allowed{kind, "start", "notes"};
  if (kind == "polynomial") allowed.push_back("end");
  check_keys_and_notes(object, allowed);
  ForceFunction function;
  function.start = object.quantity_or("start", x, 0.0);
  if (kind == "parts") {
    const JsonValue parts = object.at("parts");
    const std::vector<JsonValue> items = parts.elements();
    if (items.empty() || items.size() > 2) parts.fail("expected 1 or 2 parts");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const JsonObject part = items[i].object();
      const std::string part_kind = function_kind(part, part_kinds);
      std::vector<std::string> part_allowed{part_kind, "notes"};
      if (part_kind != "table") part_allowed.push_back("end");
      check_keys_and_notes(part, part_allowed);
      function.parts.push_back(read_function_part(part, part_kind, x, y, true, i + 1 == items.size()));
    }
  } else {
    function.parts.push_back(read_function_part(object, kind, x, y, false, true));
    if (kind == "polynomial" && !(function.parts[0].end > function.start))
      object.at("end").fail("expected an end beyond the start");
  }
  try {
    validate(function);
  } catch (const std::invalid_argument& error) {
    value.fail(error.what());
  }
  return function;
}

} // namespace

NamedFunctions named_functions(const std::vector<NamedEntry>& entries) {
  NamedFunctions functions;
  for (const auto& entry : entries) {
    read_function_object(entry.value(), Dimension::dimensionless, Dimension::dimensionless); // schema only
    functions.emplace(entry.name, entry.value());
  }
  return functions;
}

ForceFunction read_function(const JsonValue& value, Dimension x, Dimension y, const NamedFunctions& functions) {
  if (value.raw().is_string()) {
    const std::string name = value.text();
    const auto found = functions.find(name);
    if (found == functions.end()) value.fail("unknown function " + in_quotes(name));
    return read_function_object(found->second, x, y);
  }
  if (!value.raw().is_object()) value.fail("expected a function name or a function object");
  return read_function_object(value, x, y);
}

bool read_optional_function(const JsonObject& object, const std::string& key, Dimension x, Dimension y,
                            const NamedFunctions& functions, ForceFunction& function) {
  const auto value = object.find(key);
  if (!value) return false;
  function = read_function(*value, x, y, functions);
  return true;
}

} // namespace cvs
