#include "pipeline/diagnosis/diagnosis_search.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/effect_loader.hpp"
#include "pipeline/diagnosis/candidate_bytes.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/diagnosis/failure_evidence.hpp"
#include "pipeline/diagnosis/parameter_corrections.hpp"
#include "pipeline/diagnosis/residual_spectrum.hpp"
#include "pipeline/joined_names.hpp"
#include "pipeline/parallel_for.hpp"
#include "pipeline/ranks/rank_tasks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace cvs {

namespace {

// A claimed effect must lower the residual this much beyond what its parameters could by
// fitting noise: F = ((S_before - S_after) / p) / (S_after / (n_eff - p)).
constexpr double significant_f_statistic = 25.0;
// A claimed effect removes at least this share of the residual beyond the noise's.
constexpr double least_mended_share = 0.5;
// Why a candidate is not fitted: its probe left the compared channels as they were.
constexpr const char* untouched_channels = "does not change the compared channels";
// Candidates rated with ISO/TS 18571 besides those that fit as well as the best.
constexpr std::size_t rated_candidates = 5;
// Candidates whose information criteria differ by less than this fit equally well (Kass and
// Raftery 1995: a BIC difference below 6 is not strong evidence for either).
constexpr double equal_fit_criterion = 6.0;
// A candidate whose runs integrate is first fitted by one Levenberg-Marquardt iteration; it is
// fitted on to convergence when it is among the rated_candidates leading ones by its optimistic
// criterion, or when that criterion comes within this of the best one found (e^50 in likelihood:
// far beyond any ranking or alternative).
constexpr double screening_margin = 100.0;

// Schwarz's criterion over the independent samples: fewer parameters win a tie.
double schwarz_criterion(double objective, double independent_samples, std::size_t fitted) {
  const double samples = std::max(2.0, independent_samples);
  const double p = static_cast<double>(std::max<std::size_t>(1, fitted));
  return samples * std::log(std::max(objective, 1e-300) / samples) + p * std::log(samples);
}

std::size_t fitted_count(const CandidateDiagnosis& candidate) {
  std::size_t count = 0;
  for (const auto& parameter : candidate.parameters) count += parameter.fitted ? 1 : 0;
  return count;
}

double window_energy(const Signal& residual, double start, double end) {
  double sum = 0.0;
  for (std::size_t k = 0; k < residual.time.size(); ++k)
    if (residual.time[k] >= start - 1e-12 && residual.time[k] <= end + 1e-12) sum += residual.values[k] * residual.values[k];
  return sum;
}

// Spectrum amplitude of a residual nearest to a frequency (the largest within +-3 % of it).
// Throws when the residual's spectrum could not be taken.
double amplitude_near(const Residual& residual, double frequency) {
  if (!residual.spectrum_error.empty()) throw std::invalid_argument(residual.spectrum_error);
  const Spectrum& spectrum = residual.spectrum;
  double amplitude = 0.0;
  for (std::size_t k = 0; k < spectrum.frequency.size(); ++k)
    if (std::abs(spectrum.frequency[k] - frequency) <= 0.03 * frequency) amplitude = std::max(amplitude, spectrum.amplitude[k]);
  return amplitude;
}

// An effect of the library on an element, or a parameter correction of one.
struct Candidate {
  std::string type, on;
  const std::vector<EffectParameter>* parameters = nullptr;
  bool correction = false;
};

// Effects the search may add: every effect x element it attaches to, not already enabled, whose
// accelerometer (or segment's accelerometers) is among the compared channels when it is a sensor effect.
std::vector<Candidate> candidate_effects(const Model& model, const std::vector<DiagnosisChannel>& channels,
                                         const std::set<std::string>& enabled, const std::vector<std::string>& targets) {
  auto in_scope = [&](const std::string& kind) {
    return targets.empty() || std::find(targets.begin(), targets.end(), kind) != targets.end();
  };
  std::set<std::string> compared;
  for (const auto& channel : channels) compared.insert(channel.name);
  auto request_compared = [&](const OutputRequest& request) {
    for (std::size_t k = 0; k < request.components.size(); ++k) {
      const std::string name = request.channel_names.empty() ? request.name + "." + request.components[k] : request.channel_names[k];
      if (compared.count(name)) return true;
    }
    return false;
  };
  std::vector<Candidate> candidates;
  for (const EffectDescriptor& descriptor : effect_library()) {
    if (!in_scope(target_name(descriptor.target))) continue;
    const std::vector<std::string> names = element_names(model, descriptor.target);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty() || enabled.count(descriptor.type + " " + names[i])) continue;
      if (!descriptor.check(model, static_cast<int>(i)).empty()) continue;
      if (descriptor.target == EffectTarget::accelerometer && !request_compared(model.outputs[i])) continue;
      if (descriptor.target == EffectTarget::segment) {
        bool seen = false;
        for (const auto& request : model.outputs)
          if (request.kind == OutputRequest::Kind::accelerometer && request.segment == static_cast<int>(i) && request_compared(request))
            seen = true;
        if (!seen) continue;
      }
      candidates.push_back({descriptor.type, names[i], &descriptor.parameters, false});
    }
  }
  // Corrections of the model's values: every element they apply to (the probe drops those
  // that do not touch the compared channels).
  for (const ParameterCorrection& correction : parameter_corrections()) {
    if (!in_scope(correction_target_name(correction.target))) continue;
    const std::vector<std::string> names = correction_element_names(model, correction.target);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty() || enabled.count(correction.type + " " + names[i])) continue;
      if (!correction.check(model, static_cast<int>(i)).empty()) continue;
      candidates.push_back({correction.type, names[i], &adjustment_parameters(correction.type), true});
    }
  }
  return candidates;
}

