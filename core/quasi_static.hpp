// The quasi-static analysis (SolverSettings::analysis = quasi_static): at every output time the
// segments stand where their initial state and prescribed motions put them, and every air bag
// is in equilibrium among them (core/airbag_equilibrium). The report's static air-bag tests
// (Section 4.3) load the bag this way, a stroke step at a time.
#pragma once

#include "core/model.hpp"
#include "core/results.hpp"

namespace cvs {

// Runs the analysis from time 0 to solver.end_time at solver.output_interval. Every segment
// must hang on a free joint (its pose is its initial state). Throws std::invalid_argument for
// outputs the analysis cannot give, std::runtime_error when an equilibrium is not found.
Results simulate_quasi_static(const Model& model);

// The displacement of a prescribed motion at `time`, m: linear between its table's points,
// constant beyond them.
double prescribed_displacement(const PrescribedMotion& motion, double time);

} // namespace cvs
