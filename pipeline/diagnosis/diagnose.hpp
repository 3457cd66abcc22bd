// `cvs diagnose`: where a case's simulation fails against measured curves, which effect of the
// library (core/effects/) is missing, and the JSON fragment that adds it.
//
// 1. Where it fails: per channel the ISO/TS 18571 rating, the windows where the residual leaves
//    the inner corridor (ranked by their share of the error), event timing simulated vs measured,
//    the residual's spectrum peaks, an impact energy balance where force and deflection are both
//    measured, and the noise floor (the rating a perfect model would reach on these data).
// 2. Which effect: every candidate (effect x element it can attach to, touching the compared
//    channels) is fitted (pipeline/effect_fit) in parallel and ranked by the rating it reaches.
//    The best candidate is claimed only when its fall of the residual is significant (F test) and
//    mends at least half of what the residual holds beyond the noise; the verdict is "explained"
//    when the claimed effects together bring the rating to the noise floor and the residual to
//    the noise's (twice the sum of squares the estimated noise gives), else "unexplained", never
//    a forced guess. A baseline whose residual is already the noise's has nothing to explain.
// 3. The fix: the "effects" entries of the claimed effects with their fitted values; depth 2
//    repeats the search with the first one enabled, then refits both together.
#pragma once

#include "pipeline/diagnosis/corridor_windows.hpp"
#include "pipeline/diagnosis/curve_events.hpp"
#include "pipeline/diagnosis/diagnosis_channels.hpp"
#include "pipeline/metrics/energy_balance.hpp"
#include "pipeline/metrics/iso18571.hpp"
#include "pipeline/diagnosis/noise_floor.hpp"
#include "pipeline/diagnosis/residual_spectrum.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cvs {

struct DiagnosisOptions {
  std::optional<std::filesystem::path> measured; // an ISO-MME folder; else the case's comparisons
  int depth = 1;
  int threads = 2;
  int max_evaluations = 90; // per candidate fit
};

// Where one channel fails.
struct ChannelDiagnosis {
  std::string name, unit, measured_source;
  double cfc = 0.0;
  Signal measured, simulated;  // on the measured samples (simulated: baseline, filtered)
  Iso18571Rating rating{};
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
  std::string effect, on;
  std::vector<ParameterEstimate> parameters;
  double rating_before = 0.0, rating_after = 0.0;
  double objective_before = 0.0, objective_after = 0.0;
  double f_statistic = 0.0;
  bool claimed = false;
  std::vector<ChannelChange> channels;
  std::vector<std::string> evidence;   // windows mended, spectrum peaks removed, events corrected
  std::vector<Signal> simulated;       // per diagnosed channel, with the fitted effect
  int evaluations = 0;
  std::string error;
};

// One search for a missing effect (depth 1, then with the previous finds enabled).
struct DiagnosisSearch {
  int depth = 1;
  std::vector<std::string> enabled_before; // "type on" of effects already added
  double rating_before = 0.0;
  double objective_before = 0.0; // sum of squares of the normalised residuals
  double noise_objective = 0.0;  // what the data's noise alone would leave
  std::vector<CandidateDiagnosis> candidates; // best first
  // explained (to the noise floor), partly_explained (the best is claimed, more is missing) or
  // unexplained (nothing claimed: nothing missing, or nothing in the library mends it).
  std::string verdict, reason;
};

struct Diagnosis {
  std::string case_name;
  std::filesystem::path case_file;
  std::string measured_source;
  std::string code_version;
  std::vector<ChannelDiagnosis> channels;
  std::optional<ImpactEnergy> measured_energy, simulated_energy;
  std::string energy_channels; // "force channel / deflection channel"
  double rating_before = 0.0;
  double noise_floor = 0.0, noise_floor_spread = 0.0, noise_floor_tolerance = 0.0;
  std::string verdict, reason;  // explained: the finds bring the model to the noise floor
  std::vector<DiagnosisSearch> searches;
  std::vector<EnabledEffect> found;            // claimed effects, jointly refitted (SI)
  nlohmann::json fix;                          // {"effects": [...]} in the case's units
  double rating_after = 0.0;                   // with every found effect enabled
  double objective_before = 0.0, objective_after = 0.0, noise_objective = 0.0;
  double wall_seconds = 0.0;
};

Diagnosis diagnose(const std::filesystem::path& case_file, const DiagnosisOptions& options);

nlohmann::json to_json(const Diagnosis& diagnosis);

} // namespace cvs
