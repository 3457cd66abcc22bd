// Where a simulated curve leaves the ISO/TS 18571 inner corridor of a measured one: the contiguous
// time windows in which the residual r = simulated − measured exceeds the inner corridor half-width
// δi = a_0·max|measured| (ISO/TS 18571 corridor rating,
// a_0 = 0.05), each with the share of the curve's squared error Σr² it holds.
#pragma once

#include "pipeline/signal/signal.hpp"

#include <vector>

namespace cvs {

// One window [start, end] (s, the first and last samples outside the corridor).
struct ErrorWindow {
  double start, end;
  double share_of_error; // Σ r² over the window's samples / Σ r² over the whole curve
  double peak_residual;  // the r of largest |r| in the window, with its sign
  double mean_residual;  // mean of r over the window's samples
};

// The windows where |r| > inner_fraction·max|measured| (strictly: a residual on the corridor's edge
// is inside, as ISO rates it), windows separated by a gap shorter than merge_gap seconds merged into
// one (the gap's samples then belong to the window), sorted by share_of_error, largest first. Both
// curves must be on the same uniform grid (same times; see on_common_base). Throws
// std::invalid_argument for empty curves, time and values of different sizes, curves of different
// lengths or times, a non-uniform grid, or a negative or non-finite inner_fraction or merge_gap.
std::vector<ErrorWindow> corridor_exceedances(const Signal& measured, const Signal& simulated,
                                              double inner_fraction = 0.05, double merge_gap = 1e-3);

} // namespace cvs
