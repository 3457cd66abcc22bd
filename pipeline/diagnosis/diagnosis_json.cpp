#include "pipeline/diagnosis/diagnosis_json.hpp"

#include <cmath>
#include <utility>

namespace cvs {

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
                       {"evaluations", candidate.evaluations},
                       {"screened", candidate.screened}};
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
                          {"fix", diagnosis.fix},
                          {"jacobian", diagnosis.jacobian},
                          {"numerical_caution", diagnosis.numerical_caution}};
  document["coarse_starts"] = nlohmann::json::array();
  for (const Diagnosis::CoarseStart& start : diagnosis.coarse_starts)
    document["coarse_starts"].push_back({{"depth", start.depth}, {"spread", start.spread}});
  document["leads"] = diagnosis.leads;
  // The ratings, objectives and wall time, each under its member's name.
  constexpr std::pair<const char*, double Diagnosis::*> numbers[] = {
      {"rating_before", &Diagnosis::rating_before},     {"rating_after", &Diagnosis::rating_after},
      {"noise_floor", &Diagnosis::noise_floor},         {"noise_floor_spread", &Diagnosis::noise_floor_spread},
      {"noise_floor_tolerance", &Diagnosis::noise_floor_tolerance},
      {"objective_before", &Diagnosis::objective_before}, {"objective_after", &Diagnosis::objective_after},
      {"noise_objective", &Diagnosis::noise_objective}, {"numerical_spread", &Diagnosis::numerical_spread},
      {"wall_seconds", &Diagnosis::wall_seconds}};
  for (const auto& [key, member] : numbers) document[key] = diagnosis.*member;
  if (const auto& energy = diagnosis.energy)
    document["energy_balance"] = {{"channels", energy->channels},
                                  {"measured", {{"absorbed", energy->absorbed.measured}, {"returned", energy->returned.measured}}},
                                  {"simulated", {{"absorbed", energy->absorbed.simulated}, {"returned", energy->returned.simulated}}}};
  return document;
}

} // namespace cvs