EnabledEffect default_effect(const Candidate& candidate) {
  EnabledEffect effect{candidate.type, candidate.on, {}};
  for (std::size_t k = 0; k < candidate.parameters->size(); ++k) effect.parameters[k] = (*candidate.parameters)[k].default_value;
  return effect;
}

// The same effect with its fitted parameters three quarters up their bounds: a probe of
// whether it touches the compared channels at all.
EnabledEffect probe_effect(const Candidate& candidate) {
  EnabledEffect effect = default_effect(candidate);
  for (std::size_t k = 0; k < candidate.parameters->size(); ++k) {
    const EffectParameter& parameter = (*candidate.parameters)[k];
    if (!parameter.fitted) continue;
    effect.parameters[k] = parameter.logarithmic && parameter.lower > 0.0
                               ? parameter.lower * std::pow(parameter.upper / parameter.lower, 0.75)
                               : parameter.lower + 0.75 * (parameter.upper - parameter.lower);
  }
  return effect;
}

std::vector<ParameterEstimate> estimates(const EnabledEffect& effect, const std::vector<FittedParameter>& fitted,
                                         const UnitSystem& units) {
  std::vector<ParameterEstimate> list;
  const std::vector<EffectParameter>& parameters = adjustment_parameters(effect.type);
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const EffectParameter& parameter = parameters[k];
    const double factor = effect_parameter_factor(parameter, units);
    ParameterEstimate estimate;
    estimate.name = parameter.name;
    estimate.unit = effect_parameter_unit(parameter, units);
    estimate.value = effect.parameters[k] / factor;
    if (k < fitted.size()) {
      estimate.uncertainty = fitted[k].uncertainty / factor;
      estimate.fitted = fitted[k].fitted;
      estimate.at_bound = fitted[k].at_bound;
    }
    list.push_back(estimate);
  }
  return list;
}


std::vector<EnabledEffect> with_prior(const SearchContext& context, std::vector<EnabledEffect> adjustments) {
  adjustments.insert(adjustments.end(), context.prior.begin(), context.prior.end());
  return adjustments;
}

