// The "effects" of a case (or of a hidden-truth recipe): each entry names an effect of the library
// (core/effects/), the model element it attaches to ("on") and its parameters in the units of the
// file it is written in. Errors are CaseErrors naming the file and the JSON pointer,
// e.g. "cases/x.json: /effects/0/force: expected a number".
#pragma once

#include "core/effects/effect.hpp"
#include "pipeline/case/loaded_case.hpp"
#include "pipeline/units/units.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

// Reads the entries of `effects` (a JSON array written in `source_file`, whose pointer is
// `pointer`, e.g. "/effects"), with numbers in `units`, and enables each in `loaded.model`; the
// enabled effects are appended to `loaded.effects`. Throws CaseError on bad input.
void enable_effects(LoadedCase& loaded, const nlohmann::json& effects, const std::filesystem::path& source_file,
                    const UnitSystem& units, const std::string& pointer = "/effects");

// The JSON entry of an enabled effect, parameters in `units` (what a case writes to enable it).
nlohmann::json effect_to_json(const EnabledEffect& effect, const UnitSystem& units);

// A parameter's unit in a unit system ("lb", "in-lb", "deg/s", "Hz", "" when dimensionless) and
// the SI value of one such unit.
std::string effect_parameter_unit(const EffectParameter& parameter, const UnitSystem& units);
double effect_parameter_factor(const EffectParameter& parameter, const UnitSystem& units);

} // namespace cvs
