#include "pipeline/diagnosis/diagnose.hpp"

#include "core/simulate.hpp"
#include "pipeline/case/case_loader.hpp"
#include "pipeline/case/effect_loader.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/diagnosis/diagnosis_reuse.hpp"
#include "pipeline/diagnosis/effect_fit.hpp"
#include "pipeline/diagnosis/failure_evidence.hpp"
#include "pipeline/diagnosis/parameter_corrections.hpp"
#include "pipeline/diagnosis/residual_spectrum.hpp"
#include "pipeline/joined_names.hpp"
#include "pipeline/version.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

namespace cvs {

namespace {

// A claimed effect must lower the residual this much beyond what its parameters could by
// fitting noise: F = ((S_before - S_after) / p) / (S_after / (n_eff - p)).
constexpr double significant_f_statistic = 25.0;
// Fraction of the noise floor's spread (and at least this rating) counted as reaching it.
constexpr double least_floor_tolerance = 0.02;
// A residual within this multiple of the noise's own sum of squares is noise (the lab's offsets
// and the estimate's scatter take some of the margin).
constexpr double noise_objective_factor = 2.0;
// A claimed effect removes at least this share of the residual beyond the noise's.
constexpr double least_mended_share = 0.5;
// Why a candidate is not fitted: its probe left the compared channels as they were.
constexpr const char* untouched_channels = "does not change the compared channels";
// Candidates rated with ISO/TS 18571 besides those that fit as well as the best.
constexpr std::size_t rated_candidates = 5;
// Candidates whose information criteria differ by less than this fit equally well (Kass and
// Raftery 1995: a BIC difference below 6 is not strong evidence for either).
constexpr double equal_fit_criterion = 6.0;

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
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
                                         const std::set<std::string>& enabled) {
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
};

// An effect's "effects" entry, or a correction's "parameters" entry, in the case's units.
nlohmann::json adjustment_json(const Model& model, const EnabledEffect& adjustment, double uncertainty, const UnitSystem& units) {
  if (find_correction(adjustment.type)) return correction_to_json(model, adjustment, uncertainty, units);
  return effect_to_json(adjustment, units);
}

std::vector<EnabledEffect> with_prior(const SearchContext& context, std::vector<EnabledEffect> adjustments) {
  adjustments.insert(adjustments.end(), context.prior.begin(), context.prior.end());
  return adjustments;
}

CandidateDiagnosis diagnose_candidate(const SearchContext& context, const Candidate& candidate) {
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
    if (!before) {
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
    if (before && before->error.empty()) {
      EnabledEffect seed = default_effect(candidate);
      for (std::size_t k = 0; k < before->parameters.size(); ++k)
        seed.parameters[k] = before->parameters[k].value * effect_parameter_factor((*candidate.parameters)[k], *context.units);
      seeds.push_back({seed});
    }
    // A correction starts at no change: the base model's own run.
    FitSettings settings{.max_evaluations = context.max_evaluations, .base_run = &context.base_results, .fixed = context.prior};
    if (candidate.correction) {
      settings.start_residuals = &context.base_residuals;
      settings.start_curves = &context.base_curves;
    }
    const EffectFit fit = fit_effects(*context.base, *context.channels, {default_effect(candidate)}, seeds, settings);
    result.evaluations = fit.evaluations + (before ? 0 : 1);
    if (!fit.error.empty()) {
      result.error = fit.error;
      return result;
    }
    result.parameters = estimates(fit.effects.front(), fit.parameters.front(), *context.units);
    for (const CorrelatedParameters& pair : fit.correlated)
      result.correlated.push_back(result.parameters[pair.parameter_a].name + " and " + result.parameters[pair.parameter_b].name +
                                  format(" (correlation %.2f)", pair.correlation));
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
    std::size_t fitted_count = 0;
    for (const auto& parameter : result.parameters) fitted_count += parameter.fitted ? 1 : 0;
    const double p = static_cast<double>(std::max<std::size_t>(1, fitted_count));
    const double dof = std::max(1.0, context.independent_samples - p);
    result.f_statistic = result.objective_after > 0.0
                             ? ((result.objective_before - result.objective_after) / p) / (result.objective_after / dof)
                             : std::numeric_limits<double>::infinity();
    // Schwarz's criterion over the independent samples: fewer parameters win a tie.
    const double samples = std::max(2.0, context.independent_samples);
    result.information_criterion = samples * std::log(std::max(result.objective_after, 1e-300) / samples) + p * std::log(samples);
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
          result.evidence.push_back(channel.name + ": window " + format("%.1f-%.1f ms", 1e3 * window.start, 1e3 * window.end) +
                                    format(" (%.0f %% of its error) mended, residual energy -%.0f %%", 100.0 * window.share_of_error,
                                           100.0 * (1.0 - now / was)));
      }
      for (std::size_t k = 0; k < std::min<std::size_t>(2, evidence.spectrum_peaks.size()); ++k) {
        const SpectrumPeak& peak = evidence.spectrum_peaks[k];
        const double was = amplitude_near(before, peak.frequency), now = amplitude_near(after, peak.frequency);
        if (was > 0.0 && now < 0.5 * was)
          result.evidence.push_back(channel.name + ": residual spectrum peak at " + format("%.0f Hz", peak.frequency) +
                                    format(" falls from %.3g to %.3g ", was, now) + channel.unit);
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
      moved.push_back(channel.name + ": rating " + format("%.3f -> %.3f", context.base_ratings[c], ratings[c]));
  }
  result.evidence.insert(result.evidence.begin(), moved.begin(), moved.end());
}

// Runs `work(i)` for i < count on `threads` threads.
template <class Work>
void in_parallel(std::size_t count, int threads, const Work& work) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) work(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

DiagnosisSearch search(const SearchContext& context, const Model& base_model, const std::set<std::string>& enabled,
                       int depth, int threads, double noise_floor, double tolerance) {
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
    found.reason = format("the model already rates %.3f (noise floor %.3f) and its residual is %.2f times the noise's: "
                          "nothing is missing that these data can show",
                          found.rating_before, noise_floor, context.base_objective / std::max(context.noise_objective, 1e-300));
    return found;
  }
  const std::vector<Candidate> candidates = candidate_effects(base_model, *context.channels, enabled);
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
  std::vector<CandidateDiagnosis> results(candidates.size());
  in_parallel(candidates.size(), threads, [&](std::size_t k) { results[order[k]] = diagnose_candidate(context, candidates[order[k]]); });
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
  in_parallel(rated.size(), threads, [&](std::size_t k) { rate_candidate(context, results[rated[k]]); });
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
        found.reason = best.effect + " on " + best.on + format(" lifts the rating from %.3f to %.3f (noise floor %.3f)",
                                                               best.rating_before, best.rating_after, noise_floor) +
                       format(" and leaves %.2f times the noise's residual", ratio);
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
        found.reason = best.effect + " on " + best.on + format(" lifts the rating from %.3f to %.3f", best.rating_before, best.rating_after) +
                       format(" but leaves %.2f times the noise's residual (noise floor %.3f): another effect is missing", ratio, noise_floor);
      }
      return found;
    }
    found.verdict = "unexplained";
    found.reason = "no candidate explains this: the best, " + best.effect + " on " + best.on +
                   format(", reaches %.3f against a noise floor of %.3f", best.rating_after, noise_floor) +
                   format(" and leaves %.2f times the noise's residual", ratio);
    return found;
  }
  found.verdict = "unexplained";
  found.reason = "no candidate effect applies to the compared channels";
  return found;
}

