// Mean, amplitude and frequency of a sampled oscillating signal (t_k, s_k), as Turek & Hron
// define them: over the last whole period(s), mean = (max + min)/2, amplitude = (max - min)/2,
// frequency = 1/period.
//
// Method: a first mean m0 = (max + min)/2 over the window; upward crossings of s - m through
// zero, located by linear interpolation between samples, with hysteresis (the signal must fall
// below m - 0.1 (max - min)/2 before the next crossing counts) so that wiggles of higher modes
// near the mean do not count as periods; the last n + 1 crossings bound n whole periods; max
// and min over them, each refined by the parabola through the extreme sample and its
// neighbours; then once more with the mean of those whole periods.
#pragma once

#include <limits>
#include <vector>

namespace ghostfsi::analysis {

struct Oscillation {
  bool ok = false;  // false: fewer than n whole periods in the window
  double mean = 0.0;
  double amplitude = 0.0;
  double frequency = 0.0;             // Hz (1/unit of t)
  int periods = 0;                    // whole periods analysed
  double t_begin = 0.0, t_end = 0.0;  // the crossings that bound them
};

// Analyses the last `periods` whole periods of the samples with t_from <= t <= t_to.
[[nodiscard]] Oscillation analyse_oscillation(
    const std::vector<double>& t, const std::vector<double>& s,
    double t_from = -std::numeric_limits<double>::infinity(),
    double t_to = std::numeric_limits<double>::infinity(), int periods = 1);

// Centred moving average over a time window `width` (samples within width/2 either side),
// to take particle noise off a force signal before analyse_oscillation. A sine of frequency f
// comes out scaled by box_filter_gain(f, width) = sin(pi f w) / (pi f w).
[[nodiscard]] std::vector<double> moving_average(const std::vector<double>& t,
                                                 const std::vector<double>& s, double width);
[[nodiscard]] double box_filter_gain(double frequency, double width);

// A signal that should be steady: the trapezoidal time average over t_from <= t <= t_to, and
// half its range as the amplitude; frequency NaN, periods 0; ok with two samples or more.
[[nodiscard]] Oscillation analyse_steady(const std::vector<double>& t, const std::vector<double>& s,
                                         double t_from, double t_to);

}  // namespace ghostfsi::analysis
