#include "pipeline/json/json_reader.hpp"

#include "core/rotation.hpp"
#include "pipeline/joined_names.hpp"

#include <algorithm>
#include <set>

namespace cvs {

std::string child_pointer(const std::string& pointer, const std::string& token) {
  std::string escaped;
  for (char c : token) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer + "/" + escaped;
}

namespace {

// Position of the parser inside nested containers, to name a duplicate key by its pointer.
struct ParseFrame {
  bool is_array = false;
  std::size_t next_index = 0;
  std::string token;
  std::set<std::string> keys;
  std::string current_key;
};

std::string pointer_of(const std::vector<ParseFrame>& frames) {
  std::string pointer;
  for (std::size_t i = 1; i < frames.size(); ++i) pointer = child_pointer(pointer, frames[i].token);
  return pointer;
}

} // namespace

json parse_json_text(const std::string& text, const std::filesystem::path& file) {
  std::vector<ParseFrame> frames;
  // Token of the next value inside the innermost container.
  auto next_token = [&frames]() -> std::string {
    if (frames.empty()) return "";
    ParseFrame& top = frames.back();
    return top.is_array ? std::to_string(top.next_index++) : top.current_key;
  };
  json::parser_callback_t watch_keys = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        ParseFrame frame;
        frame.is_array = event == json::parse_event_t::array_start;
        frame.token = next_token();
        frames.push_back(std::move(frame));
        break;
      }
      case json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        if (!frames.back().keys.insert(key).second)
          throw CaseError(file, child_pointer(pointer_of(frames), key), "duplicate key");
        frames.back().current_key = key;
        break;
      }
      case json::parse_event_t::value:
        if (!frames.empty() && frames.back().is_array) ++frames.back().next_index;
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        break;
    }
    return true;
  };
  try {
    return json::parse(text, watch_keys);
  } catch (const json::parse_error& error) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: ...".
    std::string message = error.what();
    const auto bracket = message.find("] ");
    if (message.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) message = message.substr(bracket + 2);
    throw CaseError(file, "", "invalid JSON: " + message + " (byte " + std::to_string(error.byte) + ")");
  }
}

// ---- JsonValue --------------------------------------------------------------------------------

JsonValue::JsonValue(std::vector<JsonLayer> layers) : layers_(std::move(layers)) {}

void JsonValue::fail(const std::string& message) const { throw CaseError(file(), pointer(), message); }

double JsonValue::number() const {
  if (!raw().is_number()) fail("expected a number");
  return raw().get<double>();
}

double JsonValue::quantity(Dimension dimension) const { return number() * units().factor(dimension); }

bool JsonValue::boolean() const {
  if (!raw().is_boolean()) fail("expected true or false");
  return raw().get<bool>();
}

std::string JsonValue::text() const {
  if (!raw().is_string()) fail("expected a string");
  return raw().get<std::string>();
}

std::string JsonValue::choice(const std::vector<std::string>& allowed) const {
  const std::string value = text();
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    fail("unknown value \"" + value + "\"; expected one of: " + joined(allowed));
  return value;
}

Vec3 JsonValue::vector(Dimension dimension) const {
  if (!raw().is_array() || raw().size() != 3) fail("expected an array of 3 numbers");
  const auto items = elements();
  return Vec3(items[0].quantity(dimension), items[1].quantity(dimension), items[2].quantity(dimension));
}

std::array<bool, 3> JsonValue::booleans() const {
  if (!raw().is_array() || raw().size() != 3) fail("expected an array of 3 booleans");
  const auto items = elements();
  return {items[0].boolean(), items[1].boolean(), items[2].boolean()};
}

std::vector<double> JsonValue::numbers(Dimension dimension) const {
  std::vector<double> values;
  for (const auto& item : elements()) values.push_back(item.quantity(dimension));
  return values;
}

std::vector<std::string> JsonValue::texts() const {
  std::vector<std::string> values;
  for (const auto& item : elements()) values.push_back(item.text());
  return values;
}