// `max_iterations` limits its Levenberg-Marquardt iterations (0: to convergence); `resumed` is the
// candidate's screening fit, which a full fit continues from.
CandidateDiagnosis diagnose_candidate(const SearchContext& context, const Candidate& candidate, int max_iterations,
                                      const CandidateDiagnosis* resumed = nullptr) {
  CandidateDiagnosis result;
  result.effect = candidate.type;
  result.on = candidate.on;
  result.correction = candidate.correction;
  result.objective_before = context.base_objective;
  result.rating_before = weighted_rating(*context.channels, context.base_ratings);
  try {
    // Does it touch the compared channels at all? (A deeper search knows from the last one: the
    // channels are the same, and an element that does not move them still does not.)
    const CandidateDiagnosis* before = nullptr;
    if (context.previous)
      for (const CandidateDiagnosis& earlier : *context.previous)
        if (earlier.effect == candidate.type && earlier.on == candidate.on) before = &earlier;
    if (before && before->error == untouched_channels) {
      result.error = untouched_channels;
      return result;
    }
    if (!before && !resumed) {
      const double probed = sum_of_squares(channel_residuals(
          *context.channels, run_with_effects(*context.base, with_prior(context, {probe_effect(candidate)}), &context.base_results)));
      if (std::abs(probed - context.base_objective) <= 1e-9 * std::max(context.base_objective, 1e-30)) {
        result.error = untouched_channels;
        result.evaluations = 1;
        return result;
      }
    }
    // Seeds from the evidence: a frequency parameter starts at each residual spectrum peak.
    std::vector<std::vector<EnabledEffect>> seeds;
    for (std::size_t k = 0; k < candidate.parameters->size(); ++k) {
      const EffectParameter& parameter = (*candidate.parameters)[k];
      if (parameter.dimension != "frequency" || !parameter.fitted) continue;
      for (const std::vector<SpectrumPeak>& peaks : context.base_peaks)
        for (std::size_t p = 0; p < std::min<std::size_t>(2, peaks.size()); ++p) {
          const double frequency = peaks[p].frequency;
          if (frequency < parameter.lower || frequency > parameter.upper) continue;
          EnabledEffect seed = default_effect(candidate);
          seed.parameters[k] = frequency;
          seeds.push_back({seed});
        }
    }
    // A deeper search starts where the last one left the candidate: adding one effect seldom
    // moves another's optimum far.
    if (before && before->error.empty()) seeds.push_back({fitted_adjustment(*before, *context.units)});
    // A screened candidate fitted further goes on from its screening fit.
    const EnabledEffect start = resumed ? fitted_adjustment(*resumed, *context.units) : default_effect(candidate);
    if (resumed) seeds.clear();
    // A correction starts at no change: the base model's own run.
    FitSettings settings{.max_evaluations = context.max_evaluations, .base_run = &context.base_results, .fixed = context.prior,
                         .jacobian = context.jacobian};
    settings.max_iterations = max_iterations;
    settings.refine = resumed != nullptr;
    settings.rugged = context.rugged;
    // The start's run is known: the base model's for a correction at no change, the screening fit's.
    std::vector<double> resumed_residuals;
    if (resumed) {
      resumed_residuals = curve_residuals(*context.channels, resumed->simulated);
      settings.start_residuals = &resumed_residuals;
      settings.start_curves = &resumed->simulated;
    } else if (candidate.correction) {
      settings.start_residuals = &context.base_residuals;
      settings.start_curves = &context.base_curves;
    }
    const EffectFit fit = fit_effects(*context.base, *context.channels, {start}, seeds, settings);
    result.evaluations = fit.evaluations + (before || resumed ? 0 : 1);
    if (!fit.error.empty()) {
      result.error = fit.error;
      return result;
    }
    if (fit.truncated) result.optimistic_objective = fit.optimistic_objective;
    result.parameters = estimates(fit.effects.front(), fit.parameters.front(), *context.units);
    for (const CorrelatedParameters& pair : fit.correlated)
      result.correlated.push_back(result.parameters[pair.parameter_a].name + " and " + result.parameters[pair.parameter_b].name +
                                  format_numbers(" (correlation %.2f)", pair.correlation));
    // The fit's own run at its optimum (its curves and objective), else a run of it.
    if (fit.curves.size() == context.channels->size()) {
      result.simulated = fit.curves;
      result.objective_after = fit.objective;
    } else {
      const Results results = run_with_effects(*context.base, with_prior(context, fit.effects), &context.base_results);
      result.objective_after = sum_of_squares(channel_residuals(*context.channels, results, &result.simulated));
    }
    // Rated (ISO/TS 18571) later, and only when it ranks near the best: rate_candidate.
    result.rating_after = std::numeric_limits<double>::quiet_NaN();
    const double p = static_cast<double>(std::max<std::size_t>(1, fitted_count(result)));
    const double dof = std::max(1.0, context.independent_samples - p);
    result.f_statistic = result.objective_after > 0.0
                             ? ((result.objective_before - result.objective_after) / p) / (result.objective_after / dof)
                             : std::numeric_limits<double>::infinity();
    result.information_criterion = schwarz_criterion(result.objective_after, context.independent_samples, fitted_count(result));
    // Evidence: windows mended, spectrum peaks removed.
    for (std::size_t c = 0; c < context.channels->size(); ++c) {
      const DiagnosisChannel& channel = (*context.channels)[c];
      const Residual before = residual_of(channel.measured, context.base_curves[c]);
      result.residuals.push_back(residual_of(channel.measured, result.simulated[c]));
      const Residual& after = result.residuals.back();
      const double total = window_energy(before.curve, before.curve.time.front(), before.curve.time.back());
      const ChannelDiagnosis& evidence = (*context.baseline)[c];
      for (std::size_t w = 0; w < std::min<std::size_t>(3, evidence.windows.size()); ++w) {
        const ErrorWindow& window = evidence.windows[w];
        if (window.share_of_error < 0.05 || total <= 0.0) continue;
        const double was = window_energy(before.curve, window.start, window.end);
        const double now = window_energy(after.curve, window.start, window.end);
        if (was > 0.0 && now < 0.5 * was)
          result.evidence.push_back(channel.name + ": window " + format_numbers("%.1f-%.1f ms", 1e3 * window.start, 1e3 * window.end) +
                                    format_numbers(" (%.0f %% of its error) mended, residual energy -%.0f %%", 100.0 * window.share_of_error,
                                           100.0 * (1.0 - now / was)));
      }
      for (std::size_t k = 0; k < std::min<std::size_t>(2, evidence.spectrum_peaks.size()); ++k) {
        const SpectrumPeak& peak = evidence.spectrum_peaks[k];
        const double was = amplitude_near(before, peak.frequency), now = amplitude_near(after, peak.frequency);
        if (was > 0.0 && now < 0.5 * was)
          result.evidence.push_back(channel.name + ": residual spectrum peak at " + format_numbers("%.0f Hz", peak.frequency) +
                                    format_numbers(" falls from %.3g to %.3g ", was, now) + channel.unit);
      }
    }
  } catch (const std::exception& error) {
    result.error = error.what();
  }
  return result;
}

