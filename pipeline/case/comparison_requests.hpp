// What a case compares with measured data (its "comparisons", "scalar_comparisons" and
// "injury" keys): files are resolved against the case file's folder at load time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cvs {

struct CurveComparisonRequest {
  std::string channel;                 // simulated channel
  std::filesystem::path measured;      // a CSV file or an ISO-MME folder (the first, when there are several)
  // Every measured test when the comparison names several ("measured": [...], replicates of one
  // test configuration): the simulated curve is rated against their mean and a corridor of their
  // spread (pipeline/metrics/replicate_corridor.hpp), each test's own rating beside. Empty: one test.
  std::vector<std::filesystem::path> replicate_tests;
  std::string measured_channel;        // its name (or ISO code) in every test; default: the simulated name
  double cfc = 0.0;                    // CFC class for both curves; 0: none
  double from = 0.0, to = 0.0;         // s, the window (to = 0: the end)
  std::string time_zero;               // scalar whose value is the simulated curve's time zero
  double weight = 1.0;
  // Plotted against this simulated channel instead of time (e.g. "penetrator.stroke" for the
  // report's force-against-stroke figures); the rating is still taken over time. Empty: time.
  std::string against;
  std::string measured_against;        // the measured curve's abscissa channel; default: `against`
};

// A simulated curve the report draws without measurements (the case's "plots"), e.g. the static
// air-bag tests' force against stroke, whose measured curves are lost.
struct PlotRequest {
  std::string channel;                 // simulated channel
  std::string against;                 // abscissa channel; empty: time
};

struct ScalarComparisonRequest {
  std::string scalar;                  // simulated (engine or case) scalar
  std::filesystem::path measured;      // a measured-scalars JSON file
  std::string measured_scalar;         // its name there (the first, when there are several)
  // Every replicate test's scalar when the comparison names several ("measured_scalar": [...], e.g.
  // Table 4-1's tests 18 and 19): compared with their mean, their sample standard deviation as the
  // measured uncertainty. Empty: one scalar.
  std::vector<std::string> replicate_scalars;
  double weight = 1.0;
};

} // namespace cvs
