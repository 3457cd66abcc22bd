// `cvs diagnose`: where a case's simulation fails against measured curves, which effect of the
// library (core/effects/) is missing or which model value is off (pipeline/diagnosis/
// parameter_corrections), and the JSON fragment that mends it.
//
// 1. Where it fails (pipeline/diagnosis/failure_evidence.hpp): per channel the ISO/TS 18571 rating, the windows where the residual leaves
//    the inner corridor (ranked by their share of the error), event timing simulated vs measured,
//    the residual's spectrum peaks, an impact energy balance where force and deflection are both
//    measured, and the noise floor (the rating a perfect model would reach on these data).
// 2. Which candidate: a baseline whose residual is already the noise's (at most twice the sum of
//    squares the estimated noise gives) has nothing missing, and nothing is fitted. Otherwise every
//    candidate (effect x element it can attach to, and parameter correction x element, touching
//    the compared channels) is fitted (pipeline/effect_fit) in parallel and ranked by Schwarz's
//    information criterion (fewer parameters win a tie). The best is claimed only when its fall of
//    the residual is significant (F test) and mends at least half of what the residual holds beyond
//    the noise; others within 6 of its criterion that also reach the floor are alternatives the
//    data cannot tell from it. Depth 2 repeats the search with the first claim in the model, each
//    candidate starting from its first fit, then refits the claims together. A search whose best
//    fit stops short of the noise floor where the runs at half their tolerances move by more than
//    a tenth of the noise's residual (a rugged residual, pipeline/diagnosis/numerical_spread)
//    fits its three leading candidates again from a coarse sampling of their bounds.
// 3. The verdict and the fix: "explained" (effects found) or "parameter" (model values corrected
//    only) when the claims together bring the rating to the noise floor and the residual to the
//    noise's; they are then the fix (the "effects" entries with their fitted values, the
//    "parameters" entries with the corrected model values). Otherwise "unexplained": the claims
//    are only leads and the fix is empty, never a forced guess (physics outside the library mends
//    part of a residual too). "nothing_missing" when step 2 found nothing to explain.
#pragma once

#include "pipeline/case/loaded_case.hpp"
#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/ranks/mpi_session.hpp"

#include <filesystem>
#include <optional>

namespace cvs {

struct DiagnosisOptions {
  std::optional<std::filesystem::path> measured; // an ISO-MME folder; else the case's comparisons
  int depth = 1;
  int threads = 2;
  int max_evaluations = 90; // per candidate fit
  JacobianSource jacobian = JacobianSource::run_differences; // of the fits' Levenberg-Marquardt steps
  bool screening = true; // false: every candidate fitted to convergence (a full table, slower)
  // Under an MPI launcher, the session: the candidates' fits spread over its ranks, every rank
  // running the diagnosis alike and ending with the same one (null or 1 rank: threads only).
  const MpiSession* ranks = nullptr;
};

// The diagnosis of one case (pipeline/diagnosis/diagnosis_result.hpp holds what it finds).
Diagnosis diagnose(const std::filesystem::path& case_file, const DiagnosisOptions& options);
// The same for a case already loaded (the command line loads it once, for the reuse key too).
Diagnosis diagnose(const LoadedCase& loaded, const DiagnosisOptions& options);

} // namespace cvs