// The candidate's ISO/TS 18571 ratings per channel and weighted, with the channels whose rating
// moved as evidence (first).
void rate_candidate(const SearchContext& context, CandidateDiagnosis& result) {
  const std::vector<double> ratings = channel_ratings(*context.channels, result.simulated);
  result.rating_after = weighted_rating(*context.channels, ratings);
  std::vector<std::string> moved;
  for (std::size_t c = 0; c < context.channels->size(); ++c) {
    const DiagnosisChannel& channel = (*context.channels)[c];
    result.channels.push_back({channel.name, context.base_ratings[c], ratings[c]});
    if (std::abs(ratings[c] - context.base_ratings[c]) >= 0.01)
      moved.push_back(channel.name + ": rating " + format_numbers("%.3f -> %.3f", context.base_ratings[c], ratings[c]));
  }
  result.evidence.insert(result.evidence.begin(), moved.begin(), moved.end());
}

// work(k) for every k < count, each filling the candidate results[slot(k)]: on threads, or with
// a session of several MPI ranks spread over them, every rank ending with every candidate.
template <class Slot, class Work>
void spread_candidate_work(std::size_t count, int threads, const MpiSession* ranks, std::vector<CandidateDiagnosis>& results,
                           const Slot& slot, const Work& work) {
  if (!ranks || ranks->size() < 2) {
    parallel_for(count, threads, work);
    return;
  }
  const std::vector<std::string> fitted = run_shared_tasks(*ranks, count, [&](std::size_t k) {
    work(k);
    return candidate_to_bytes(results[slot(k)]);
  });
  for (std::size_t k = 0; k < count; ++k) results[slot(k)] = candidate_from_bytes(fitted[k]);
}

} // namespace

