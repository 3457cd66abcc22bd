// A run's first sample beside the program's printed time-zero values (the MAIN3D printout of a
// deck): for each printed value the run has as a channel, both and their difference.
#pragma once

#include "core/results.hpp"
#include "pipeline/deck/deck_import.hpp"

#include <vector>

namespace cvs {

struct TimeZeroRow {
  std::string channel;
  double printed = 0.0;
  double simulated = 0.0;
  int line = 0; // of the deck
};

// Rows in the printout's order; printed values with no channel in `results` are left out.
std::vector<TimeZeroRow> compare_time_zero(const std::vector<PrintedValue>& printed, const Results& results);

} // namespace cvs
