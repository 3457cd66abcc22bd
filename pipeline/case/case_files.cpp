#include "pipeline/case/case_files.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace cvs {

namespace {

using Path = std::filesystem::path;

// Top-level keys of a case, and the subset an included (model) file may use.
const std::vector<std::string> case_keys{"name",     "description", "notes",         "units",   "include",
                                         "exclude",  "gravity",     "segments",      "joints",  "planes",
                                         "functions", "contacts",   "initial_state", "vehicle", "solver",
                                         "outputs",  "scalars",     "comparisons",   "scalar_comparisons",
                                         "injury",   "effects",     "airbags",       "harnesses",
                                         "standard_belts", "seating", "prescribed_motions", "plots", "diagnosis"};
const std::vector<std::string> model_file_keys{"name",     "description", "notes",  "units",     "include",
                                               "exclude",  "segments",    "joints", "planes",    "functions",
                                               "contacts"};

UnitSystem read_units(const JsonValue& value) {
  const JsonObject units = value.object();
  units.allow_only({"length", "force", "time", "angle"});
  UnitSystem system;
  const std::vector<std::pair<std::string, Dimension>> bases{
      {"length", Dimension::length}, {"force", Dimension::force}, {"time", Dimension::time}, {"angle", Dimension::angle}};
  std::vector<std::string> names;
  for (const auto& [key, dimension] : bases) {
    const JsonValue name = units.at(key);
    try {
      base_unit_factor(dimension, name.text());
    } catch (const std::invalid_argument& error) {
      name.fail(error.what());
    }
    names.push_back(name.text());
  }
  return make_unit_system(names[0], names[1], names[2], names[3]);
}

// The merged "parent" or "child" of a joint entry (or "segment", "plane" of a contact), if it is a
// string (checked properly later).
std::string end_name(const NamedEntry& entry, const std::string& key) {
  const auto value = entry.object().find(key);
  return value && value->raw().is_string() ? value->raw().get<std::string>() : std::string();
}

// Appends the entries of one included file; a name another included file defines is an error.
void append_unique(std::vector<NamedEntry>& into, std::vector<NamedEntry> more, const std::string& what) {
  for (auto& entry : more) {
    for (const auto& existing : into)
      if (existing.name == entry.name)
        entry.name_value().fail(what + " " + in_quotes(entry.name) + " is also defined in " +
                                existing.layers.front().file->path.string());
    into.push_back(std::move(entry));
  }
}

// This file's own entries: a name already included patches that entry, a new name adds one.
void add_own(std::vector<NamedEntry>& entries, const std::optional<JsonValue>& list,
             const std::shared_ptr<JsonFile>& file, const std::string& what) {
  if (!list) return;
  const std::size_t included_count = entries.size();
  std::set<std::string> written_here;
  for (const auto& item : list->elements()) {
    const JsonObject object = item.object();
    const JsonValue name_value = object.at("name");
    const std::string name = name_value.text();
    if (name == reference_name || name.empty()) name_value.fail("reserved or empty " + what + " name");
    if (!written_here.insert(name).second) name_value.fail(what + " " + in_quotes(name) + " is given twice in this file");
    auto existing = std::find_if(entries.begin(), entries.begin() + included_count,
                                 [&name](const NamedEntry& entry) { return entry.name == name; });
    if (existing != entries.begin() + included_count) {
      existing->layers.push_back({&item.raw(), file, item.pointer(), true});
    } else {
      entries.push_back({name, {{&item.raw(), file, item.pointer(), false}}});
    }
  }
}

// This file's "functions" object: a name already included patches that function, a new one adds it.
void add_own_functions(std::vector<NamedEntry>& entries, const std::optional<JsonValue>& functions,
                       const std::shared_ptr<JsonFile>& file) {
  if (!functions) return;
  const std::size_t included_count = entries.size();
  const JsonObject by_name = functions->object();
  for (const auto& name : by_name.keys()) {
    const JsonValue item = *by_name.find(name);
    if (name.empty()) item.fail("empty function name");
    if (!item.raw().is_object())
      item.fail("expected a function object ({\"constant\": ..}, {\"table\": ..}, {\"polynomial\": ..} or "
                "{\"parts\": ..})");
    auto existing = std::find_if(entries.begin(), entries.begin() + included_count,
                                 [&name](const NamedEntry& entry) { return entry.name == name; });
    if (existing != entries.begin() + included_count) {
      existing->layers.push_back({&item.raw(), file, item.pointer(), true});
    } else {
      entries.push_back({name, {{&item.raw(), file, item.pointer(), false}}, true});
    }
  }
}

} // namespace

JsonValue root_of(const std::shared_ptr<JsonFile>& file) { return JsonValue({{&file->document, file, "", false}}); }

