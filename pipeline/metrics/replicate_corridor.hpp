// The corridor of replicate tests: several measured curves of one test configuration (the
// report's replicate pendulum and sled tests), each on the same uniform base and filtered alike,
// give a mean curve and a sample standard deviation at every time. A simulated curve is rated
// against the mean by ISO/TS 18571 (the reference curve of a rating is one curve), and against a
// corridor widened by the tests' spread, as CORA's corridor method widens its corridors with the
// standard deviation of the tests.
#pragma once

#include "pipeline/signal/signal.hpp"

#include <utility>
#include <vector>

namespace cvs {

struct ReplicateCorridor {
  Signal mean;                   // on the grid every test covers
  std::vector<double> spread;    // sample standard deviation (n − 1 in the denominator) at each time of `mean`
  std::vector<Signal> tests;     // each test on the grid of `mean`
};

// The mean of `values` and their sample standard deviation (n − 1 in the denominator); `values`
// must hold two or more.
std::pair<double, double> mean_and_sample_deviation(const std::vector<double>& values);

// The tests on the time range all of them cover, at `interval` (s), their mean and spread.
// Throws std::invalid_argument for fewer than two tests, a test with fewer than two samples,
// tests sharing no time range, or a non-finite value.
ReplicateCorridor replicate_corridor(const std::vector<Signal>& tests, double interval);

// ISO/TS 18571's corridor rating Z (k_z = 2) of `cae` against `mean`, both on one grid, with the
// half-widths widened by the spread at each time: inner a_0·max|mean| + s(t), outer
// b_0·max|mean| + s(t). With a zero spread it is ISO's Z. A zero mean with a zero spread rates the
// fraction of equal samples, as ISO's guard does. Throws std::invalid_argument for curves of
// different lengths or empty ones.
double spread_corridor_rating(const std::vector<double>& mean, const std::vector<double>& spread,
                              const std::vector<double>& cae);

} // namespace cvs