SearchContext context_for(const Model& model, const std::vector<EnabledEffect>& prior, const std::vector<DiagnosisChannel>& channels,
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
        context_for(model, record_claims, channels, diagnosis.channels, loaded.units, options.max_evaluations, depth == 1);
    if (!diagnosis.searches.empty()) context.previous = &diagnosis.searches.back().candidates;
    DiagnosisSearch found = search(context, model, enabled, depth, options.threads, diagnosis.noise_floor,
                                   diagnosis.noise_floor_tolerance);
    const bool complete = found.verdict == "explained" || found.verdict == "parameter";
    const bool claimed = complete || found.verdict == "partly_explained";
    if (claimed) {
      const CandidateDiagnosis& best = found.candidates.front();
      EnabledEffect effect{best.effect, best.on, {}};
      const std::vector<EffectParameter>& parameters = adjustment_parameters(best.effect);
      for (std::size_t k = 0; k < best.parameters.size(); ++k)
        effect.parameters[k] = best.parameters[k].value * effect_parameter_factor(parameters[k], loaded.units);
      claims.push_back(effect);
      claim_uncertainties.push_back(best.parameters.empty() ? 0.0
                                                            : best.parameters.front().uncertainty *
                                                                  effect_parameter_factor(parameters.front(), loaded.units));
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
                                         .threads = options.threads});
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
  if (diagnosis.searches.front().verdict == "nothing_missing") {
    diagnosis.verdict = "nothing_missing";
    diagnosis.reason = diagnosis.searches.front().reason;
  } else if (!claims.empty()) {
    std::vector<Signal> curves;
    diagnosis.objective_after = sum_of_squares(channel_residuals(channels, run_with_effects(loaded.model, claims, &baseline), &curves));
    diagnosis.rating_after = weighted_rating(channels, channel_ratings(channels, curves));
    const bool at_floor = diagnosis.rating_after >= diagnosis.noise_floor - diagnosis.noise_floor_tolerance &&
                          diagnosis.objective_after <= noise_objective_factor * diagnosis.noise_objective;
    std::string names;
    for (const auto& effect : claims) names += (names.empty() ? "" : " and ") + effect.type + " on " + effect.on;
    diagnosis.reason = names + format(claims.size() == 1 ? " lifts the rating from %.3f to %.3f" : " lift the rating from %.3f to %.3f",
                                      diagnosis.rating_before, diagnosis.rating_after);
    const bool corrections_only =
        std::all_of(claims.begin(), claims.end(), [](const EnabledEffect& claim) { return find_correction(claim.type) != nullptr; });
    if (at_floor) {
      diagnosis.verdict = corrections_only ? "parameter" : "explained";
      diagnosis.reason += format(", at the noise floor (%.3f)", diagnosis.noise_floor);
      if (corrections_only) diagnosis.reason += ": a model value is off, not a mechanism missing";
      if (!last.alternatives.empty())
        diagnosis.reason += "; " + joined(last.alternatives) + (last.alternatives.size() == 1 ? " fits" : " fit") +
                            " as well: these data cannot tell them apart (the fix lists them as alternatives)";
      diagnosis.found = claims;
    } else {
      diagnosis.verdict = "unexplained";
      diagnosis.reason += format(" but leave %.2f times the noise's residual, short of the noise floor (%.3f): ",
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
        EnabledEffect alternative{candidate.effect, candidate.on, {}};
        const std::vector<EffectParameter>& parameters = adjustment_parameters(candidate.effect);
        for (std::size_t k = 0; k < candidate.parameters.size(); ++k)
          alternative.parameters[k] = candidate.parameters[k].value * effect_parameter_factor(parameters[k], loaded.units);
        const double uncertainty = candidate.parameters.empty() ? 0.0
                                   : candidate.parameters.front().uncertainty * effect_parameter_factor(parameters.front(), loaded.units);
        diagnosis.fix["alternatives"].push_back(adjustment_json(loaded.model, alternative, uncertainty, loaded.units));
      }
  diagnosis.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return diagnosis;
}

namespace {

nlohmann::json candidate_json(const CandidateDiagnosis& candidate) {
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& parameter : candidate.parameters) {
    nlohmann::json entry{{"value", parameter.value}, {"unit", parameter.unit}, {"fitted", parameter.fitted}};
    if (parameter.fitted) entry["uncertainty"] = parameter.uncertainty;
    if (parameter.at_bound) entry["at_bound"] = true;
    parameters[parameter.name] = entry;
  }
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& change : candidate.channels)
    channels.push_back({{"channel", change.channel}, {"rating_before", change.rating_before}, {"rating_after", change.rating_after}});
  nlohmann::json entry{{"effect", candidate.effect},
                       {"on", candidate.on},
                       {"kind", candidate.correction ? "parameter" : "effect"},
                       {"information_criterion", candidate.information_criterion},
                       {"correlated", candidate.correlated},
                       {"parameters", parameters},
                       {"rating_before", candidate.rating_before},
                       {"rating_after", candidate.rating_after},
                       {"objective_before", candidate.objective_before},
                       {"objective_after", candidate.objective_after},
                       {"f_statistic", std::isfinite(candidate.f_statistic) ? candidate.f_statistic : 1e300},
                       {"claimed", candidate.claimed},
                       {"channels", channels},
                       {"evidence", candidate.evidence},
                       {"evaluations", candidate.evaluations}};
  if (!candidate.error.empty()) entry["error"] = candidate.error;
  return entry;
}


} // namespace

