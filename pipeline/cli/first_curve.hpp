// The curve of a one-curve CSV (`time [s],<channel> [<unit>]`), as `cvs score` and `cvs injury`
// read it: the first value column, in the unit it is written in.
#pragma once

#include "pipeline/signal/signal.hpp"
#include "pipeline/units/measured_units.hpp"

#include <optional>
#include <string>

namespace cvs {

struct FirstCurve {
  Signal curve;                      // in `unit`
  std::string unit;                  // as the file's header writes it
  std::optional<MeasuredUnit> known; // the project's unit of that spelling, if any
  double si_per_unit = 1.0;          // 1 when the unit is unknown
};

// Throws std::runtime_error naming the file when it has no value column (or cannot be read).
FirstCurve read_first_curve(const std::string& file);

} // namespace cvs
