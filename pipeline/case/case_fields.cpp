#include "pipeline/case/case_fields.hpp"

#include <sstream>

namespace cvs {

std::string in_quotes(const std::string& text) { return "\"" + text + "\""; }

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void check_keys_and_notes(const JsonObject& object, const std::vector<std::string>& keys) {
  object.allow_only(keys);
  if (auto notes = object.find("notes")) notes->check_notes();
}

double non_negative_or(const JsonObject& object, const std::string& key, Dimension dimension, double fallback) {
  const auto value = object.find(key);
  if (!value) return fallback;
  const double quantity = value->quantity(dimension);
  if (quantity < 0.0) value->fail("expected a number >= 0");
  return quantity;
}

Vec3 positive_vector(const JsonObject& object, const std::string& key, Dimension dimension) {
  const JsonValue value = object.at(key);
  const Vec3 vector = value.vector(dimension);
  if (!(vector.minCoeff() > 0.0)) value.fail("expected 3 positive numbers");
  return vector;
}

Vec3 read_direction(const JsonValue& value) {
  const Vec3 vector = value.vector(Dimension::dimensionless);
  if (!(vector.norm() > 0.0)) value.fail("expected a non-zero vector");
  return vector.normalized();
}

int find_segment(const Model& model, const std::string& name) {
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s)
    if (model.segments[s].name == name) return s;
  return -1;
}

int read_segment_name(const JsonValue& value, const Model& model) {
  const std::string name = value.text();
  const int segment = find_segment(model, name);
  if (segment < 0) value.fail("unknown segment " + in_quotes(name));
  return segment;
}

} // namespace cvs
