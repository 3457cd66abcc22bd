// What the readers of the case's sections share: the reserved name of the reference frame, the
// text of their messages, and the fields several sections read alike.
#pragma once

#include "core/model.hpp"
#include "pipeline/json/json_reader.hpp"
#include "pipeline/joined_names.hpp"
#include "pipeline/units/units.hpp"

#include <string>
#include <vector>

namespace cvs {

// The frame that joints and outputs may name besides the segments; no segment may take its name.
inline const std::string reference_name = "reference";

std::string in_quotes(const std::string& text);
// A value as an error message prints it: six significant digits ("0.0125", "1e-06").
std::string number_text(double value);

// Rejects the first key not in `keys` (which lists "notes" where notes are allowed) and checks
// the "notes", kept for people.
void check_keys_and_notes(const JsonObject& object, const std::vector<std::string>& keys);

// An optional number >= 0, in SI; `fallback` when absent.
double non_negative_or(const JsonObject& object, const std::string& key, Dimension dimension, double fallback);
// A required [x, y, z] of positive numbers, in SI.
Vec3 positive_vector(const JsonObject& object, const std::string& key, Dimension dimension);
// A direction: a non-zero vector, normalized.
Vec3 read_direction(const JsonValue& value);

// The index of the segment of that name, or -1.
int find_segment(const Model& model, const std::string& name);
// The index of the segment a value names; an unknown name is an error.
int read_segment_name(const JsonValue& value, const Model& model);

} // namespace cvs