nlohmann::json to_json(const Diagnosis& diagnosis) {
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& channel : diagnosis.channels) {
    nlohmann::json windows = nlohmann::json::array(), events = nlohmann::json::array(), peaks = nlohmann::json::array();
    for (const auto& window : channel.windows)
      windows.push_back({{"start", window.start}, {"end", window.end}, {"share_of_error", window.share_of_error},
                         {"peak_residual", window.peak_residual}, {"mean_residual", window.mean_residual}});
    for (const auto& event : channel.events)
      events.push_back({{"kind", event.kind}, {"measured_time", event.measured_time}, {"simulated_time", event.simulated_time},
                        {"measured_value", event.measured_value}, {"simulated_value", event.simulated_value},
                        {"time_error", event.time_error}});
    for (const auto& peak : channel.spectrum_peaks)
      peaks.push_back({{"frequency", peak.frequency}, {"amplitude", peak.amplitude}, {"share", peak.share}});
    channels.push_back({{"channel", channel.name},
                        {"unit", channel.unit},
                        {"measured", channel.measured_source},
                        {"cfc", channel.cfc},
                        {"rating", {{"overall", channel.rating.overall}, {"corridor", channel.rating.corridor},
                                    {"phase", channel.rating.phase}, {"magnitude", channel.rating.magnitude},
                                    {"slope", channel.rating.slope}, {"grade", channel.rating.grade}}},
                        {"noise_floor", {{"rating", channel.noise_floor.rating}, {"spread", channel.noise_floor.spread},
                                         {"sigma", channel.noise_floor.sigma}}},
                        {"windows", windows},
                        {"events", events},
                        {"residual_spectrum_peaks", peaks}});
  }
  nlohmann::json searches = nlohmann::json::array();
  for (const auto& found : diagnosis.searches) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const auto& candidate : found.candidates) candidates.push_back(candidate_json(candidate));
    searches.push_back({{"depth", found.depth}, {"enabled_before", found.enabled_before}, {"rating_before", found.rating_before},
                        {"objective_before", found.objective_before}, {"noise_objective", found.noise_objective},
                        {"verdict", found.verdict}, {"reason", found.reason}, {"alternatives", found.alternatives},
                        {"candidates", candidates}});
  }
  nlohmann::json document{{"case", diagnosis.case_name},
                          {"case_file", diagnosis.case_file.string()},
                          {"measured", diagnosis.measured_source},
                          {"code_version", diagnosis.code_version},
                          {"input_hash", diagnosis.input_hash},
                          {"verdict", diagnosis.verdict},
                          {"reason", diagnosis.reason},
                          {"channels", channels},
                          {"candidates", searches.empty() ? nlohmann::json::array() : searches.front()["candidates"]},
                          {"searches", searches},
                          {"fix", diagnosis.fix}};
  document["leads"] = diagnosis.leads;
  // The ratings, objectives and wall time, each under its member's name.
  constexpr std::pair<const char*, double Diagnosis::*> numbers[] = {
      {"rating_before", &Diagnosis::rating_before},     {"rating_after", &Diagnosis::rating_after},
      {"noise_floor", &Diagnosis::noise_floor},         {"noise_floor_spread", &Diagnosis::noise_floor_spread},
      {"noise_floor_tolerance", &Diagnosis::noise_floor_tolerance},
      {"objective_before", &Diagnosis::objective_before}, {"objective_after", &Diagnosis::objective_after},
      {"noise_objective", &Diagnosis::noise_objective}, {"wall_seconds", &Diagnosis::wall_seconds}};
  for (const auto& [key, member] : numbers) document[key] = diagnosis.*member;
  if (const auto& energy = diagnosis.energy)
    document["energy_balance"] = {{"channels", energy->channels},
                                  {"measured", {{"absorbed", energy->absorbed.measured}, {"returned", energy->returned.measured}}},
                                  {"simulated", {{"absorbed", energy->absorbed.simulated}, {"returned", energy->returned.simulated}}}};
  return document;
}

} // namespace cvs
