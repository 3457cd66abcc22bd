#include "pipeline/diagnosis/diagnose.hpp"

#include "core/forward_sensitivities.hpp"
#include "core/outputs.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/case/effect_loader.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/diagnosis/diagnosis_reuse.hpp"
#include "pipeline/diagnosis/diagnosis_search.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/diagnosis/failure_evidence.hpp"
#include "pipeline/diagnosis/noise_floor.hpp"
#include "pipeline/diagnosis/numerical_spread.hpp"
#include "pipeline/diagnosis/parameter_corrections.hpp"
#include "pipeline/joined_names.hpp"
#include "pipeline/version.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <utility>

namespace cvs {

namespace {

// An effect's "effects" entry, or a correction's "parameters" entry, in the case's units.
nlohmann::json adjustment_json(const Model& model, const EnabledEffect& adjustment, double uncertainty, const UnitSystem& units) {
  if (find_correction(adjustment.type)) return correction_to_json(model, adjustment, uncertainty, units);
  return effect_to_json(adjustment, units);
}

// How far `model` with `adjustments`, run at half its tolerances, moves from the residuals
// `nominal` of its nominal run (pipeline/diagnosis/numerical_spread).
double half_tolerance_spread(const Model& model, const std::vector<EnabledEffect>& adjustments,
                             const std::vector<DiagnosisChannel>& channels, const std::vector<double>& nominal) {
  return residual_spread(nominal, channel_residuals(channels, run_with_effects(with_halved_tolerances(model), adjustments)));
}

} // namespace


Diagnosis diagnose(const std::filesystem::path& case_file, const DiagnosisOptions& options) {
  return diagnose(load_case(case_file), options);
}

Diagnosis diagnose(const LoadedCase& loaded, const DiagnosisOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  Diagnosis diagnosis;
  diagnosis.case_name = loaded.name;
  diagnosis.case_file = loaded.file;
  diagnosis.code_version = code_version();
  diagnosis.input_hash = diagnosis_input_hash(loaded, options);
  diagnosis.measured_source = options.measured ? options.measured->string() : "the case's comparisons";
  const std::string not_covered = sensitivities_not_covered(loaded.model);
  diagnosis.jacobian = options.jacobian == JacobianSource::run_differences ? "differences of runs"
                       : not_covered.empty() ? "the integrator's forward sensitivities"
                                             : "differences of runs: the forward sensitivities asked for do not cover this case (" +
                                                   not_covered + ")";
  const Results baseline = simulate(loaded.model);
  const std::vector<DiagnosisChannel> channels = diagnosis_channels(loaded, baseline, options.measured);

  // 1. Where it fails.
  std::vector<double> floors, spreads;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const DiagnosisChannel& channel = channels[c];
    ChannelDiagnosis evidence = channel_evidence(channel.measured, simulated_on_measured_samples(channel, baseline));
    evidence.name = channel.name;
    evidence.unit = channel.unit;
    evidence.measured_source = channel.measured_source;
    evidence.cfc = channel.cfc;
    // Unfiltered data count as filtered at the highest class their sampling carries (CFC 1000 at
    // 10 kHz; CFC 2 for a static test sampled at 10 Hz: cfc_filter needs CFC T < 0.24).
    const double interval = mean_interval(channel.measured);
    const double unfiltered_class = interval > 0.0 ? std::min(1000.0, 0.2 / interval) : 1000.0;
    evidence.noise_floor = noise_floor_rating(channel.measured, channel.cfc > 0.0 ? channel.cfc : unfiltered_class,
                                              1u + static_cast<unsigned>(c), 8, options.threads);
    floors.push_back(evidence.noise_floor.rating);
    spreads.push_back(evidence.noise_floor.spread);
    diagnosis.channels.push_back(std::move(evidence));
  }
  std::vector<double> ratings;
  for (const auto& channel : diagnosis.channels) ratings.push_back(channel.rating.overall);
  diagnosis.rating_before = weighted_rating(channels, ratings);
  diagnosis.noise_floor = weighted_rating(channels, floors);
  diagnosis.noise_floor_spread = weighted_rating(channels, spreads);
  diagnosis.noise_floor_tolerance = std::max(least_floor_tolerance, 3.0 * diagnosis.noise_floor_spread);
  // The impact energy where a contact's force and deflection are both measured.
  diagnosis.energy = impact_energy_balance(diagnosis.channels);

