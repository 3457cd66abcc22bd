// Step 1 of a diagnosis, where the model fails: what one channel's measured and simulated curves
// show (the ISO/TS 18571 rating and its phase shift, the windows where the residual leaves the
// inner corridor, event timing, the residual with its spectrum and that spectrum's peaks), and the
// impact energy balance where a contact's force and deflection are both measured.
#pragma once

#include "pipeline/diagnosis/diagnosis_result.hpp"
#include "pipeline/metrics/energy_balance.hpp"
#include "pipeline/signal/signal.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cvs {

// The mean sampling interval (t_last − t_first)/(n − 1) of `signal`; 0 with fewer than 2 samples.
double mean_interval(const Signal& signal);

// simulated − measured sample by sample (both curves on the measured samples) and its amplitude
// spectrum; a spectrum that cannot be taken is left empty with amplitude_spectrum's message.
// Throws std::invalid_argument when the curves have different numbers of samples.
Residual residual_of(const Signal& measured, const Signal& simulated);

// The evidence of one channel whose simulated curve lies on the measured samples: both curves, the
// rating and its phase shift in seconds, the windows outside the inner corridor, event timing, the
// residual and the peaks of its spectrum from 5 Hz (or a tenth of Nyquist for slowly sampled
// records). Name, unit, source, filter class and noise floor are the caller's. Throws as
// iso18571_rating, corridor_exceedances, match_events and residual_spectrum_peaks.
ChannelDiagnosis channel_evidence(const Signal& measured, const Signal& simulated);

// The balance of the measured and the simulated impact energy of `channels` ("force / deflection").
EnergyBalance energy_balance(const std::string& channels, const ImpactEnergy& measured, const ImpactEnergy& simulated);

// The balance of a contact whose "<contact>.force" and "<contact>_crush.deflection" channels are
// both diagnosed on the same samples (the last such pair); nullopt when there is none.
std::optional<EnergyBalance> impact_energy_balance(const std::vector<ChannelDiagnosis>& channels);

} // namespace cvs