std::string format_numbers(const char* pattern, double a, double b, double c) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

double weighted_rating(const std::vector<DiagnosisChannel>& channels, const std::vector<double>& ratings) {
  double sum = 0.0, weights = 0.0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    sum += channels[c].weight * ratings[c];
    weights += channels[c].weight;
  }
  return weights > 0.0 ? sum / weights : 0.0;
}

std::vector<double> channel_ratings(const std::vector<DiagnosisChannel>& channels, const std::vector<Signal>& curves) {
  std::vector<double> ratings;
  for (std::size_t c = 0; c < channels.size(); ++c)
    ratings.push_back(iso18571_rating(channels[c].measured.values, curves[c].values).overall);
  return ratings;
}

EnabledEffect fitted_adjustment(const CandidateDiagnosis& candidate, const UnitSystem& units) {
  EnabledEffect adjustment{candidate.effect, candidate.on, {}};
  const std::vector<EffectParameter>& parameters = adjustment_parameters(candidate.effect);
  for (std::size_t k = 0; k < candidate.parameters.size(); ++k)
    adjustment.parameters[k] = candidate.parameters[k].value * effect_parameter_factor(parameters[k], units);
  return adjustment;
}

double fitted_uncertainty(const CandidateDiagnosis& candidate, const UnitSystem& units) {
  if (candidate.parameters.empty()) return 0.0;
  return candidate.parameters.front().uncertainty * effect_parameter_factor(adjustment_parameters(candidate.effect).front(), units);
}

