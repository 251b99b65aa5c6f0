#include "geometry/naca.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace ghostfsi::geometry {

NacaProfile naca_from_code(const std::string& code) {
  const bool digits = code.size() == 4 && std::all_of(code.begin(), code.end(), [](char ch) {
                        return std::isdigit(static_cast<unsigned char>(ch)) != 0;
                      });
  if (!digits) {
    throw std::invalid_argument("NACA code \"" + code +
                                "\" is not four digits (e.g. \"5515\": camber 5 %, at 50 %, "
                                "thickness 15 %)");
  }
  NacaProfile pr;
  pr.m = (code[0] - '0') / 100.0;
  pr.p = (code[1] - '0') / 10.0;
  pr.t = ((code[2] - '0') * 10 + (code[3] - '0')) / 100.0;
  return pr;
}

void check_profile(const NacaProfile& pr) {
  if (!(pr.t > 0.0 && pr.t <= 0.4)) {
    throw std::invalid_argument("NACA thickness t must lie in (0, 0.4] of the chord");
  }
  if (!(pr.m >= 0.0 && pr.m < 0.1)) {
    throw std::invalid_argument("NACA camber m must lie in [0, 0.1) of the chord");
  }
  // (32) divides by p^2 and (1 - p)^2.
  if (pr.m > 0.0 && !(pr.p > 0.0 && pr.p < 1.0)) {
    throw std::invalid_argument("NACA camber position p must lie in (0, 1) when m > 0");
  }
  if (!(pr.chord > 0.0 && std::isfinite(pr.chord))) {
    throw std::invalid_argument("NACA chord must be positive");
  }
  if (!(std::abs(pr.angle_of_attack) < 0.5 * M_PI)) {
    throw std::invalid_argument("NACA angle of attack must lie within (-90, 90) degrees");
  }
  if (!std::isfinite(pr.leading_edge[0]) || !std::isfinite(pr.leading_edge[1])) {
    throw std::invalid_argument("NACA leading edge must be finite");
  }
}

// (32): mean camber line.
double naca_camber(double m, double p, double x) {
  if (m == 0.0) return 0.0;
  if (x <= p) return m * (2.0 * p * x - x * x) / (p * p);
  return m * (2.0 * p * (x - 1.0) + 1.0 - x * x) / ((1.0 - p) * (1.0 - p));
}

// d(32)/dx: the slope that sets the angle phi of (34).
double naca_camber_slope(double m, double p, double x) {
  if (m == 0.0) return 0.0;
  if (x <= p) return 2.0 * m * (p - x) / (p * p);
  return 2.0 * m * (p - x) / ((1.0 - p) * (1.0 - p));
}

// (33) with the closed-trailing-edge coefficients (the five sum to zero, so y_t(1) = 0).
double naca_thickness(double t, double x) {
  x = std::clamp(x, 0.0, 1.0);
  return 5.0 * t *
         (0.2969 * std::sqrt(x) + x * (-0.1260 + x * (-0.3516 + x * (0.2843 + x * -0.1036))));
}

// (34): offset the camber point by y_t along the camber line's unit normal (-sin, cos) phi.
Point naca_surface_local(const NacaProfile& pr, double x, bool upper) {
  const double yc = naca_camber(pr.m, pr.p, x);
  const double phi = std::atan(naca_camber_slope(pr.m, pr.p, x));
  // At the trailing edge the five coefficients cancel only to round-off: close it exactly.
  const double yt = x >= 1.0 ? 0.0 : naca_thickness(pr.t, x);
  const double sign = upper ? 1.0 : -1.0;
  return {x - sign * yt * std::sin(phi), yc + sign * yt * std::cos(phi)};
}

Point naca_place(const NacaProfile& pr, Point local) {
  // Clockwise rotation by alpha: nose up for a flow in +x.
  const double c = std::cos(pr.angle_of_attack), s = std::sin(pr.angle_of_attack);
  const double X = pr.chord * local[0], Y = pr.chord * local[1];
  return {pr.leading_edge[0] + c * X + s * Y, pr.leading_edge[1] - s * X + c * Y};
}

