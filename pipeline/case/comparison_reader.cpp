#include "pipeline/case/comparison_reader.hpp"

#include "pipeline/case/case_fields.hpp"
#include "pipeline/units/units.hpp"

#include "pipeline/joined_names.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace cvs {

namespace {

using Path = std::filesystem::path;

// A measured file, relative to the case's folder; it must exist.
Path measured_path(const JsonValue& value, const Path& case_folder) {
  const Path path = (case_folder / value.text()).lexically_normal();
  if (!std::filesystem::exists(path)) value.fail("no such file or folder: " + path.string());
  return path;
}

CurveComparisonRequest read_curve_comparison(const JsonValue& item, const Path& case_folder) {
  const JsonObject object = item.object();
  check_keys_and_notes(object, {"channel", "measured", "measured_channel", "cfc", "from", "to", "time_zero", "weight",
                                "against", "measured_against", "notes"});
  CurveComparisonRequest request;
  request.channel = object.text("channel");
  const JsonValue measured = object.at("measured");
  if (measured.raw().is_array()) {
    // Replicate tests: two or more, each a file or folder.
    for (const auto& test : measured.elements()) request.replicate_tests.push_back(measured_path(test, case_folder));
    if (request.replicate_tests.size() < 2)
      measured.fail("expected one measured file or folder, or an array of two or more replicate tests");
    request.measured = request.replicate_tests.front();
  } else {
    request.measured = measured_path(measured, case_folder);
  }
  request.measured_channel = object.text_or("measured_channel", request.channel);
  if (auto cfc = object.find("cfc")) {
    request.cfc = cfc->number();
    if (!(request.cfc > 0.0)) cfc->fail("expected a positive channel frequency class, e.g. 60, 180, 600, 1000");
  }
  if (auto from = object.find("from")) request.from = from->quantity(Dimension::time);
  if (auto to = object.find("to")) {
    request.to = to->quantity(Dimension::time);
    if (request.to <= request.from) to->fail("the window ends before it starts");
  }
  request.time_zero = object.text_or("time_zero", "");
  request.against = object.text_or("against", "");
  request.measured_against = object.text_or("measured_against", request.against);
  if (auto weight = object.find("weight")) {
    request.weight = weight->number();
    if (!(request.weight > 0.0)) weight->fail("expected a positive weight");
  }
  return request;
}

PlotRequest read_plot(const JsonValue& item) {
  const JsonObject object = item.object();
  check_keys_and_notes(object, {"channel", "against", "notes"});
  return {object.text("channel"), object.text_or("against", "")};
}

ScalarComparisonRequest read_scalar_comparison(const JsonValue& item, const Path& case_folder) {
  const JsonObject object = item.object();
  check_keys_and_notes(object, {"scalar", "measured", "measured_scalar", "weight", "notes"});
  ScalarComparisonRequest request;
  request.scalar = object.text("scalar");
  request.measured = measured_path(object.at("measured"), case_folder);
  request.measured_scalar = request.scalar;
  if (auto measured_scalar = object.find("measured_scalar")) {
    if (measured_scalar->raw().is_array()) {
      request.replicate_scalars = measured_scalar->texts();
      if (request.replicate_scalars.size() < 2)
        measured_scalar->fail("expected one measured scalar's name, or an array of two or more replicate tests' names");
      request.measured_scalar = request.replicate_scalars.front();
    } else {
      request.measured_scalar = measured_scalar->text();
    }
  }
  if (auto weight = object.find("weight")) request.weight = weight->number();
  return request;
}

// The kinds of element a diagnosis's candidates attach to: the effects' targets, and the measured record.
const std::vector<std::string> diagnosis_target_names{"contact", "joint", "segment", "accelerometer", "airbag", "belt", "airbag_contact", "record"};

std::string read_injury_channel(const JsonValue& item) {
  const JsonObject object = item.object();
  object.allow_only({"channel", "notes"});
  return object.text("channel");
}

} // namespace

void read_comparison_requests(const JsonObject& top, const std::filesystem::path& case_folder, LoadedCase& loaded) {
  if (auto comparisons = top.find("comparisons"))
    for (const auto& item : comparisons->elements())
      loaded.comparisons.push_back(read_curve_comparison(item, case_folder));
  if (auto plots = top.find("plots"))
    for (const auto& item : plots->elements()) loaded.plots.push_back(read_plot(item));
  if (auto comparisons = top.find("scalar_comparisons"))
    for (const auto& item : comparisons->elements())
      loaded.scalar_comparisons.push_back(read_scalar_comparison(item, case_folder));
  if (auto injury = top.find("injury"))
    for (const auto& item : injury->elements()) loaded.injury_channels.push_back(read_injury_channel(item));
  if (auto diagnosis = top.find("diagnosis")) {
    const JsonObject scope = diagnosis->object();
    scope.allow_only({"targets", "notes"});
    for (const auto& item : scope.at("targets").elements()) {
      const std::string target = item.text();
      if (std::find(diagnosis_target_names.begin(), diagnosis_target_names.end(), target) == diagnosis_target_names.end())
        item.fail("expected one of: " + joined(diagnosis_target_names));
      loaded.diagnosis_targets.push_back(target);
    }
  }
}

} // namespace cvs
