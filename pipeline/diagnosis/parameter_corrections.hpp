// Parameter corrections: what the diagnosis may change in the model's own values, beside the
// effects it may add. The commonest error of a real model is not a missing mechanism but a value
// that is off: a segment's weight and inertia, a joint's spring, a contact's force level, the
// impact speed, or the measured record's time origin (a trigger delay of the lab's recorder).
// Each correction is one number fitted like an effect's parameter (a factor on the model's
// values, or the record's time offset); its fix says which model values become what.
//
// The diagnosis carries a correction as an EnabledEffect (type = the correction's name, on = the
// element, parameters[0] = the fitted number), so the fits and the ranking treat both kinds alike.
#pragma once

#include "core/effects/effect.hpp"
#include "core/results.hpp"
#include "pipeline/units/units.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cvs {

enum class CorrectionTarget { segment, joint, contact, record };

struct ParameterCorrection {
  std::string type;    // e.g. "segment_weight_scale"
  std::string meaning; // what being off means physically
  CorrectionTarget target = CorrectionTarget::segment;
  EffectParameter parameter; // the fitted number, SI, with its bounds
  // Why it cannot apply to `element`, "" if it can (the record has one element, 0).
  std::string (*check)(const Model& model, int element) = nullptr;
  // Applies `value` to the model (a record correction leaves the model alone).
  void (*apply)(Model& model, int element, double value) = nullptr;
  // The model values it changes, before and after, in the case's units: {name: {was, now, unit}}.
  nlohmann::json (*corrected_values)(const Model& model, int element, double value, const UnitSystem& units) = nullptr;
};

// Every correction, in a stable order.
const std::vector<ParameterCorrection>& parameter_corrections();
// The correction named `type`, or nullptr.
const ParameterCorrection* find_correction(std::string_view type);
// Names of the elements a correction's target holds ("record" for the record).
std::vector<std::string> correction_element_names(const Model& model, CorrectionTarget target);
// "segment", "joint", "contact" or "record".
std::string correction_target_name(CorrectionTarget target);

// The fitted parameters of an effect or a correction (descriptor order); throws
// std::invalid_argument for an unknown type.
const std::vector<EffectParameter>& adjustment_parameters(std::string_view type);

// Applies effects and corrections to `model`; returns the record time offset they ask for, s
// (the simulated curves are compared that much later). Throws std::invalid_argument naming an
// unknown type or element.
double apply_adjustments(Model& model, const std::vector<EnabledEffect>& adjustments);

// Delays every channel of `results` by `offset` seconds on its own time grid (linear
// interpolation; before the first sample a channel holds its first value, after the last its last).
void delay_channels(Results& results, double offset);

// A correction as the fix gives it: {"correction", "on", "<parameter>", "uncertainty",
// "corrected": {...}} in the case's units.
nlohmann::json correction_to_json(const Model& model, const EnabledEffect& correction, double uncertainty,
                                  const UnitSystem& units);

// Reads a list of corrections as the fix gives them ({"correction", "on", "<parameter>"}, the
// value in the case's units); throws CaseError naming `file` and the JSON path of a bad entry.
std::vector<EnabledEffect> read_corrections(const Model& model, const nlohmann::json& list, const std::filesystem::path& file,
                                            const std::string& pointer, const UnitSystem& units);

} // namespace cvs
