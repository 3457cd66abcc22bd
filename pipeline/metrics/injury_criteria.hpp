// Acceleration-based injury criteria of a resultant acceleration channel in g sampled at a uniform
// interval: the head injury criterion (HIC, HIC15, HIC36), the Gadd severity index (HSI, CSI) and
// the 3 ms clip in its cumulative and single-peak forms (HIC as in FMVSS 208, the
// severity index after Gadd 1966).
//
// Every function clips negative samples at 0 g: a resultant is non-negative, so a negative sample can
// only be filter ringing or noise, and a^2.5 of a negative number is undefined.
#pragma once

#include <cstddef>
#include <vector>

namespace cvs {

// The HIC and the window [t1, t2] that attains it (times in s, on the channel's sample times).
struct HeadInjuryCriterion {
  double value = 0.0;
  double t1 = 0.0, t2 = 0.0; // s
};

// HIC = max over t1 < t2 with t2 - t1 <= maximum_window of (t2 - t1) * [∫a dt / (t2 - t1)]^2.5
// (49 CFR 571.208 S6.2; Versace 1971). Sample k lies at start_time + k * interval; t1 and t2 range over
// all pairs of sample times (every sub-window, not only full-width ones) and ∫a dt is the cumulative
// trapezoid. A pair (i, j) is admissible when j - i <= floor(maximum_window / interval), the quotient
// taken with a relative tolerance of 1e-9 so that 36 ms at 10 kHz is exactly 360 intervals.
// Exact: the result equals head_injury_criterion_exhaustive (same value bit for bit, same window; on
// an exact tie the earliest t1, then the earliest t2). A signal that is nowhere positive gives
// {0, start_time, start_time}. Throws std::invalid_argument for a non-positive or non-finite interval,
// a maximum window shorter than one interval, or a non-finite sample.
HeadInjuryCriterion head_injury_criterion(const std::vector<double>& acceleration_g, double interval,
                                          double start_time, double maximum_window);

// The same HIC by visiting every admissible pair of samples: O(n * w) for n samples and w intervals
// per maximum window. The reference for head_injury_criterion's tests and benchmarks.
HeadInjuryCriterion head_injury_criterion_exhaustive(const std::vector<double>& acceleration_g, double interval,
                                                     double start_time, double maximum_window);

// HIC15 and HIC36: maximum windows of 15 ms and 36 ms (49 CFR 571.208 S6.2).
HeadInjuryCriterion hic15(const std::vector<double>& acceleration_g, double interval, double start_time = 0.0);
HeadInjuryCriterion hic36(const std::vector<double>& acceleration_g, double interval, double start_time = 0.0);

// Gadd severity index ∫ a^2.5 dt over the whole channel, by the trapezoidal rule on the samples a_k^2.5
// (Gadd 1966, SAE 660793). Called HSI on the head resultant and CSI on the chest resultant. A channel
// of fewer than two samples gives 0. Throws std::invalid_argument for a bad interval or sample.
double severity_index(const std::vector<double>& acceleration_g, double interval);

// Cumulative 3 ms clip: the highest level L exceeded for at least `duration` in total, the excursions
// added together ("shall not exceed 60 g except for intervals whose cumulative duration is not more
// than 3 ms", 49 CFR 571.208 S6.3 before 2000). Time above L is the measure of {t : a(t) >= L} for the
// linear interpolant a(t) of the samples, so a run of m samples at or above L counts (m - 1) * interval
// plus the fractions of the neighbouring intervals where the interpolant is still above L; that is
// the same span convention as three_ms_clip_single, so three_ms_clip >= three_ms_clip_single always,
// and a piecewise-linear pulse with corners on samples gives its closed form exactly.
// Throws std::invalid_argument for a bad interval, sample or duration, or a channel spanning less
// than `duration`.
double three_ms_clip(const std::vector<double>& acceleration_g, double interval, double duration = 0.003);

// Single-peak 3 ms clip: the largest level L such that one contiguous window of at least `duration`
// has a >= L at every sample, i.e. the maximum over windows of w consecutive samples of their minimum.
// w = three_ms_clip_window_samples(interval, duration): the window of w samples spans (w - 1) * interval
// and w is the smallest count whose span is >= duration (31 samples for 3 ms at 10 kHz), so that the
// interpolated signal really stays >= L for a full `duration`. (Taking w = duration / interval samples,
// which span one interval less, would report a level held for only 2.9 ms at 10 kHz.)
// Throws as three_ms_clip.
double three_ms_clip_single(const std::vector<double>& acceleration_g, double interval, double duration = 0.003);

// Samples in the single-peak window: 1 + ceil(duration / interval), the quotient taken with a relative
// tolerance of 1e-9 (3 ms at 10 kHz is 30 intervals, 31 samples).
std::size_t three_ms_clip_window_samples(double interval, double duration = 0.003);

} // namespace cvs