DiagnosisSearch search_candidates(const SearchContext& context, const Model& base_model, const std::set<std::string>& enabled,
                                  int depth, int threads, double noise_floor, double tolerance, const MpiSession* ranks) {
  DiagnosisSearch found;
  found.depth = depth;
  for (const auto& name : enabled) found.enabled_before.push_back(name);
  found.rating_before = weighted_rating(*context.channels, context.base_ratings);
  found.objective_before = context.base_objective;
  found.noise_objective = context.noise_objective;
  const double noise_limit = noise_objective_factor * context.noise_objective;
  // Nothing to explain: the residual is the noise's, so no candidate is fitted.
  if (context.base_objective <= noise_limit) {
    found.verdict = "nothing_missing";
    found.reason = format_numbers("the model already rates %.3f (noise floor %.3f) and its residual is %.2f times the noise's: "
                          "nothing is missing that these data can show",
                          found.rating_before, noise_floor, context.base_objective / std::max(context.noise_objective, 1e-300));
    return found;
  }
  const std::vector<Candidate> candidates = candidate_effects(base_model, *context.channels, enabled, context.targets);
  // The costliest fits first (most parameters, runs that integrate), so that the threads finish together.
  std::vector<std::size_t> order(candidates.size());
  std::vector<double> cost(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    order[i] = i;
    std::size_t fitted = 0;
    for (const EffectParameter& parameter : *candidates[i].parameters) fitted += parameter.fitted ? 1 : 0;
    cost[i] = static_cast<double>(fitted) * (reuses_base_run(*context.base, {default_effect(candidates[i])}) ? 0.05 : 1.0);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  // Screening: the candidates whose runs integrate get one Levenberg-Marquardt iteration first (the
  // others cost no runs and are fitted at once); only those that may still come near the best
  // criterion found are then fitted on to convergence.
  std::vector<CandidateDiagnosis> results(candidates.size());
  spread_candidate_work(candidates.size(), threads, ranks, results, [&](std::size_t k) { return order[k]; }, [&](std::size_t k) {
    const std::size_t i = order[k];
    results[i] = diagnose_candidate(context, candidates[i], context.screening && cost[i] >= 1.0 ? 1 : 0);
  });
  // Each candidate's criterion, optimistic for a screening fit; fitted on: those near the best
  // found, and the leading ones (so that the rated candidates are fitted to convergence).
  std::vector<double> optimistic(results.size(), std::numeric_limits<double>::infinity());
  double best_found = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CandidateDiagnosis& result = results[i];
    if (!result.error.empty()) continue;
    best_found = std::min(best_found, result.information_criterion);
    optimistic[i] = result.optimistic_objective < 0.0
                        ? result.information_criterion
                        : schwarz_criterion(result.optimistic_objective, context.independent_samples, fitted_count(result));
  }
  std::vector<std::size_t> leading(results.size());
  for (std::size_t i = 0; i < leading.size(); ++i) leading[i] = i;
  std::stable_sort(leading.begin(), leading.end(), [&](std::size_t a, std::size_t b) { return optimistic[a] < optimistic[b]; });
  std::vector<bool> lead(results.size(), false);
  for (std::size_t k = 0; k < std::min(rated_candidates, leading.size()); ++k) lead[leading[k]] = true;
  std::vector<std::size_t> refitted;
  for (const std::size_t i : order) {
    CandidateDiagnosis& result = results[i];
    if (!result.error.empty() || result.optimistic_objective < 0.0) continue;
    if (lead[i] || optimistic[i] <= best_found + screening_margin)
      refitted.push_back(i);
    else
      result.screened = true;
  }
  spread_candidate_work(refitted.size(), threads, ranks, results, [&](std::size_t k) { return refitted[k]; }, [&](std::size_t k) {
    const std::size_t i = refitted[k];
    const CandidateDiagnosis screening = results[i];
    results[i] = diagnose_candidate(context, candidates[i], 0, &screening);
    results[i].evaluations += screening.evaluations;
  });
  std::stable_sort(results.begin(), results.end(), [](const CandidateDiagnosis& a, const CandidateDiagnosis& b) {
    if (a.error.empty() != b.error.empty()) return a.error.empty();
    if (a.information_criterion != b.information_criterion) return a.information_criterion < b.information_criterion;
    return a.objective_after < b.objective_after;
  });
  // Ratings for the leading candidates and any that fit as well as the best (the others' ranks
  // are their criteria; an ISO/TS 18571 rating of a long curve costs as much as a run).
  std::vector<std::size_t> rated;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].error.empty() &&
        (i < rated_candidates || results[i].information_criterion - results.front().information_criterion < equal_fit_criterion))
      rated.push_back(i);
  spread_candidate_work(rated.size(), threads, ranks, results, [&](std::size_t k) { return rated[k]; },
                        [&](std::size_t k) { rate_candidate(context, results[rated[k]]); });
  found.candidates = std::move(results);
  const double threshold = noise_floor - tolerance;
  if (!found.candidates.empty() && found.candidates.front().error.empty()) {
    CandidateDiagnosis& best = found.candidates.front();
    const double ratio = best.objective_after / std::max(context.noise_objective, 1e-300);
    // Significant, and mending at least half of what the residual holds beyond the noise.
    const double excess = context.base_objective - context.noise_objective;
    if (best.f_statistic >= significant_f_statistic &&
        context.base_objective - best.objective_after >= least_mended_share * excess) {
      best.claimed = true;
      if (best.rating_after >= threshold && best.objective_after <= noise_limit) {
        found.verdict = best.correction ? "parameter" : "explained";
        found.reason = best.effect + " on " + best.on + format_numbers(" lifts the rating from %.3f to %.3f (noise floor %.3f)",
                                                               best.rating_before, best.rating_after, noise_floor) +
                       format_numbers(" and leaves %.2f times the noise's residual", ratio);
        // Others as good: the data cannot tell them from the best.
        for (std::size_t i = 1; i < found.candidates.size(); ++i) {
          const CandidateDiagnosis& other = found.candidates[i];
          if (other.error.empty() && other.objective_after <= noise_limit && other.rating_after >= threshold &&
              other.information_criterion - best.information_criterion < equal_fit_criterion)
            found.alternatives.push_back(other.effect + " " + other.on);
        }
        if (!found.alternatives.empty())
          found.reason += "; " + joined(found.alternatives) + " fit" + (found.alternatives.size() == 1 ? "s" : "") +
                          " as well: these data cannot tell them apart";
      } else {
        found.verdict = "partly_explained";
        found.reason = best.effect + " on " + best.on + format_numbers(" lifts the rating from %.3f to %.3f", best.rating_before, best.rating_after) +
                       format_numbers(" but leaves %.2f times the noise's residual (noise floor %.3f): another effect is missing", ratio, noise_floor);
      }
      return found;
    }
    found.verdict = "unexplained";
    found.reason = "no candidate explains this: the best, " + best.effect + " on " + best.on +
                   format_numbers(", reaches %.3f against a noise floor of %.3f", best.rating_after, noise_floor) +
                   format_numbers(" and leaves %.2f times the noise's residual", ratio);
    return found;
  }
  found.verdict = "unexplained";
  found.reason = "no candidate effect applies to the compared channels";
  return found;
}

