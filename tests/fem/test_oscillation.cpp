// The oscillation analysis on synthetic signals with known mean, amplitude and frequency.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/oscillation.hpp"

namespace ghostfsi::analysis {
namespace {

TEST(Oscillation, PureSineIsExact) {
  std::vector<double> t, s;
  for (int k = 0; k <= 10000; ++k) {
    t.push_back(1e-3 * k);
    s.push_back(-63.6 + 65.2 * std::sin(2 * M_PI * 1.1 * t.back() + 0.4));
  }
  const Oscillation o = analyse_oscillation(t, s);
  ASSERT_TRUE(o.ok);
  EXPECT_NEAR(o.frequency, 1.1, 1e-6);
  EXPECT_NEAR(o.mean, -63.6, 1e-6);
  EXPECT_NEAR(o.amplitude, 65.2, 1e-6);
  EXPECT_NEAR(o.t_end - o.t_begin, 1.0 / 1.1, 1e-6);
  EXPECT_GT(o.t_end, 9.0);  // the last whole period
  const Oscillation three = analyse_oscillation(t, s, 0.0, 10.0, 3);
  EXPECT_EQ(three.periods, 3);
  EXPECT_NEAR(three.frequency, 1.1, 1e-6);
}

TEST(Oscillation, DampedSineWithNoise) {
  // s = m + A exp(-d t) sin(2 pi f t) + a small fast wiggle that must not count as periods.
  const double m = -14.3, A = 14.3, d = 0.05, f = 1.0995;
  std::vector<double> t, s;
  for (int k = 0; k <= 20000; ++k) {
    const double tk = 5e-4 * k;
    t.push_back(tk);
    s.push_back(m + A * std::exp(-d * tk) * std::sin(2 * M_PI * f * tk) +
                0.02 * A * std::sin(2 * M_PI * 37.0 * tk));
  }
  const Oscillation o = analyse_oscillation(t, s, 2.0, 10.0);
  ASSERT_TRUE(o.ok);
  // The wiggle is steep enough to cross the mean several times per crossing (hysteresis keeps
  // one) and shifts each crossing by up to 0.02 A / slope ~ 5 ms: 1 % of a period.
  EXPECT_NEAR(o.frequency, f, 1e-2 * f);
  // Over the last period the envelope falls from exp(-d t_begin) to exp(-d t_end).
  const double a_hi = A * std::exp(-d * o.t_begin) * 1.021,
               a_lo = A * std::exp(-d * o.t_end) * 0.979;
  EXPECT_GT(o.amplitude, a_lo);
  EXPECT_LT(o.amplitude, a_hi);
  EXPECT_NEAR(o.mean, m, 0.5 * (a_hi - a_lo) + 1e-9);
  // Without the window the answer is the same: the last period is the last period.
  EXPECT_NEAR(analyse_oscillation(t, s).frequency, o.frequency, 1e-12);
}

TEST(Oscillation, TooShortIsNotOk) {
  std::vector<double> t{0, 1, 2, 3}, s{0, 1, 0, -1};
  EXPECT_FALSE(analyse_oscillation(t, s).ok);
}

// A force signal with particle noise: a 2 Hz sine of amplitude 1 under a 150 Hz wiggle of
// amplitude 0.5 (the hysteresis of analyse_oscillation counts its crossings as periods).
// Averaged over 0.05 s the wiggle is down to 0.5 x |sin(7.5 pi)| / 7.5 pi = 2 %, and the
// sine's gain 0.984 is divided out.
TEST(Oscillation, MovingAverageTakesTheNoiseOffAndKeepsTheAmplitude) {
  std::vector<double> t, s;
  for (int k = 0; k <= 10000; ++k) {
    t.push_back(1e-3 * k);
    s.push_back(0.3 + std::sin(2 * M_PI * 2.0 * t.back()) +
                0.5 * std::sin(2 * M_PI * 150.0 * t.back() + 0.3));
  }
  const Oscillation raw = analyse_oscillation(t, s, 5.0, 10.0, 2);
  EXPECT_FALSE(raw.ok && std::fabs(raw.frequency - 2.0) < 0.1);
  const auto smooth = moving_average(t, s, 0.05);
  const Oscillation o = analyse_oscillation(t, smooth, 5.0, 10.0, 2);
  ASSERT_TRUE(o.ok);
  EXPECT_NEAR(o.frequency, 2.0, 0.01);
  EXPECT_NEAR(o.mean, 0.3, 0.02);
  EXPECT_NEAR(o.amplitude / box_filter_gain(o.frequency, 0.05), 1.0, 0.02);
}

}  // namespace
}  // namespace ghostfsi::analysis
