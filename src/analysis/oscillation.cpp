#include "analysis/oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ghostfsi::analysis {
namespace {

// Extreme value of the parabola through three samples (the middle one an extreme sample).
double parabola_extreme(double t0, double s0, double t1, double s1, double t2, double s2) {
  const double d01 = (s1 - s0) / (t1 - t0), d12 = (s2 - s1) / (t2 - t1);
  const double a = (d12 - d01) / (t2 - t0);  // s = s1 + b (t - t1) + a (t - t1)^2
  if (a == 0.0) return s1;
  const double b = d01 + a * (t1 - t0);
  const double tv = -b / (2.0 * a);
  if (std::abs(tv) > std::max(t1 - t0, t2 - t1)) return s1;  // vertex not between neighbours
  return s1 + b * tv + a * tv * tv;
}

struct Extremes {
  double max, min;
};

Extremes extremes(const std::vector<double>& t, const std::vector<double>& s, std::size_t lo,
                  std::size_t hi) {
  std::size_t imax = lo, imin = lo;
  for (std::size_t k = lo; k < hi; ++k) {
    if (s[k] > s[imax]) imax = k;
    if (s[k] < s[imin]) imin = k;
  }
  auto refine = [&](std::size_t k) {
    if (k == 0 || k + 1 >= t.size()) return s[k];
    return parabola_extreme(t[k - 1], s[k - 1], t[k], s[k], t[k + 1], s[k + 1]);
  };
  return {refine(imax), refine(imin)};
}

// Upward crossings of s = m in [lo, hi), with hysteresis band `band` below m.
std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& s,
                                     std::size_t lo, std::size_t hi, double m, double band) {
  std::vector<double> tc;
  bool armed = false;
  for (std::size_t k = lo; k + 1 < hi; ++k) {
    if (s[k] < m - band) armed = true;
    if (armed && s[k] < m && s[k + 1] >= m) {
      tc.push_back(t[k] + (t[k + 1] - t[k]) * (m - s[k]) / (s[k + 1] - s[k]));
      armed = false;
    }
  }
  return tc;
}

}  // namespace

Oscillation analyse_oscillation(const std::vector<double>& t, const std::vector<double>& s,
                                double t_from, double t_to, int periods) {
  if (t.size() != s.size()) throw std::invalid_argument("analyse_oscillation: sizes differ");
  if (periods < 1) throw std::invalid_argument("analyse_oscillation: periods must be >= 1");
  Oscillation out;
  const auto lo =
      static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_from) - t.begin());
  const auto hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_to) - t.begin());
  if (hi < lo + 3) return out;
  Extremes e = extremes(t, s, lo, hi);
  double mean = 0.5 * (e.max + e.min);
  for (int pass = 0; pass < 2; ++pass) {
    const double band = 0.1 * 0.5 * (e.max - e.min);
    const auto tc = upward_crossings(t, s, lo, hi, mean, band);
    if (static_cast<int>(tc.size()) < periods + 1) return Oscillation{};
    const double ta = tc[tc.size() - 1 - periods], tb = tc.back();
    const auto a = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), ta) - t.begin());
    const auto b = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tb) - t.begin());
    e = extremes(t, s, a, b);
    mean = 0.5 * (e.max + e.min);
    out = {true, mean, 0.5 * (e.max - e.min), periods / (tb - ta), periods, ta, tb};
  }
  return out;
}

Oscillation analyse_steady(const std::vector<double>& t, const std::vector<double>& s,
                           double t_from, double t_to) {
  Oscillation o;
  double area = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double t_first = 0.0, t_last = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_from || t[k] > t_to) continue;
    if (n > 0) area += 0.5 * (s[k] + s[k - 1]) * (t[k] - t[k - 1]);
    if (n == 0) t_first = t[k];
    t_last = t[k];
    lo = std::min(lo, s[k]);
    hi = std::max(hi, s[k]);
    ++n;
  }
  if (n < 2 || !(t_last > t_first)) return o;
  o.ok = true;
  o.mean = area / (t_last - t_first);
  o.amplitude = 0.5 * (hi - lo);
  o.frequency = std::numeric_limits<double>::quiet_NaN();
  o.t_begin = t_first;
  o.t_end = t_last;
  return o;
}

std::vector<double> moving_average(const std::vector<double>& t, const std::vector<double>& s,
                                   double width) {
  std::vector<double> out(s.size());
  const double half = 0.5 * width;
  std::size_t lo = 0, hi = 0;  // window [lo, hi) around sample k
  double sum = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    while (hi < s.size() && t[hi] <= t[k] + half) sum += s[hi++];
    while (t[lo] < t[k] - half) sum -= s[lo++];
    out[k] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

double box_filter_gain(double frequency, double width) {
  const double x = M_PI * frequency * width;
  return x < 1e-8 ? 1.0 : std::sin(x) / x;
}

}  // namespace ghostfsi::analysis
