#include "pipeline/diagnosis/residual_spectrum.hpp"
#include "pipeline/signal/signal.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace cvs {
namespace {

// Zero padding: the FFT length is a power of two at least this many times the signal's length.
constexpr std::size_t padding_factor = 4;
// A peak must exceed this many times the band's median amplitude.
constexpr double median_factor = 4.0;
// Hann main lobe half-width, in resolution bins 1/(n·T).
constexpr double main_lobe_bins = 2.0;
// Margin over the Hann sidelobe envelope within which a smaller maximum counts as leakage.
constexpr double leakage_margin = 2.0;

// Smallest power of two >= minimum.
std::size_t power_of_two_at_least(std::size_t minimum) {
  std::size_t length = 1;
  while (length < minimum) length *= 2;
  return length;
}

// Upper bound of the Hann window's leakage |W(m)| = |sin(πm)/(πm(1 − m²))| at m > 2 resolution
// bins from a component of unit amplitude: its sidelobe envelope 1/(π·m·(m² − 1)).
double sidelobe_envelope(double bins) { return 1.0 / (std::numbers::pi * bins * (bins * bins - 1.0)); }

// A local maximum of the spectrum: its grid index, frequency and amplitude.
struct Maximum {
  std::size_t index;
  double frequency, amplitude;
};

// Whether a maximum is leakage of the larger ones already accepted: inside one's main lobe, or not
// above the margin times the sum of their sidelobe envelopes (each component also leaks from its
// mirror image at −f, the DC one excepted). `bins_per_hertz` is n·T.
bool is_leakage(const Maximum& candidate, const std::vector<Maximum>& larger, double bins_per_hertz) {
  double bound = 0.0;
  for (const Maximum& source : larger) {
    const double bins = std::abs(candidate.frequency - source.frequency) * bins_per_hertz;
    if (bins <= main_lobe_bins) return true;
    bound += source.amplitude * sidelobe_envelope(bins);
    if (source.frequency > 0.0) bound += source.amplitude * sidelobe_envelope((candidate.frequency + source.frequency) * bins_per_hertz);
  }
  return candidate.amplitude <= leakage_margin * bound;
}

} // namespace

Spectrum amplitude_spectrum(const Signal& signal) {
  const double interval = require_uniform_sampling(signal, 4, recorded_grid_tolerance, "amplitude_spectrum");
  const std::size_t n = signal.values.size();

  // Mean removed, Hann window, zero padding.
  double mean = 0.0;
  for (const double value : signal.values) mean += value;
  mean /= static_cast<double>(n);
  const std::size_t length = power_of_two_at_least(padding_factor * n);
  std::vector<double> padded(length, 0.0);
  double window_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double window = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n - 1)));
    padded[k] = window * (signal.values[k] - mean);
    window_sum += window;
  }

  // One-sided FFT, bins 0..N/2.
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> transform;
  fft.fwd(transform, padded);

  // Amplitude scaling 2/Σw (1/Σw at 0 and Nyquist, which have no mirror image).
  Spectrum spectrum;
  spectrum.frequency.resize(transform.size());
  spectrum.amplitude.resize(transform.size());
  for (std::size_t k = 0; k < transform.size(); ++k) {
    const bool unpaired = k == 0 || k == length / 2;
    spectrum.frequency[k] = static_cast<double>(k) / (static_cast<double>(length) * interval);
    spectrum.amplitude[k] = (unpaired ? 1.0 : 2.0) * std::abs(transform[k]) / window_sum;
  }
  return spectrum;
}

std::vector<SpectrumPeak> residual_spectrum_peaks(const Signal& residual, double lowest_frequency,
                                                  double highest_frequency, std::size_t max_peaks) {
  if (!(lowest_frequency >= 0.0) || !std::isfinite(lowest_frequency))
    throw std::invalid_argument("residual_spectrum_peaks: lowest_frequency must be non-negative and finite");
  if (!(highest_frequency > lowest_frequency))
    throw std::invalid_argument("residual_spectrum_peaks: highest_frequency must be above lowest_frequency");
  const Spectrum spectrum = amplitude_spectrum(residual);
  const std::vector<double>& f = spectrum.frequency;
  const std::vector<double>& a = spectrum.amplitude;
  if (lowest_frequency >= f.back())
    throw std::invalid_argument("residual_spectrum_peaks: lowest_frequency is at or above the Nyquist frequency");

  // The band's grid points first..last, its power and its median amplitude.
  const auto first = static_cast<std::size_t>(std::lower_bound(f.begin(), f.end(), lowest_frequency) - f.begin());
  const auto last = static_cast<std::size_t>(std::upper_bound(f.begin(), f.end(), highest_frequency) - f.begin()) - 1;
  if (first > last) return {};
  const std::vector<double> band(a.begin() + static_cast<std::ptrdiff_t>(first), a.begin() + static_cast<std::ptrdiff_t>(last + 1));
  double band_power = 0.0;
  for (const double amplitude : band) band_power += amplitude * amplitude;
  if (!(band_power > 0.0)) return {};
  const double threshold = median_factor * median(band);

  // Candidates: the spectrum's local maxima above the threshold (DC included, and those outside
  // the band, whose leakage may reach into it), largest first.
  std::vector<Maximum> candidates;
  for (std::size_t k = 0; k + 1 < a.size(); ++k)
    if ((k == 0 || a[k] > a[k - 1]) && a[k] >= a[k + 1] && a[k] > threshold) candidates.push_back({k, f[k], a[k]});
  std::stable_sort(candidates.begin(), candidates.end(), [](const Maximum& x, const Maximum& y) { return x.amplitude > y.amplitude; });

  // Accept each candidate that the larger accepted ones' leakage does not explain; report those in
  // the band, each with its share between its neighbouring minima.
  const std::size_t n = residual.values.size();
  const double bins_per_hertz = static_cast<double>(n) * (residual.time.back() - residual.time.front()) / static_cast<double>(n - 1);
  std::vector<Maximum> accepted;
  std::vector<SpectrumPeak> peaks;
  for (const Maximum& candidate : candidates) {
    if (peaks.size() == max_peaks) break;
    if (is_leakage(candidate, accepted, bins_per_hertz)) continue;
    accepted.push_back(candidate);
    const std::size_t k = candidate.index;
    if (k < first || k > last) continue;
    std::size_t low = k, high = k;
    while (low > first && a[low - 1] <= a[low]) --low;
    while (high < last && a[high + 1] <= a[high]) ++high;
    double power = 0.0;
    for (std::size_t j = low; j <= high; ++j) power += a[j] * a[j];
    peaks.push_back({f[k], a[k], power / band_power});
  }
  return peaks;
}

} // namespace cvs
