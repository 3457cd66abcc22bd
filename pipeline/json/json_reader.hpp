// Strict reading of case JSON: typed access that converts to SI with the units of the file a
// value comes from, and errors that name that file and the value's JSON pointer.
//
// A value may be seen through a stack of RFC 7386 merge patches (an included file's entry,
// patched by the including files): each leaf or array comes from the topmost file that sets it,
// so it keeps that file's units and location, exactly as if nlohmann's merge_patch had been
// applied but without losing where each value was written.
#pragma once

#include "core/model.hpp"
#include "pipeline/json/case_error.hpp"
#include "pipeline/units/units.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cvs {

using json = nlohmann::json;

// One parsed file: its path (as shown in errors), its JSON and the units it declares.
struct JsonFile {
  std::filesystem::path path;
  json document;
  UnitSystem units;
};

// Parses JSON text strictly: syntax errors and duplicate keys raise CaseError with their position.
json parse_json_text(const std::string& text, const std::filesystem::path& file);

// One file's contribution to a value: the JSON there and its pointer in that file.
struct JsonLayer {
  const json* value = nullptr;
  std::shared_ptr<const JsonFile> file;
  std::string pointer;
  bool is_patch = false; // true when this file patches an entry of a file it includes
};

// Appends a key or index token to a JSON pointer, escaping '~' and '/'.
std::string child_pointer(const std::string& pointer, const std::string& token);

class JsonObject;

// A JSON value with its origin. Objects may have several layers (bottom first); other values one.
class JsonValue {
 public:
  explicit JsonValue(std::vector<JsonLayer> layers);

  const json& raw() const { return *layers_.back().value; }
  const std::string& pointer() const { return layers_.back().pointer; }
  const std::filesystem::path& file() const { return layers_.back().file->path; }
  const UnitSystem& units() const { return layers_.back().file->units; }
  const std::vector<JsonLayer>& layers() const { return layers_; }

  [[noreturn]] void fail(const std::string& message) const;

  double number() const;
  // A number in the file's units of `dimension`, returned in SI.
  double quantity(Dimension dimension) const;
  bool boolean() const;
  std::string text() const;
  // One of `allowed`, else an error listing them.
  std::string choice(const std::vector<std::string>& allowed) const;
  // An array of exactly three numbers, in SI.
  Vec3 vector(Dimension dimension) const;
  // An array of exactly three booleans.
  std::array<bool, 3> booleans() const;
  // An array of numbers of any length, in SI.
  std::vector<double> numbers(Dimension dimension) const;
  std::vector<std::string> texts() const;
  // "notes": a string or an array of strings (kept for people, not used).
  void check_notes() const;
  std::vector<JsonValue> elements() const;
  JsonObject object() const;

 private:
  std::vector<JsonLayer> layers_;
};

// A JSON object, possibly merged from several layers.
class JsonObject {
 public:
  explicit JsonObject(std::vector<JsonLayer> layers);

  const std::string& pointer() const { return layers_.back().pointer; }
  const std::filesystem::path& file() const { return layers_.back().file->path; }
  const UnitSystem& units() const { return layers_.back().file->units; }
  [[noreturn]] void fail(const std::string& message) const;

  // Every key of the merged object (keys deleted by a null patch excluded).
  std::vector<std::string> keys() const;
  // Rejects the first key not in `allowed`, listing the allowed ones.
  void allow_only(const std::vector<std::string>& allowed) const;
  bool has(const std::string& key) const { return find(key).has_value(); }
  std::optional<JsonValue> find(const std::string& key) const;
  // A required member: missing raises "missing required field".
  JsonValue at(const std::string& key) const;

  // Shorthands for common members; the *_or forms return `fallback` (SI) when absent.
  double quantity(const std::string& key, Dimension dimension) const;
  double quantity_or(const std::string& key, Dimension dimension, double fallback) const;
  Vec3 vector(const std::string& key, Dimension dimension) const;
  Vec3 vector_or(const std::string& key, Dimension dimension, const Vec3& fallback) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // The attitude matrix of a yaw, pitch, roll member (angles in the file's units); identity if absent.
  Mat3 ypr_or_identity(const std::string& key) const;

 private:
  std::vector<JsonLayer> layers_;
};

} // namespace cvs
