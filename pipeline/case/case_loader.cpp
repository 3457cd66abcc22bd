#include "pipeline/case/case_loader.hpp"

#include "pipeline/case/airbag_reader.hpp"
#include "pipeline/case/harness_reader.hpp"
#include "pipeline/case/standard_belt_reader.hpp"
#include "pipeline/case/seating_reader.hpp"
#include "pipeline/case/case_files.hpp"
#include "pipeline/case/comparison_reader.hpp"
#include "pipeline/case/contact_reader.hpp"
#include "pipeline/case/effect_loader.hpp"
#include "pipeline/case/function_reader.hpp"
#include "pipeline/case/initial_state_reader.hpp"
#include "pipeline/case/joint_reader.hpp"
#include "pipeline/case/motion_reader.hpp"
#include "pipeline/case/output_reader.hpp"
#include "pipeline/case/scalar_reader.hpp"
#include "pipeline/case/segment_reader.hpp"
#include "pipeline/case/solver_reader.hpp"
#include "pipeline/json/json_reader.hpp"
#include "pipeline/units/units.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace cvs {

namespace {

void read_case(LoadedCase& loaded, CaseFiles& files, const std::filesystem::path& file);

} // namespace

LoadedCase load_case(const std::filesystem::path& file) {
  LoadedCase loaded;
  loaded.file = file;
  CaseFiles files(loaded);
  read_case(loaded, files, file);
  return loaded;
}

LoadedCase load_case(const std::filesystem::path& file, const std::string& text) {
  LoadedCase loaded;
  loaded.file = file;
  CaseFiles files(loaded, file, text);
  read_case(loaded, files, file);
  return loaded;
}

namespace {

// The sections in the order they depend on each other: each one's names resolve against those before it.
void read_case(LoadedCase& loaded, CaseFiles& files, const std::filesystem::path& file) {
  const auto case_file = files.read(file, nullptr);
  const FileEntries entries = files.entries(case_file, true);
  const JsonObject top = root_of(case_file).object();
  loaded.name = top.text("name");
  loaded.description = top.text_or("description", "");

  Model& model = loaded.model;
  model.name = loaded.name;
  for (const auto& entry : entries.segments) model.segments.push_back(read_segment(entry));
  if (model.segments.empty()) top.fail("the case defines no segments");
  std::vector<JointEntry> joints;
  for (const auto& entry : entries.joints) joints.push_back(read_joint(entry));
  const std::vector<JointSource> sources = connect_joints(model, std::move(joints));
  read_initial_state(top.find("initial_state"), model, sources);

  const NamedFunctions functions = named_functions(entries.functions);
  for (const auto& entry : entries.planes) model.planes.push_back(read_plane(entry));
  for (const auto& entry : entries.contacts) model.contacts.push_back(read_contact(entry, model, functions));

  model.gravity = top.vector_or("gravity", Dimension::acceleration, Vec3(0.0, 0.0, standard_gravity));
  if (auto vehicle = top.find("vehicle")) model.vehicle = read_vehicle(*vehicle);
  if (auto solver = top.find("solver")) model.solver = read_solver(*solver);
  if (auto airbags = top.find("airbags")) read_airbags(*airbags, model);
  if (auto harnesses = top.find("harnesses")) read_harnesses(*harnesses, model, functions);
  if (auto belts = top.find("standard_belts")) read_standard_belts(*belts, model, functions);
  if (auto seating = top.find("seating")) model.seating = read_seating(*seating, model);
  if (auto motions = top.find("prescribed_motions")) read_prescribed_motions(*motions, model);
  // Prescribed motions drive the quasi-static analysis only so far; an inflating bag needs time.
  if (auto airbags = top.find("airbags"))
    for (std::size_t b = 0; b < model.airbags.size(); ++b) {
      const Airbag& bag = model.airbags[b];
      const JsonValue item = airbags->elements()[b];
      if (model.solver.analysis == Analysis::quasi_static && bag.inflating)
        item.object().at("inflation").fail("an inflating bag needs the dynamic analysis (its gas supply runs in time)");
    }
  if (model.solver.analysis == Analysis::dynamic) {
    if (auto motions = top.find("prescribed_motions"); motions && !model.prescribed_motions.empty())
      motions->fail("prescribed motions drive the quasi-static analysis only so far: set \"solver\": {\"analysis\": \"quasi_static\"}");
  }
  if (auto outputs = top.find("outputs")) read_outputs(*outputs, model);
  if (auto scalars = top.find("scalars")) loaded.scalars = read_scalars(*scalars, model);
  read_comparison_requests(top, file.parent_path(), loaded);
  try {
    finalize_model(model);
  } catch (const std::invalid_argument& error) {
    throw CaseError(file, "", error.what());
  }
  loaded.units = root_of(case_file).units();
  if (auto effects = top.find("effects")) enable_effects(loaded, effects->raw(), effects->file(), effects->units(), effects->pointer());
}

} // namespace

} // namespace cvs
