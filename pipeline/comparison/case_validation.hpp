// What `cvs validate` learns about one case: the run, and every comparison of its results with
// measured data (curves scored by ISO/TS 18571 and the field's other metrics, scalars by their
// relative error), plus injury criteria and the simulated curves it plots without measurements.
// The report generator and the history read this.
#pragma once

#include "core/results.hpp"
#include "pipeline/metrics/curve_score.hpp"
#include "pipeline/metrics/injury_summary.hpp"
#include "pipeline/run/physics_gates.hpp"
#include "pipeline/signal/signal.hpp"

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace cvs {

// One of the replicate tests of a comparison that names several, filtered as the others.
struct ReplicateCurve {
  std::string source;           // file and channel
  Signal measured;              // on the times of the comparison's `measured` (the tests' mean), windowed
  CurveScore score;             // the simulated curve rated against this test alone
};

struct CurveComparison {
  std::string channel;          // simulated channel, e.g. "honeycomb.force"
  std::string measured_source;  // file (and channel) of the measured curve
  std::string unit;             // of both curves as compared
  double cfc = 0.0;             // CFC class applied to both (0: none)
  double weight = 1.0;
  Signal simulated;             // on the common 10 kHz base, for plots
  Signal measured;
  Signal residual;              // simulated − measured, for plots (pipeline/comparison/curve_residual.hpp)
  double inner_corridor = 0.0;  // ISO/TS 18571 corridor half-widths: 0.05 and 0.5 of max|measured|
  double outer_corridor = 0.0;
  // The abscissa of the plots when the case plots the curves against a channel instead of time
  // (its "against", e.g. the penetrator's stroke); `against` empty: time. The rating and every
  // metric are taken over time all the same.
  std::string against;                  // simulated abscissa channel
  std::string against_unit;             // of both abscissas
  std::string against_source;           // where the measured abscissa comes from
  bool measured_against_simulated = false; // the measured data have no abscissa: the simulated one stands in
  Signal simulated_against;             // at the times of `simulated`, sample by sample, unfiltered
  Signal measured_against;              // at the times of `measured`, sample by sample, unfiltered
  CurveScore score;
  // Replicate tests (the case names several): `measured` is their mean and `score` the rating
  // against it; each test with its own rating; their sample standard deviation at the times of
  // `measured`; and ISO/TS 18571's corridor rating with the corridors widened by it
  // (pipeline/metrics/replicate_corridor.hpp). Empty and NaN for one test.
  std::vector<ReplicateCurve> replicates;
  std::vector<double> spread;
  double spread_corridor_rating = std::numeric_limits<double>::quiet_NaN();
  std::string error;            // non-empty when the comparison could not be made
};

struct ScalarComparison {
  std::string name;             // simulated scalar
  std::string measured_source;  // file and scalar name
  std::string unit;
  double simulated = 0.0;
  double measured = 0.0;
  double uncertainty = 0.0;     // of the measured value, NaN if unknown; for replicates their sample standard deviation
  std::vector<double> replicate_values; // each replicate test's value when the comparison names several (`measured` is their mean)
  double relative_error = 0.0;  // (simulated - measured) / |measured|
  std::string error;
};

// A simulated curve the case plots without measurements (its "plots", e.g. the static air-bag
// tests' force against the penetrator's stroke, whose measured curves are lost): straight from
// the results, unfiltered, against another channel or against time.
struct CurvePlot {
  std::string channel;          // simulated channel, e.g. "penetrator.force"
  std::string unit;             // of the channel
  std::string against;          // abscissa channel; empty: time
  std::string against_unit;     // of the abscissa channel
  Signal curve;                 // the channel against time
  Signal abscissa;              // the abscissa channel at the times of `curve`; empty against time
  std::string error;            // non-empty when the curve could not be taken, e.g. a missing channel
};

struct InjuryEvaluation {
  std::string channel;          // resultant acceleration in g
  InjurySummary summary;
};

struct CaseValidation {
  std::string case_name;
  std::filesystem::path case_file;
  std::filesystem::path results_file;
  std::string case_sha256;
  std::string code_version;
  std::vector<std::string> effects; // effects the case enables, "type@element"
  bool succeeded = false;
  std::string error;
  std::vector<std::string> warnings;   // the loader's and the run's messages
  SolverStatistics solver;
  double wall_seconds = 0.0;
  std::vector<CurveComparison> curves;
  std::vector<ScalarComparison> scalars;
  std::vector<InjuryEvaluation> injuries;
  std::vector<PhysicsGate> gates;      // tripped physics gates (pipeline/run/physics_gates); empty: all passed
  std::vector<CurvePlot> plots;        // in the case's order
  Kinematics kinematics;               // the run's frames, for the side views
};

} // namespace cvs
