#include "pipeline/study/study_file.hpp"

#include "pipeline/json/case_error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace cvs {

namespace {

using Json = nlohmann::json;

// A value of the study file with its pointer, failing with both.
struct Field {
  const std::filesystem::path* file;
  const Json* value;
  std::string pointer;

  [[noreturn]] void fail(const std::string& message) const { throw CaseError(*file, pointer, message); }
  Field at(const std::string& key) const {
    if (!value->is_object()) fail("expected an object");
    const auto found = value->find(key);
    if (found == value->end()) fail("missing \"" + key + "\"");
    return {file, &*found, pointer + "/" + key};
  }
  bool has(const std::string& key) const { return value->is_object() && value->contains(key); }
  Field element(std::size_t k) const { return {file, &(*value)[k], pointer + "/" + std::to_string(k)}; }
  std::string text() const {
    if (!value->is_string()) fail("expected a string");
    return value->get<std::string>();
  }
  double number() const {
    if (!value->is_number() || !std::isfinite(value->get<double>())) fail("expected a number");
    return value->get<double>();
  }
  int whole(int smallest) const {
    if (!value->is_number_integer() || value->get<long>() < smallest || value->get<long>() > 1000000)
      fail("expected a whole number from " + std::to_string(smallest) + " to 1000000");
    return value->get<int>();
  }
  std::size_t size(std::size_t smallest) const {
    if (!value->is_array() || value->size() < smallest) fail("expected an array of " + std::to_string(smallest) + " or more");
    return value->size();
  }
  void allow_only(std::initializer_list<const char*> keys) const {
    if (!value->is_object()) fail("expected an object");
    for (const auto& [key, item] : value->items()) {
      bool known = false;
      for (const char* allowed : keys) known = known || key == allowed;
      if (!known) throw CaseError(*file, pointer + "/" + key, "unknown member");
    }
  }
};

StudyInput read_input(const Field& field) {
  field.allow_only({"name", "pointer", "uniform", "normal", "levels", "notes"});
  StudyInput input;
  input.name = field.at("name").text();
  input.pointer = field.at("pointer").text();
  try {
    (void)Json::json_pointer(input.pointer);
  } catch (const Json::exception&) {
    field.at("pointer").fail("not a JSON pointer (RFC 6901): " + input.pointer);
  }
  if (input.pointer.empty()) field.at("pointer").fail("the pointer must address a member, not the whole case");
  const int given = field.has("uniform") + field.has("normal") + field.has("levels");
  if (given != 1) field.fail("give exactly one of \"uniform\", \"normal\" and \"levels\"");
  if (field.has("uniform")) {
    const Field range = field.at("uniform");
    if (range.size(2) != 2) range.fail("expected [low, high]");
    input.low = range.element(0).number();
    input.high = range.element(1).number();
    if (!(input.high > input.low)) range.fail("expected low < high");
  } else if (field.has("normal")) {
    const Field parameters = field.at("normal");
    if (parameters.size(2) != 2) parameters.fail("expected [mean, standard deviation]");
    input.distribution = StudyInput::Distribution::normal;
    input.mean = parameters.element(0).number();
    input.sd = parameters.element(1).number();
    if (!(input.sd > 0.0)) parameters.element(1).fail("expected a positive standard deviation");
  } else {
    const Field levels = field.at("levels");
    input.distribution = StudyInput::Distribution::levels;
    for (std::size_t k = 0; k < levels.size(1); ++k) input.levels.push_back(levels.element(k).number());
  }
  return input;
}

} // namespace

Study load_study(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw CaseError(file, "", "cannot read file");
  std::ostringstream bytes;
  bytes << stream.rdbuf();
  Json document;
  try {
    document = Json::parse(bytes.str());
  } catch (const Json::parse_error& error) {
    throw CaseError(file, "", std::string("not valid JSON: ") + error.what());
  }
  const Field top{&file, &document, ""};
  top.allow_only({"name", "description", "notes", "case", "inputs", "design", "outputs"});
  Study study;
  study.file = file;
  study.name = top.at("name").text();
  if (top.has("description")) study.description = top.at("description").text();
  study.case_file = file.parent_path() / top.at("case").text();
  std::set<std::string> names;
  const Field inputs = top.at("inputs");
  for (std::size_t k = 0; k < inputs.size(1); ++k) {
    study.inputs.push_back(read_input(inputs.element(k)));
    if (!names.insert(study.inputs.back().name).second) inputs.element(k).at("name").fail("another input has this name");
  }
  const Field design = top.at("design");
  design.allow_only({"kind", "samples", "levels", "seed", "bootstrap", "points"});
  const std::string kind = design.at("kind").text();
  if (kind == "saltelli") study.design.kind = StudyDesign::Kind::saltelli;
  else if (kind == "latin_hypercube") study.design.kind = StudyDesign::Kind::latin_hypercube;
  else if (kind == "sobol_sequence") study.design.kind = StudyDesign::Kind::sobol_sequence;
  else if (kind == "morris") study.design.kind = StudyDesign::Kind::morris;
  else if (kind == "full_factorial") study.design.kind = StudyDesign::Kind::full_factorial;
  else
    design.at("kind").fail("expected \"saltelli\", \"latin_hypercube\", \"sobol_sequence\", \"morris\" or \"full_factorial\", not \"" +
                           kind + "\"");
  if (study.design.kind != StudyDesign::Kind::full_factorial) study.design.samples = design.at("samples").whole(2);
  if (study.design.kind == StudyDesign::Kind::morris) study.design.levels = 4;
  if (design.has("levels")) study.design.levels = design.at("levels").whole(2);
  if (study.design.kind == StudyDesign::Kind::morris && study.design.levels % 2 != 0)
    design.at("levels").fail("a Morris design needs an even number of levels");
  if (design.has("points")) {
    if (study.design.kind != StudyDesign::Kind::saltelli) design.at("points").fail("only a Saltelli design takes points");
    const std::string points = design.at("points").text();
    if (points == "sobol_sequence") study.design.points = StudyDesign::Points::sobol_sequence;
    else if (points != "latin_hypercube") design.at("points").fail("expected \"latin_hypercube\" or \"sobol_sequence\", not \"" + points + "\"");
  }
  if (design.has("seed")) study.design.seed = static_cast<std::uint64_t>(design.at("seed").whole(0));
  if (design.has("bootstrap")) study.bootstrap = design.at("bootstrap").whole(0);
  const Field outputs = top.at("outputs");
  for (std::size_t k = 0; k < outputs.size(1); ++k) {
    const Field output = outputs.element(k);
    output.allow_only({"scalar", "rating", "define"});
    if (output.has("scalar") == output.has("rating")) output.fail("give exactly one of \"scalar\" and \"rating\"");
    StudyOutput entry;
    entry.kind = output.has("scalar") ? StudyOutput::Kind::scalar : StudyOutput::Kind::rating;
    entry.name = output.at(output.has("scalar") ? "scalar" : "rating").text();
    if (output.has("define")) {
      if (entry.kind != StudyOutput::Kind::scalar) output.at("define").fail("only a scalar output may be defined");
      if (!output.at("define").value->is_object() || output.at("define").has("name"))
        output.at("define").fail("expected a case scalar without its name (the output's name is its name)");
      entry.definition = *output.at("define").value;
    }
    study.outputs.push_back(entry);
  }
  return study;
}

} // namespace cvs