  // 2. and 3. Which effect, at each depth.
  Model model = loaded.model;
  std::vector<EnabledEffect> claims; // tentative until they reach the noise floor together
  std::vector<double> claim_uncertainties; // SI, per claim: of its first fitted parameter
  std::vector<EnabledEffect> record_claims; // claimed record corrections: they act on the runs, not the model
  std::set<std::string> enabled;
  for (const auto& effect : loaded.effects) enabled.insert(effect.type + " " + effect.on);
  for (int depth = 1; depth <= std::max(1, options.depth); ++depth) {
    SearchContext context =
        search_context(model, record_claims, channels, diagnosis.channels, loaded.units, options.max_evaluations, depth == 1);
    if (!diagnosis.searches.empty()) context.previous = &diagnosis.searches.back().candidates;
    context.jacobian = options.jacobian;
    context.targets = loaded.diagnosis_targets;
    context.screening = options.screening;
    DiagnosisSearch found = search_candidates(context, model, enabled, depth, options.threads, diagnosis.noise_floor,
                                              diagnosis.noise_floor_tolerance, options.ranks);
    // A best fit short of the noise floor where the runs do not resolve the noise (their spread at
    // half the tolerances): its residual is rugged there and the fits may have stopped in a minimum
    // of the integration's making. The leading candidates are fitted again from coarse starts.
    const CandidateDiagnosis* best = found.candidates.empty() ? nullptr : &found.candidates.front();
    if (best && best->error.empty() && best->objective_after > noise_objective_factor * context.noise_objective) {
      std::vector<EnabledEffect> at_best = record_claims;
      at_best.push_back(fitted_adjustment(*best, loaded.units));
      const double spread = half_tolerance_spread(model, at_best, channels, curve_residuals(channels, best->simulated));
      if (spread > numerical_spread_caution_fraction * context.noise_objective) {
        std::set<std::string> not_again = enabled;
        for (std::size_t k = coarse_refit_candidates; k < found.candidates.size(); ++k)
          not_again.insert(found.candidates[k].effect + " " + found.candidates[k].on);
        context.rugged = true;
        DiagnosisSearch again = search_candidates(context, model, not_again, depth, options.threads, diagnosis.noise_floor,
                                                  diagnosis.noise_floor_tolerance, options.ranks);
        diagnosis.coarse_starts.push_back({depth, spread / std::max(context.noise_objective, 1e-300)});
        if (!again.candidates.empty() && again.candidates.front().error.empty() &&
            again.candidates.front().objective_after < best->objective_after) {
          again.reason += format_numbers(" (the %.0f leading candidates fitted again from coarse starts: the runs at half "
                                         "their tolerances moved by %.3g times the noise's residual at the first fit)",
                                         static_cast<double>(coarse_refit_candidates), diagnosis.coarse_starts.back().spread);
          found = std::move(again);
        }
      }
    }
    const bool complete = found.verdict == "explained" || found.verdict == "parameter";
    const bool claimed = complete || found.verdict == "partly_explained";
    if (claimed) {
      const CandidateDiagnosis& best = found.candidates.front();
      const EnabledEffect effect = fitted_adjustment(best, loaded.units);
      claims.push_back(effect);
      claim_uncertainties.push_back(fitted_uncertainty(best, loaded.units));
      if (apply_adjustments(model, {effect}) != 0.0) record_claims.push_back(effect);
      enabled.insert(effect.type + " " + effect.on);
    }
    diagnosis.searches.push_back(std::move(found));
    if (!claimed || complete) break;
  }
  // Refit the finds together when there are several.
  if (claims.size() > 1) {
    const EffectFit joint = fit_effects(loaded.model, channels, claims, {},
                                        {.max_evaluations = 2 * options.max_evaluations, .base_run = &baseline, .refine = true,
                                         .threads = options.threads, .jacobian = options.jacobian});
    if (joint.error.empty()) {
      claims = joint.effects;
      for (std::size_t e = 0; e < claims.size(); ++e)
        for (const FittedParameter& parameter : joint.parameters[e])
          if (parameter.fitted) {
            claim_uncertainties[e] = parameter.uncertainty;
            break;
          }
    }
  }
  // The verdict: do the claims, together, bring the model to the noise floor? Only then are they
  // the fix; otherwise they are leads, and the fix stays empty.
  const DiagnosisSearch& last = diagnosis.searches.back();
  diagnosis.noise_objective = last.noise_objective;
  diagnosis.objective_before = diagnosis.searches.front().objective_before;
  diagnosis.objective_after = diagnosis.objective_before;
  diagnosis.rating_after = diagnosis.rating_before;
  std::vector<EnabledEffect> run_claims; // the claims of the run the numerical spread is measured at
  const Results* nominal = &baseline;
  Results with_claims;
  if (diagnosis.searches.front().verdict == "nothing_missing") {
    diagnosis.verdict = "nothing_missing";
    diagnosis.reason = diagnosis.searches.front().reason;
  } else if (!claims.empty()) {
    std::vector<Signal> curves;
    with_claims = run_with_effects(loaded.model, claims, &baseline);
    nominal = &with_claims;
    run_claims = claims;
    diagnosis.objective_after = sum_of_squares(channel_residuals(channels, with_claims, &curves));
    diagnosis.rating_after = weighted_rating(channels, channel_ratings(channels, curves));
    const bool at_floor = diagnosis.rating_after >= diagnosis.noise_floor - diagnosis.noise_floor_tolerance &&
                          diagnosis.objective_after <= noise_objective_factor * diagnosis.noise_objective;
    std::string names;
    for (const auto& effect : claims) names += (names.empty() ? "" : " and ") + effect.type + " on " + effect.on;
    diagnosis.reason = names + format_numbers(claims.size() == 1 ? " lifts the rating from %.3f to %.3f" : " lift the rating from %.3f to %.3f",
                                      diagnosis.rating_before, diagnosis.rating_after);
    const bool corrections_only =
        std::all_of(claims.begin(), claims.end(), [](const EnabledEffect& claim) { return find_correction(claim.type) != nullptr; });
    if (at_floor) {
      diagnosis.verdict = corrections_only ? "parameter" : "explained";
      diagnosis.reason += format_numbers(", at the noise floor (%.3f)", diagnosis.noise_floor);
      if (corrections_only) diagnosis.reason += ": a model value is off, not a mechanism missing";
      if (!last.alternatives.empty())
        diagnosis.reason += "; " + joined(last.alternatives) + (last.alternatives.size() == 1 ? " fits" : " fit") +
                            " as well: these data cannot tell them apart (the fix lists them as alternatives)";
      diagnosis.found = claims;
    } else {
      diagnosis.verdict = "unexplained";
      diagnosis.reason += format_numbers(" but leave %.2f times the noise's residual, short of the noise floor (%.3f): ",
                                 diagnosis.objective_after / std::max(diagnosis.noise_objective, 1e-300), diagnosis.noise_floor) +
                          (last.verdict == "partly_explained" ? "search deeper (--depth); " : "") +
                          "they are leads, not a fix (a wrong model value, or an effect outside the library)";
      for (std::size_t e = 0; e < claims.size(); ++e)
        diagnosis.leads.push_back(adjustment_json(loaded.model, claims[e], claim_uncertainties[e], loaded.units));
    }
  } else {
    diagnosis.verdict = "unexplained";
    diagnosis.reason = last.reason;
  }
  // 4. How finely the runs resolve the fits: the same model at half its tolerances.
  diagnosis.numerical_spread = half_tolerance_spread(loaded.model, run_claims, channels, channel_residuals(channels, *nominal));
  diagnosis.numerical_caution = numerical_spread_caution(diagnosis.numerical_spread, diagnosis.noise_objective);
  nlohmann::json effects = nlohmann::json::array(), corrections = nlohmann::json::array();
  for (std::size_t e = 0; e < diagnosis.found.size(); ++e)
    (find_correction(diagnosis.found[e].type) ? corrections : effects)
        .push_back(adjustment_json(loaded.model, diagnosis.found[e], claim_uncertainties[e], loaded.units));
  diagnosis.fix = {{"effects", effects}};
  if (!corrections.empty()) diagnosis.fix["parameters"] = corrections;
  // Equally good fixes: the last claim replaced by each alternative, as fitted in the last search.
  if (!diagnosis.found.empty())
    for (const CandidateDiagnosis& candidate : diagnosis.searches.back().candidates)
      if (std::count(diagnosis.searches.back().alternatives.begin(), diagnosis.searches.back().alternatives.end(),
                     candidate.effect + " " + candidate.on)) {
        diagnosis.fix["alternatives"].push_back(adjustment_json(loaded.model, fitted_adjustment(candidate, loaded.units),
                                                                fitted_uncertainty(candidate, loaded.units), loaded.units));
      }
  diagnosis.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return diagnosis;
}

} // namespace cvs
