// What an overlay draws for a comparison against replicate tests (CurveComparison::replicates):
// the band mean ± one sample standard deviation of the tests and each test as a thin line, beneath
// the mean (drawn as the measured curve) and the simulated curve.
#pragma once

#include "pipeline/comparison/case_validation.hpp"

#include <string>
#include <vector>

namespace cvs {

// Appends to `data` the spread band (data set `first_index`: time in ms, mean − s, mean + s) and
// each replicate test (the following data sets), and to `clauses` their plot clauses. Nothing
// when the comparison has no replicates. Returns the number of data sets appended.
int append_replicate_layers(const CurveComparison& comparison, int first_index, std::string& data,
                            std::vector<std::string>& clauses);

// The gnuplot lines setting a time overlay's key, and for replicate tests a third title line above
// it (replicate_rating_line).
std::string time_overlay_key(const CurveComparison& comparison);

// The key title of the measured curve, quoted for gnuplot: 'measured', or 'measured (mean)'.
std::string measured_title(const CurveComparison& comparison);

// The overlay's rating line for replicates: the corridor rating widened by the spread and each
// test's own overall rating; empty without replicates.
std::string replicate_rating_line(const CurveComparison& comparison);

} // namespace cvs
