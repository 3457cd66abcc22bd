// The files of a case (README "Case format", "include" and "exclude"): each file read strictly
// and recorded for the input hash, its includes read depth-first, the entries it defines added or,
// by name, patched (RFC 7386 merge patches that keep each value's file and units), and included
// entries excluded. What comes out is every named entry with the layers of the files that wrote it.
#pragma once

#include "pipeline/case/loaded_case.hpp"
#include "pipeline/json/json_reader.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace cvs {

// A named entry (segment, joint, plane, contact or function) with the layers of every file that
// wrote it (bottom first): the defining file, then each including file that patched it.
struct NamedEntry {
  std::string name;
  std::vector<JsonLayer> layers;
  bool keyed = false; // named by its key in an object ("functions"), not by a "name" member
  JsonObject object() const { return JsonObject(layers); }
  JsonValue value() const { return JsonValue(layers); }
  // Where the entry's name was first written, for "defined twice" errors.
  JsonValue name_value() const {
    const JsonLayer& defining = layers.front();
    if (keyed) return JsonValue({{defining.value, defining.file, defining.pointer, false}});
    return JsonValue({{&(*defining.value)["name"], defining.file, child_pointer(defining.pointer, "name"), false}});
  }
};

struct FileEntries {
  std::vector<NamedEntry> segments;
  std::vector<NamedEntry> joints;
  std::vector<NamedEntry> planes;
  std::vector<NamedEntry> contacts;
  std::vector<NamedEntry> functions;
};

// A file's whole document, as a value in that file.
JsonValue root_of(const std::shared_ptr<JsonFile>& file);

// Reads the case and its includes, recording each file in `loaded` (files_read, sha256_input) and
// each warning of an exclusion in loaded.warnings; keeps every document alive while the entries'
// layers point into it.
class CaseFiles {
 public:
  explicit CaseFiles(LoadedCase& loaded) : loaded_(loaded) {}
  // `path`'s text is `text`, not the file's on disk (a variant of a case: pipeline/study).
  CaseFiles(LoadedCase& loaded, std::filesystem::path path, std::string text)
      : loaded_(loaded), given_path_(std::move(path)), given_text_(std::move(text)), has_given_(true) {}

  // Reads and parses one file, recording its bytes for the input hash.
  std::shared_ptr<JsonFile> read(const std::filesystem::path& path, const JsonValue* included_from);

  // The segments and joints a file defines, its includes first; sets the file's units.
  FileEntries entries(const std::shared_ptr<JsonFile>& file, bool is_case);

 private:
  // Drops included segments, joints, planes and contacts by name; joints and contacts left
  // hanging by a dropped segment (or plane) go too, with a warning. Functions stay: unused ones
  // are harmless.
  void exclude(FileEntries& included, const JsonValue& names);

  LoadedCase& loaded_;
  std::vector<std::filesystem::path> include_stack_;
  std::vector<std::shared_ptr<JsonFile>> files_; // keeps every document alive while layers point into it
  std::filesystem::path given_path_;
  std::string given_text_;
  bool has_given_ = false;
};

} // namespace cvs