namespace {

double station_of(double beta) {
  return 0.5 * (1.0 - std::cos(beta));
}

// Chord stations 0 = x_0 < ... < x_n = 1 of one surface.
std::vector<double> surface_stations(const NacaGeometry& g, bool upper) {
  // A dense table of arc length against beta, in which x = (1 - cos beta)/2 removes the
  // sqrt(x) singularity of (33) at the nose, so arc length is smooth in beta.
  constexpr int kDense = 20000;
  std::vector<double> s(kDense + 1, 0.0);
  Point prev = naca_surface_point(g.profile, 0.0, upper);
  for (int k = 1; k <= kDense; ++k) {
    const Point q = naca_surface_point(g.profile, station_of(M_PI * k / kDense), upper);
    s[k] = s[k - 1] + std::hypot(q[0] - prev[0], q[1] - prev[1]);
    prev = q;
  }
  const double length = s[kDense];
  const int n = std::max(2, static_cast<int>(std::lround(length / g.element_size)));
  std::vector<double> x(n + 1);
  x[0] = 0.0;
  x[n] = 1.0;
  for (int i = 1; i < n; ++i) {
    if (g.spacing == NacaSpacing::cosine) {
      x[i] = station_of(M_PI * i / n);
      continue;
    }
    const double target = length * i / n;
    const auto it = std::lower_bound(s.begin(), s.end(), target);
    const int k = std::clamp(static_cast<int>(it - s.begin()), 1, kDense);
    const double f = (target - s[k - 1]) / (s[k] - s[k - 1]);
    x[i] = station_of(M_PI * (k - 1 + f) / kDense);
  }
  return x;
}

}  // namespace

NacaOutline naca_outline(const NacaGeometry& g) {
  check_profile(g.profile);
  if (!(g.element_size > 0.0 && g.element_size <= 0.1 * g.profile.chord)) {
    throw std::invalid_argument("NACA element size must lie in (0, chord / 10]");
  }
  const std::vector<double> xu = surface_stations(g, true);
  const std::vector<double> xl = surface_stations(g, false);
  NacaOutline o;
  o.n_upper = static_cast<int>(xu.size()) - 1;
  // Upper surface from the trailing edge to the leading edge, then the lower one back.
  for (int i = o.n_upper; i >= 0; --i) {
    o.points.push_back(naca_surface_point(g.profile, xu[i], true));
    o.station.push_back(xu[i]);
  }
  for (std::size_t i = 1; i + 1 < xl.size(); ++i) {
    o.points.push_back(naca_surface_point(g.profile, xl[i], false));
    o.station.push_back(xl[i]);
  }
  return o;
}

Shape naca_shape(const NacaGeometry& g, double clearance) {
  if (!(clearance >= 0.0)) throw std::invalid_argument("NACA clearance must be >= 0");
  const NacaOutline o = naca_outline(g);
  const auto& p = o.points;
  const std::size_t n = p.size();
  auto normal = [&](std::size_t a, std::size_t b) -> Point {  // right-hand: out of the profile
    const double dx = p[b][0] - p[a][0], dy = p[b][1] - p[a][1], l = std::hypot(dx, dy);
    return {dy / l, -dx / l};
  };
  std::vector<Point> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point n1 = normal((i + n - 1) % n, i), n2 = normal(i, (i + 1) % n);
    // The mitre (n1 + n2)/(1 + n1.n2) puts both offset edges at distance 1 from theirs.
    const double den = std::max(1.0 + n1[0] * n2[0] + n1[1] * n2[1], 1e-12);
    double mx = (n1[0] + n2[0]) / den, my = (n1[1] + n2[1]) / den;
    const double len = std::hypot(mx, my);
    if (len > 2.0) {
      mx *= 2.0 / len;
      my *= 2.0 / len;
    }
    v[i] = {p[i][0] + clearance * mx, p[i][1] + clearance * my};
  }
  return make_polygon(std::move(v));
}

}  // namespace ghostfsi::geometry