void JsonValue::check_notes() const {
  if (raw().is_string()) return;
  if (!raw().is_array()) fail("expected a string or an array of strings");
  for (const auto& item : elements()) item.text();
}

std::vector<JsonValue> JsonValue::elements() const {
  if (!raw().is_array()) fail("expected an array");
  std::vector<JsonValue> items;
  const JsonLayer& top = layers_.back();
  for (std::size_t i = 0; i < raw().size(); ++i)
    items.emplace_back(std::vector<JsonLayer>{{&raw()[i], top.file, child_pointer(top.pointer, std::to_string(i)),
                                               top.is_patch}});
  return items;
}

JsonObject JsonValue::object() const {
  if (!raw().is_object()) fail("expected an object");
  return JsonObject(layers_);
}

// ---- JsonObject -------------------------------------------------------------------------------

JsonObject::JsonObject(std::vector<JsonLayer> layers) : layers_(std::move(layers)) {}

void JsonObject::fail(const std::string& message) const { throw CaseError(file(), pointer(), message); }

std::optional<JsonValue> JsonObject::find(const std::string& key) const {
  // The topmost layer that mentions the key decides (RFC 7386: later patches win).
  int top = static_cast<int>(layers_.size()) - 1;
  while (top >= 0 && !layers_[top].value->contains(key)) --top;
  if (top < 0) return std::nullopt;
  const JsonLayer& owner = layers_[top];
  const json& value = (*owner.value)[key];
  // A null in a patch deletes the member; in a plain file it is a value (and a type error later).
  if (value.is_null() && owner.is_patch) return std::nullopt;
  auto layer_of = [&key](const JsonLayer& layer) {
    return JsonLayer{&(*layer.value)[key], layer.file, child_pointer(layer.pointer, key), layer.is_patch};
  };
  if (!value.is_object()) return JsonValue({layer_of(owner)});
  // An object patch merges into the object below it; a non-object below starts it afresh.
  std::vector<JsonLayer> stack{layer_of(owner)};
  for (int below = top - 1; below >= 0; --below) {
    if (!layers_[below].value->contains(key)) continue;
    if (!(*layers_[below].value)[key].is_object()) break;
    stack.insert(stack.begin(), layer_of(layers_[below]));
  }
  return JsonValue(std::move(stack));
}

std::vector<std::string> JsonObject::keys() const {
  std::set<std::string> names;
  for (const auto& layer : layers_)
    for (const auto& item : layer.value->items()) names.insert(item.key());
  std::vector<std::string> present;
  for (const auto& name : names)
    if (has(name)) present.push_back(name);
  return present;
}

void JsonObject::allow_only(const std::vector<std::string>& allowed) const {
  for (const auto& key : keys())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      find(key)->fail("unknown key; allowed here: " + joined(allowed));
}

JsonValue JsonObject::at(const std::string& key) const {
  auto value = find(key);
  if (!value) fail("missing required field \"" + key + "\"");
  return *value;
}

double JsonObject::quantity(const std::string& key, Dimension dimension) const { return at(key).quantity(dimension); }

double JsonObject::quantity_or(const std::string& key, Dimension dimension, double fallback) const {
  auto value = find(key);
  return value ? value->quantity(dimension) : fallback;
}

Vec3 JsonObject::vector(const std::string& key, Dimension dimension) const { return at(key).vector(dimension); }

Vec3 JsonObject::vector_or(const std::string& key, Dimension dimension, const Vec3& fallback) const {
  auto value = find(key);
  return value ? value->vector(dimension) : fallback;
}

std::string JsonObject::text(const std::string& key) const { return at(key).text(); }

std::string JsonObject::text_or(const std::string& key, const std::string& fallback) const {
  auto value = find(key);
  return value ? value->text() : fallback;
}

bool JsonObject::boolean_or(const std::string& key, bool fallback) const {
  auto value = find(key);
  return value ? value->boolean() : fallback;
}

Mat3 JsonObject::ypr_or_identity(const std::string& key) const {
  auto value = find(key);
  return value ? ypr_matrix(value->vector(Dimension::angle)) : Mat3::Identity();
}

} // namespace cvs
