#include "pipeline/diagnosis/failure_evidence.hpp"
#include "pipeline/metrics/iso18571.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace cvs {

namespace {

double peak_magnitude(const Signal& signal) {
  double peak = 0.0;
  for (const double value : signal.values)
    if (std::isfinite(value)) peak = std::max(peak, std::abs(value));
  return peak;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

EnergyQuantity quantity(double measured, double simulated) { return {measured, simulated, simulated - measured}; }

} // namespace

double mean_interval(const Signal& signal) {
  return signal.time.size() > 1 ? (signal.time.back() - signal.time.front()) / (signal.time.size() - 1) : 0.0;
}

Residual residual_of(const Signal& measured, const Signal& simulated) {
  if (simulated.values.size() != measured.values.size())
    throw std::invalid_argument("residual_of: the simulated curve is not on the measured samples");
  Residual residual;
  residual.curve = {measured.time, measured.values};
  for (std::size_t k = 0; k < residual.curve.values.size(); ++k)
    residual.curve.values[k] = simulated.values[k] - measured.values[k];
  try {
    residual.spectrum = amplitude_spectrum(residual.curve);
  } catch (const std::exception& error) {
    residual.spectrum_error = error.what();
  }
  return residual;
}

ChannelDiagnosis channel_evidence(const Signal& measured, const Signal& simulated) {
  ChannelDiagnosis evidence;
  evidence.measured = measured;
  evidence.simulated = simulated;
  evidence.rating = iso18571_rating(measured.values, simulated.values);
  evidence.windows = corridor_exceedances(measured, simulated);
  evidence.events = match_events(measured, simulated);
  evidence.residual = residual_of(measured, simulated);
  evidence.inner_corridor = iso18571_inner_corridor_fraction * peak_magnitude(measured);
  // From 5 Hz up (below, the residual is the curve's own shape), or from a tenth of Nyquist for
  // slowly sampled records (a static test at 10 Hz).
  const double interval = mean_interval(measured);
  const double nyquist = interval > 0.0 ? 0.5 / interval : 0.0;
  evidence.spectrum_peaks = residual_spectrum_peaks(evidence.residual.curve, std::min(5.0, 0.1 * nyquist));
  if (measured.time.size() > 1) evidence.phase_shift = evidence.rating.phase_shift_samples * interval;
  return evidence;
}

EnergyBalance energy_balance(const std::string& channels, const ImpactEnergy& measured, const ImpactEnergy& simulated) {
  EnergyBalance balance;
  balance.channels = channels;
  balance.absorbed = quantity(measured.absorbed, simulated.absorbed);
  balance.returned = quantity(measured.returned, simulated.returned);
  balance.dissipated = quantity(measured.absorbed - measured.returned, simulated.absorbed - simulated.returned);
  balance.maximum_deflection = quantity(measured.maximum_deflection, simulated.maximum_deflection);
  balance.time_of_maximum_deflection = quantity(measured.time_of_maximum_deflection, simulated.time_of_maximum_deflection);
  return balance;
}

std::optional<EnergyBalance> impact_energy_balance(const std::vector<ChannelDiagnosis>& channels) {
  std::optional<EnergyBalance> balance;
  const std::string suffix = ".force";
  for (const auto& force : channels) {
    if (!ends_with(force.name, suffix)) continue;
    const std::string contact = force.name.substr(0, force.name.size() - suffix.size());
    for (const auto& deflection : channels)
      if (deflection.name == contact + "_crush.deflection" && deflection.measured.time.size() == force.measured.time.size()) {
        const ImpactEnergy measured = impact_energy(force.measured, deflection.measured);
        const ImpactEnergy simulated = impact_energy(force.simulated, deflection.simulated);
        balance = energy_balance(force.name + " / " + deflection.name, measured, simulated);
      }
  }
  return balance;
}

} // namespace cvs