std::shared_ptr<JsonFile> CaseFiles::read(const Path& path, const JsonValue* included_from) {
  std::ostringstream bytes;
  if (has_given_ && path == given_path_) {
    bytes << given_text_;
  } else {
    std::ifstream stream(path, std::ios::binary);
    if (!stream) {
      if (included_from) included_from->fail("cannot read included file " + path.string());
      throw CaseError(path, "", "cannot read file");
    }
    bytes << stream.rdbuf();
  }
  auto file = std::make_shared<JsonFile>();
  file->path = path;
  const std::string text = bytes.str();
  loaded_.files_read.push_back(path);
  loaded_.sha256_input += text;
  file->document = parse_json_text(text, path);
  files_.push_back(file);
  return file;
}

FileEntries CaseFiles::entries(const std::shared_ptr<JsonFile>& file, bool is_case) {
  const JsonObject top = root_of(file).object();
  if (!is_case)
    for (const auto& key : top.keys())
      if (std::find(case_keys.begin(), case_keys.end(), key) != case_keys.end() &&
          std::find(model_file_keys.begin(), model_file_keys.end(), key) == model_file_keys.end())
        top.find(key)->fail("only the top-level case may set this (this file is included)");
  top.allow_only(is_case ? case_keys : model_file_keys);
  top.text("name");
  if (auto description = top.find("description")) description->text();
  if (auto notes = top.find("notes")) notes->check_notes();
  file->units = read_units(top.at("units"));

  FileEntries included;
  if (auto includes = top.find("include")) {
    include_stack_.push_back(std::filesystem::weakly_canonical(file->path));
    for (const auto& item : includes->elements()) {
      const Path path = (file->path.parent_path() / item.text()).lexically_normal();
      const Path canonical = std::filesystem::weakly_canonical(path);
      if (std::find(include_stack_.begin(), include_stack_.end(), canonical) != include_stack_.end())
        item.fail("include cycle: " + path.string() + " is already being read");
      FileEntries sub = entries(read(path, &item), false);
      append_unique(included.segments, std::move(sub.segments), "segment");
      append_unique(included.joints, std::move(sub.joints), "joint");
      append_unique(included.planes, std::move(sub.planes), "plane");
      append_unique(included.contacts, std::move(sub.contacts), "contact");
      append_unique(included.functions, std::move(sub.functions), "function");
    }
    include_stack_.pop_back();
  }
  if (auto excludes = top.find("exclude")) exclude(included, *excludes);
  add_own(included.segments, top.find("segments"), file, "segment");
  add_own(included.joints, top.find("joints"), file, "joint");
  add_own(included.planes, top.find("planes"), file, "plane");
  add_own(included.contacts, top.find("contacts"), file, "contact");
  add_own_functions(included.functions, top.find("functions"), file);
  return included;
}

void CaseFiles::exclude(FileEntries& included, const JsonValue& names) {
  std::map<std::string, std::string> excluded_segments, excluded_planes; // name -> pointer of its exclude item
  for (const auto& item : names.elements()) {
    const std::string name = item.text();
    auto named = [&name](const NamedEntry& entry) { return entry.name == name; };
    auto found_in = [&named](const std::vector<NamedEntry>& entries) {
      return std::any_of(entries.begin(), entries.end(), named);
    };
    const bool segment_found = found_in(included.segments), plane_found = found_in(included.planes);
    if (!segment_found && !found_in(included.joints) && !plane_found && !found_in(included.contacts))
      item.fail("no included segment, joint, plane or contact is named " + in_quotes(name));
    std::erase_if(included.segments, named);
    std::erase_if(included.joints, named);
    std::erase_if(included.planes, named);
    std::erase_if(included.contacts, named);
    if (segment_found) excluded_segments[name] = item.pointer();
    if (plane_found) excluded_planes[name] = item.pointer();
  }
  std::erase_if(included.contacts, [&](const NamedEntry& contact) {
    const std::string segment = end_name(contact, "segment"), plane = end_name(contact, "plane");
    const bool segment_gone = excluded_segments.count(segment) > 0;
    if (!segment_gone && excluded_planes.count(plane) == 0) return false;
    const std::string gone = segment_gone ? segment : plane;
    loaded_.warnings.push_back(names.file().string() + ": " +
                               (segment_gone ? excluded_segments[gone] : excluded_planes[gone]) + ": contact " +
                               in_quotes(contact.name) + " dropped: its " + (segment_gone ? "segment " : "plane ") +
                               in_quotes(gone) + " is excluded");
    return true;
  });
  std::erase_if(included.joints, [&](const NamedEntry& joint) {
    const std::string parent = end_name(joint, "parent"), child = end_name(joint, "child");
    const bool parent_gone = excluded_segments.count(parent) > 0, child_gone = excluded_segments.count(child) > 0;
    if (!parent_gone && !child_gone) return false;
    const std::string gone = parent_gone ? parent : child;
    std::string warning = names.file().string() + ": " + excluded_segments[gone] + ": joint " + in_quotes(joint.name) +
                          " dropped: its " + (parent_gone ? "parent " : "child ") + in_quotes(gone) + " is excluded";
    const std::string kept = parent_gone ? child : parent;
    if (parent_gone && !child_gone && kept != reference_name)
      warning += "; segment " + in_quotes(kept) + " is left without a joint (it gets a free joint unless one is given)";
    loaded_.warnings.push_back(warning);
    return true;
  });
}

} // namespace cvs
