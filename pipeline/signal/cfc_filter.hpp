// SAE J211-1 channel frequency class (CFC) filter: a two-pole Butterworth low pass run forward
// and then backward over the data, which gives a four-pole, zero-phase filter whose gain is
// −3 dB at 5/3·CFC (for CFC·T small; see cfc_filter below).
#pragma once

#include "pipeline/signal/signal.hpp"

#include <vector>

namespace cvs {

// Coefficients of one pass: y[i] = a0·x[i] + a1·x[i−1] + a2·x[i−2] + b1·y[i−1] + b2·y[i−2].
struct CfcCoefficients {
  double a0, a1, a2, b1, b2;
};

// SAE J211-1 (and pyavia J211_2pole): ωd = 2π·CFC·2.0775, ωa = tan(ωd·T/2), D = 1 + √2·ωa + ωa²,
// a0 = ωa²/D, a1 = 2·a0, a2 = a0, b1 = −2(ωa² − 1)/D, b2 = (−1 + √2·ωa − ωa²)/D.
// The classes of J211 are 60, 180, 600 and 1000; any positive CFC is accepted and means the same
// design with its corner at 2.0775·CFC. Throws std::invalid_argument for a non-positive or
// non-finite interval or CFC, and when ωd·T/2 ≥ π/2 (CFC·T ≥ 1/(2·2.0775) = 0.24067: the corner
// 2.0775·CFC reaches the Nyquist frequency), where tan changes sign and the filter becomes unstable;
// CFC 1000 needs a sampling rate above 4.155 kHz.
CfcCoefficients cfc_coefficients(double sampling_interval, double cfc);

// The filtered values (same length) of uniformly sampled `values`, T = sampling_interval (s).
// Each end is padded with an odd (point) reflection about the end sample of max(100 samples,
// 10 ms) before filtering, so the ends neither ring nor droop; a constant passes unchanged.
// Note that the bilinear design fixes the single-pass corner, not the two-pass −3 dB point: at
// CFC 1000 and 10 kHz the −3 dB point is at 1751 Hz rather than 1667 Hz (+5 %); at 100 kHz, 1667 Hz.
// An empty input gives an empty output. Throws as cfc_coefficients.
std::vector<double> cfc_filter(const std::vector<double>& values, double sampling_interval, double cfc);

// The same for a signal, whose sampling must be uniform: the interval is (t_last − t_first)/(n − 1)
// and every step must be within 0.1 % of it (room for times printed with few digits); throws
// std::invalid_argument otherwise (resample it first). A single-sample signal passes unchanged.
Signal cfc_filter(const Signal& signal, double cfc);

} // namespace cvs
