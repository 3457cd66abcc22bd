// Units of measured data: the one table that maps the spellings found in ISO-MME and CSV files
// ("m/(s*s)", "Nm", "°") to the project's unit names ("m/s^2", "N-m", "deg"), with their
// dimension and SI value. Values are not rescaled on import; only the name is normalised.
#pragma once

#include "pipeline/units/units.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cvs {

// A project unit of measured data.
struct MeasuredUnit {
  std::string name;        // project name, e.g. "m/s^2"
  Dimension dimension;     // physical dimension
  double si_per_unit;      // SI value of one unit, e.g. 9.80665 for "g"
  std::string iso_mme;     // spelling written to ISO-MME files, e.g. "m/(s*s)"
};

// The project unit for a spelling (surrounding blanks ignored, case-sensitive: "mm" is not "Mm");
// nullopt if the spelling is unknown.
std::optional<MeasuredUnit> find_measured_unit(std::string_view spelling);

// The SI value of one unit of `spelling`; 1 when the spelling is unknown (values taken as SI).
double si_per_unit_or_one(std::string_view spelling);

// The project unit named `name` (a project name, not a spelling); nullopt if there is none.
std::optional<MeasuredUnit> measured_unit_named(std::string_view name);

// Every project unit name, for error messages ("known units: ...").
std::vector<std::string> measured_unit_names();

// "known units: m/s^2, g, ..." for error messages.
std::string known_measured_units_text();

} // namespace cvs
