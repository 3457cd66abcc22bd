// What `cvs diagnose` finds (pipeline/diagnosis/diagnose.hpp), as plain data: where each channel
// fails, every candidate effect of every search with its fit and evidence, the verdict and the fix.
// The diagnosis page (reports/diagnosis_page.hpp) formats these values and computes none of its own.
#pragma once

#include "core/effects/effect.hpp"
#include "pipeline/diagnosis/corridor_windows.hpp"
#include "pipeline/diagnosis/curve_events.hpp"
#include "pipeline/diagnosis/noise_floor.hpp"
#include "pipeline/diagnosis/residual_spectrum.hpp"
#include "pipeline/metrics/iso18571.hpp"
#include "pipeline/signal/signal.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cvs {

// simulated − measured of one channel on the measured samples, and its amplitude spectrum.
struct Residual {
  Signal curve;
  Spectrum spectrum;          // amplitude_spectrum(curve); empty when it cannot be taken
  std::string spectrum_error; // why it cannot (amplitude_spectrum's message)
};

// Where one channel fails.
struct ChannelDiagnosis {
  std::string name, unit, measured_source;
  double cfc = 0.0;
  Signal measured, simulated;  // on the measured samples (simulated: baseline, filtered)
  Residual residual;           // of the baseline
  double inner_corridor = 0.0; // ISO/TS 18571 inner corridor half-width, 0.05·max|measured|
  Iso18571Rating rating{};
  double phase_shift = NAN;    // s, rating.phase_shift_samples times the sampling interval
  std::vector<ErrorWindow> windows;
  std::vector<EventTiming> events;
  std::vector<SpectrumPeak> spectrum_peaks; // of the residual
  NoiseFloor noise_floor{};
};

struct ParameterEstimate {
  std::string name, unit;
  double value = 0.0, uncertainty = 0.0; // in the case's units
  bool fitted = false, at_bound = false;
};

struct ChannelChange {
  std::string channel;
  double rating_before = 0.0, rating_after = 0.0;
};

struct CandidateDiagnosis {
  std::string effect, on;              // an effect of the library, or a parameter correction
  bool correction = false;             // a model value off (pipeline/diagnosis/parameter_corrections)
  double information_criterion = 0.0;  // BIC: n_eff ln(S / n_eff) + p ln(n_eff); the ranking key
  std::vector<std::string> correlated; // fitted parameters the data cannot separate (|rho| > 0.9)
  std::vector<ParameterEstimate> parameters;
  double rating_before = 0.0, rating_after = 0.0;
  double objective_before = 0.0, objective_after = 0.0;
  double f_statistic = 0.0;
  bool claimed = false;
  std::vector<ChannelChange> channels;
  std::vector<std::string> evidence;   // windows mended, spectrum peaks removed, events corrected
  std::vector<Signal> simulated;       // per diagnosed channel, with the fitted effect
  std::vector<Residual> residuals;     // per diagnosed channel, of `simulated`
  int evaluations = 0;
  // Screened: its fit stopped after one Levenberg-Marquardt iteration, as even its optimistic
  // objective (optimistic_objective, EffectFit) would leave it far behind the best candidate and
  // out of the leading five; its parameters and criterion are those of that iteration.
  bool screened = false;
  double optimistic_objective = -1.0; // of a fit stopped early (< 0: it ran to convergence)
  std::string error;
};

// One search for a missing effect (depth 1, then with the previous finds enabled).
struct DiagnosisSearch {
  int depth = 1;
  std::vector<std::string> enabled_before; // "type on" of effects already added
  double rating_before = 0.0;
  double objective_before = 0.0; // sum of squares of the normalised residuals
  double noise_objective = 0.0;  // what the data's noise alone would leave
  std::vector<CandidateDiagnosis> candidates; // best first (lowest information criterion; screened ones after the rest)
  // Candidates that fit as well as the best (BIC within 6, also at the noise's residual): the data
  // cannot tell them apart ("type on").
  std::vector<std::string> alternatives;
  // explained (to the noise floor), partly_explained (the best is claimed, more is missing),
  // parameter (as explained, the best being a parameter correction),
  // nothing_missing (the residual is the noise's: no candidate fitted) or unexplained (nothing
  // claimed: nothing in the library mends it).
  std::string verdict, reason;
};

// One quantity of the impact energy balance.
struct EnergyQuantity {
  double measured = 0.0, simulated = 0.0;
  double difference = 0.0; // simulated − measured
};

// The impact energy balance where a contact's force and deflection are both measured
// (pipeline/metrics/energy_balance.hpp), in the channels' force × deflection unit.
struct EnergyBalance {
  std::string channels; // "force channel / deflection channel"
  EnergyQuantity absorbed, returned;
  EnergyQuantity dissipated; // absorbed − returned
  EnergyQuantity maximum_deflection, time_of_maximum_deflection;
};

// Verdicts whose fix may be pasted: a missing effect found, or a model value corrected.
inline bool verdict_offers_fix(const std::string& verdict) { return verdict == "explained" || verdict == "parameter"; }
// Verdicts that leave the model at the noise floor once the fix (if any) is in.
inline bool verdict_reaches_floor(const std::string& verdict) {
  return verdict_offers_fix(verdict) || verdict == "nothing_missing";
}

struct Diagnosis {
  std::string case_name;
  std::filesystem::path case_file;
  std::string measured_source;
  std::string code_version;
  std::string input_hash; // pipeline/diagnosis/diagnosis_reuse.hpp: the same inputs give the same key
  std::vector<ChannelDiagnosis> channels;
  std::optional<EnergyBalance> energy;
  double rating_before = 0.0;
  double noise_floor = 0.0, noise_floor_spread = 0.0, noise_floor_tolerance = 0.0;
  // explained: the claimed effects (with any corrections), together, bring the model to the noise
  // floor (they are the fix); parameter: as explained with corrections of model values only (the
  // fix gives the corrected values); nothing_missing: the model's residual is already the noise's (nothing was fitted);
  // unexplained: nothing reaches the floor (a wrong model value, or physics outside the library):
  // the fix is empty and the best partial claims are leads.
  std::string verdict, reason;
  std::vector<DiagnosisSearch> searches;
  std::vector<EnabledEffect> found;            // the fix's effects and corrections, jointly refitted (SI); only when explained or parameter
  // {"effects": [...], "parameters": [...]} in the case's units, empty unless explained or parameter;
  // "alternatives": fixes that fit as well (the data cannot tell them apart).
  nlohmann::json fix;
  nlohmann::json leads = nlohmann::json::array(); // "effects" entries of the claims short of the floor (case units)
  double rating_after = 0.0;                   // with the fix enabled (unexplained: with the leads)
  double objective_before = 0.0, objective_after = 0.0, noise_objective = 0.0;
  // The model's runs at half their tolerances against the nominal ones, in the objective's units
  // (pipeline/diagnosis/numerical_spread), with the model as fixed (or as given when nothing was
  // claimed); the caution when that spread limits the fits (empty otherwise).
  double numerical_spread = 0.0;
  std::string numerical_caution;
  // The searches whose best fit stopped short of the noise floor where the runs do not resolve the
  // noise (their spread there over the noise's residual above numerical_spread_caution_fraction):
  // their leading candidates were fitted again from a coarse sampling of their bounds.
  struct CoarseStart {
    int depth = 0;
    double spread = 0.0; // over the noise's residual
  };
  std::vector<CoarseStart> coarse_starts;
  double wall_seconds = 0.0;
  // Where the fits' Jacobians came from, and why differences where sensitivities were asked for.
  std::string jacobian;
};

} // namespace cvs
