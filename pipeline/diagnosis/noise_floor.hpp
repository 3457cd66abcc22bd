// What a perfect model could reach against noisy data: an estimate of the additive sensor noise in
// a measured curve that a lab filtered at a CFC class, and the ISO/TS 18571 rating that a model
// equal to the noise-free truth would get against it (the noise floor of the rating).
//
// Noise model: white Gaussian noise of per-sample variance σw² added before the lab's CFC filter
// (SAE J211-1, data_cfc; cfc_filter.hpp), so the noise in the data has the two-pass response
// H_d(ω) = |G_d(e^{iω})|², G the filter's two-pole section, and variance σ² = σw²·⟨H_d²⟩, where
// ⟨·⟩ is the mean over ω in (0, π). The signal is assumed to sit below the pass band of a CFC 180
// filter (−3 dB near 300 Hz) while the noise reaches the data's class (about 1.7 kHz at CFC 1000).
#pragma once

#include "pipeline/signal/signal.hpp"

namespace cvs {

struct NoiseEstimate {
  double sigma;       // standard deviation of the additive noise in the data (after the lab's filter)
  double offset_hint; // reserved for a zero-offset estimate; always 0 for now
};

// σ of the noise in `measured` (uniformly sampled), filtered by the lab at class data_cfc:
//   h = x − cfc_filter(x, c_h), c_h = min(180, data_cfc/2)  (CFC 180, or half the data's class when
//                                                           that is lower, so the high pass keeps
//                                                           part of the noise band)
//   s = 1.4826·median|h − median h|                      (robust scale: σ of Gaussian h, and
//                                                           insensitive to the few samples where
//                                                           the signal's own sharp features leak)
//   σ = s/√ρ,  ρ = ⟨H_d²·(1 − H_h)²⟩ / ⟨H_d²⟩             (the fraction of the noise power the high
//                                                           pass keeps, from the exact digital
//                                                           responses of both filters)
// Throws std::invalid_argument for fewer than 3 samples, time and values of different sizes,
// non-uniform sampling (0.1 %), a non-finite value, or a data_cfc that cfc_filter rejects.
NoiseEstimate estimate_noise(const Signal& measured, double data_cfc = 1000.0);

struct NoiseFloor {
  double rating;    // mean ISO/TS 18571 overall rating of the noisy copies against the proxy
  double spread;    // their sample standard deviation (0 for a single realization)
  double sigma;     // the noise σ used, estimate_noise(measured, data_cfc).sigma
  int realizations;
};

// The rating a perfect model would get: the proxy of the truth p = cfc_filter(measured,
// min(180, data_cfc)); `realizations` copies q = cfc_filter(p + a·w, data_cfc) with w white Gaussian
// noise (std::mt19937_64 seeded with `seed` and Box–Muller, so the numbers do not depend on the
// standard library) and a chosen, per copy, so that cfc_filter(a·w, data_cfc) has standard deviation
// σ exactly; each rated with iso18571_rating(q as test, p as CAE). Each rating costs O(n²/5) (its
// DTW band), so keep curves to a few thousand samples and realizations small. Throws as
// estimate_noise, and for realizations < 1.
// `threads` rate the copies in parallel (the result does not depend on it).
NoiseFloor noise_floor_rating(const Signal& measured, double data_cfc, unsigned seed = 1, int realizations = 8, int threads = 1);

} // namespace cvs