SearchContext search_context(const Model& model, const std::vector<EnabledEffect>& prior, const std::vector<DiagnosisChannel>& channels,
                          const std::vector<ChannelDiagnosis>& baseline, const UnitSystem& units, int max_evaluations,
                          bool first_search) {
  SearchContext context;
  context.prior = prior;
  context.base = &model;
  context.channels = &channels;
  context.baseline = &baseline;
  context.units = &units;
  context.max_evaluations = max_evaluations;
  context.base_results = simulate(model);
  context.base_residuals = channel_residuals(channels, run_with_effects(model, prior, &context.base_results), &context.base_curves);
  context.base_objective = sum_of_squares(context.base_residuals);
  context.base_ratings = channel_ratings(channels, context.base_curves);
  // The residual's spectrum peaks at this depth: the baseline's, or what the previous finds left.
  for (std::size_t c = 0; c < channels.size(); ++c) {
    std::vector<SpectrumPeak> peaks = baseline[c].spectrum_peaks;
    if (!first_search) try {
        // The lowest frequency as the baseline's evidence takes it (pipeline/diagnosis/failure_evidence).
        const double nyquist = 0.5 / mean_interval(channels[c].measured);
        peaks = residual_spectrum_peaks(residual_of(channels[c].measured, context.base_curves[c]).curve, std::min(5.0, 0.1 * nyquist));
      } catch (const std::exception&) {
        // A residual whose spectrum cannot be taken keeps the baseline's peaks.
      }
    context.base_peaks.push_back(std::move(peaks));
  }
  context.independent_samples = effective_sample_count(channels);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const double sigma = baseline[c].noise_floor.sigma * channels[c].weight / channels[c].scale;
    context.noise_objective += sigma * sigma;
  }
  return context;
}

} // namespace cvs
