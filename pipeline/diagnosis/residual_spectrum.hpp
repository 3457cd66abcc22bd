// The frequency content of a residual (simulated − measured): its one-sided amplitude spectrum and
// the spectral peaks that stand out of it, so that a diagnosis can say "the model misses a 40 Hz
// mode". Method (standard windowed-periodogram practice, e.g. Harris 1978, "On the use of windows
// for harmonic analysis with the discrete Fourier transform", Proc. IEEE 66(1)): remove the mean,
// apply a Hann window w[k] = ½(1 − cos(2πk/(n − 1))), zero-pad to a power of two at least 4n (a
// grid four times finer than the resolution 1/(n·T)), FFT (Eigen's FFT module), and scale the
// one-sided magnitude by 2/Σw (1/Σw at 0 and Nyquist) so that a sine of amplitude A shows a peak
// of about A (exactly A at a grid frequency, at least 0.99·A in between).
#pragma once

#include "pipeline/signal/signal.hpp"

#include <cstddef>
#include <vector>

namespace cvs {

struct Spectrum {
  std::vector<double> frequency; // Hz, 0 to the Nyquist frequency, step 1/(N·T), N the padded length
  std::vector<double> amplitude; // one-sided, in the signal's unit
};

// The amplitude spectrum above of a uniformly sampled signal (every step within 0.1 % of the mean
// one). Throws std::invalid_argument for time and values of different sizes, fewer than 4 samples,
// non-increasing or non-uniform times, or a non-finite value.
Spectrum amplitude_spectrum(const Signal& signal);

struct SpectrumPeak {
  double frequency; // Hz, of the grid point at the peak
  double amplitude; // as amplitude_spectrum
  double share;     // power between the peak's neighbouring minima / power in the band
};

// The peaks of amplitude_spectrum(residual) in [lowest_frequency, highest_frequency] (the upper
// bound clipped to Nyquist), largest amplitude first, at most max_peaks:
//  - a peak is a local maximum (higher than the point below it, not lower than the one above) in
//    the band whose amplitude exceeds 4× the median amplitude of the band;
//  - a local maximum that the Hann window's leakage of larger components explains is not one of its
//    own. The spectrum's local maxima above the threshold (in the band or not, DC included) are
//    taken largest first; one is leakage when it lies within 2 resolution bins (the main lobe,
//    half-width 2/(n·T)) of a larger accepted one, or when its amplitude is at most twice
//    Σ P·E(m) over the larger accepted ones, P their amplitudes, m their distance in bins, and
//    E(m) = 1/(π·m·(m² − 1)) the envelope of the Hann sidelobes |W(m)| = |sin(πm)/(πm(1 − m²))|
//    (each component counted at +f and at its mirror image −f);
//  - its share is the power Σ amplitude² over the grid points from the minimum below the peak to
//    the minimum above it (walking down each flank while the amplitude does not rise, within the
//    band), over Σ amplitude² of the whole band.
// A residual with no power in the band has no peaks. Throws as amplitude_spectrum, and for a
// negative or non-finite lowest_frequency, highest_frequency not above it, or lowest_frequency at
// or above Nyquist.
std::vector<SpectrumPeak> residual_spectrum_peaks(const Signal& residual, double lowest_frequency = 5.0,
                                                  double highest_frequency = 1000.0, std::size_t max_peaks = 5);

} // namespace cvs
