// One search for what a model misses, at one depth: the candidates (every effect of the library on
// every element it can attach to, every parameter correction on every element it applies to,
// those that move the compared channels), each fitted (pipeline/diagnosis/effect_fit), ranked by
// Schwarz's information criterion, the leading ones rated with ISO/TS 18571, and the search's
// verdict: nothing_missing, explained or parameter (the best reaches the noise floor),
// partly_explained (the best is claimed, more is missing) or unexplained. diagnose.cpp runs one
// search per depth and gives the diagnosis's verdict.
#pragma once

#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/ranks/mpi_session.hpp"
#include "pipeline/units/units.hpp"

#include <set>
#include <string>
#include <vector>

namespace cvs {

// Fraction of the noise floor's spread (and at least this rating) counted as reaching it.
inline constexpr double least_floor_tolerance = 0.02;
// A residual within this multiple of the noise's own sum of squares is noise (the lab's offsets
// and the estimate's scatter take some of the margin).
inline constexpr double noise_objective_factor = 2.0;
// Candidates fitted again from coarse starts when a search's best fit is rugged (pipeline/diagnosis/diagnose).
inline constexpr std::size_t coarse_refit_candidates = 3;

// printf of up to three numbers, for the reasons and the evidence.
std::string format_numbers(const char* pattern, double a, double b = 0.0, double c = 0.0);

// The channels' ratings weighted by their comparison weights.
double weighted_rating(const std::vector<DiagnosisChannel>& channels, const std::vector<double>& ratings);
// The ISO/TS 18571 rating of each channel's curve against its measured one.
std::vector<double> channel_ratings(const std::vector<DiagnosisChannel>& channels, const std::vector<Signal>& curves);

// What a search starts from: the model with the finds so far, its run and residual, the noise's.
struct SearchContext {
  const Model* base = nullptr; // the case's model with the effects found so far
  const std::vector<DiagnosisChannel>* channels = nullptr;
  const std::vector<ChannelDiagnosis>* baseline = nullptr; // evidence of the depth-1 baseline
  const UnitSystem* units = nullptr;
  Results base_results; // the run of `base` (sensor effects and record offsets reuse it)
  std::vector<EnabledEffect> prior; // record corrections claimed before: they act on every run
  std::vector<std::vector<SpectrumPeak>> base_peaks; // per channel, of the residual `base` leaves
  const std::vector<CandidateDiagnosis>* previous = nullptr; // the last search's fits (a deeper search starts from them)
  std::vector<Signal> base_curves;
  std::vector<double> base_residuals; // of base_curves
  std::vector<double> base_ratings;
  double base_objective = 0.0;
  double independent_samples = 0.0;
  double noise_objective = 0.0; // the sum of squares the data's noise alone gives
  int max_evaluations = 90;
  JacobianSource jacobian = JacobianSource::run_differences;
  bool screening = true; // candidates far behind after one iteration are not fitted further
  bool rugged = false;    // the runs do not resolve the noise: every fit starts from a coarse sampling
  // The kinds of element the candidates attach to (the case's "diagnosis" targets); empty: all.
  std::vector<std::string> targets;
};

// The context of a search on `model` (with the record corrections `prior` acting on every run);
// `baseline` is the depth-1 evidence, whose spectrum peaks seed the first search (a deeper one
// takes the peaks of the residual the finds leave).
SearchContext search_context(const Model& model, const std::vector<EnabledEffect>& prior, const std::vector<DiagnosisChannel>& channels,
                             const std::vector<ChannelDiagnosis>& baseline, const UnitSystem& units, int max_evaluations,
                             bool first_search);

// The search on `base_model` (its effects and corrections `enabled`, "type on", are not candidates
// again) on `threads` threads, or with `ranks` (a session of 2 or more) its fits spread over the
// MPI ranks, every rank calling it alike and ending with the same search; the floor is reached
// at noise_floor - tolerance.
DiagnosisSearch search_candidates(const SearchContext& context, const Model& base_model, const std::set<std::string>& enabled,
                                  int depth, int threads, double noise_floor, double tolerance, const MpiSession* ranks = nullptr);

// A candidate's fitted effect or correction in SI (its estimates are in the case's units), and
// the standard error of its first parameter, SI.
EnabledEffect fitted_adjustment(const CandidateDiagnosis& candidate, const UnitSystem& units);
double fitted_uncertainty(const CandidateDiagnosis& candidate, const UnitSystem& units);

} // namespace cvs
