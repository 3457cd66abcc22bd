#include "pipeline/measured/measured_scalars.hpp"

#include "pipeline/json/json_reader.hpp"
#include "pipeline/measured/measured_text.hpp"
#include "pipeline/units/measured_units.hpp"

#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

namespace cvs {

std::vector<MeasuredScalar> read_measured_scalars(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_text_as_utf8(file);
  } catch (const std::runtime_error&) {
    throw CaseError(file, "", "cannot read file");
  }
  auto parsed = std::make_shared<JsonFile>();
  parsed->path = file;
  parsed->document = parse_json_text(text, file);
  const JsonValue root({JsonLayer{&parsed->document, parsed, "", false}});
  const JsonObject top = root.object();
  top.allow_only({"source", "scalars", "notes"});
  if (const auto notes = top.find("notes")) notes->check_notes();
  const JsonValue file_source = top.at("source");
  const std::string source = file_source.text();
  if (source.empty()) file_source.fail("expected a non-empty provenance text");

  std::vector<MeasuredScalar> scalars;
  std::set<std::string> names;
  for (const JsonValue& item : top.at("scalars").elements()) {
    const JsonObject object = item.object();
    object.allow_only({"name", "value", "unit", "uncertainty", "source", "notes"});
    if (const auto notes = object.find("notes")) notes->check_notes();
    MeasuredScalar scalar;
    const JsonValue name = object.at("name");
    scalar.name = name.text();
    if (scalar.name.empty()) name.fail("expected a non-empty name");
    if (!names.insert(scalar.name).second) name.fail("duplicate scalar name \"" + scalar.name + "\"");
    scalar.value = object.at("value").number();
    const JsonValue unit = object.at("unit");
    const auto known = find_measured_unit(unit.text());
    if (!known) unit.fail("unknown unit \"" + unit.text() + "\" (" + known_measured_units_text() + ")");
    scalar.unit = known->name;
    scalar.uncertainty = std::numeric_limits<double>::quiet_NaN();
    if (const auto uncertainty = object.find("uncertainty"); uncertainty && !uncertainty->raw().is_null()) {
      scalar.uncertainty = uncertainty->number();
      if (scalar.uncertainty < 0.0) uncertainty->fail("expected a number >= 0 (or null when unknown)");
    }
    scalar.source = source;
    if (const auto own_source = object.find("source")) {
      scalar.source = own_source->text();
      if (scalar.source.empty()) own_source->fail("expected a non-empty provenance text");
    }
    scalars.push_back(std::move(scalar));
  }
  return scalars;
}

} // namespace cvs
