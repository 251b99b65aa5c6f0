// Smoothing kernels: normalisation, gradient consistency and the lattice moments (15)-(16).
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "ghostfsi/kernels/smoothing_kernel.hpp"

namespace {

using ghostfsi::kernels::CubicSpline;
using ghostfsi::kernels::QuinticSpline;
using ghostfsi::kernels::WendlandC2;

// Integral of W over the plane by the midpoint rule in r (exact in angle by symmetry).
template <class K>
double integral(const K& k) {
  const int n = 200000;
  const double rc = k.support_radius();
  const double dr = rc / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    s += k.w(r) * 2.0 * M_PI * r * dr;
  }
  return s;
}

template <class K>
void expect_gradient_matches_w(const K& k) {
  // q = 0.05, 0.10, ... short of the support's edge.
  const int n = static_cast<int>(std::round(std::decay_t<decltype(k)>::support_over_h / 0.05));
  for (int s = 1; s < n; ++s) {
    const double q = 0.05 * s;
    const double r = q * k.h;
    const double eps = 1e-6 * k.h;
    const double dwdr = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
    EXPECT_NEAR(k.f(r) * r, dwdr, 1e-6 * std::abs(k.w(0.0) / k.h)) << "q = " << q;
  }
  EXPECT_EQ(k.w(k.support_radius()), 0.0);
  EXPECT_EQ(k.f(k.support_radius()), 0.0);
  // f(r, 1/r) is the pair loop's form of the same F.
  for (int s = 1; s < n; ++s) {
    const double q = 0.05 * s;
    const double r = q * k.h;
    EXPECT_NEAR(k.f(r, 1.0 / r), k.f(r), 1e-12 * std::abs(k.f(0.0))) << "q = " << q;
  }
}

// Moments (15)-(16) at a lattice site, V_j = dx^2; M1' uses x_j - x_i so that it tends to +I.
struct Moments {
  double m0, m1x, m1y, d0x, d0y, d1xx, d1xy, d1yy;
};

template <class K>
Moments lattice_moments(const K& k, double dx, double ox, double oy) {
  Moments m{};
  const int n = static_cast<int>(std::ceil(k.support_radius() / dx)) + 1;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const double rx = ox - i * dx;  // x - x_j
      const double ry = oy - j * dx;
      const double r = std::hypot(rx, ry);
      if (r >= k.support_radius()) continue;
      const double V = dx * dx;
      const double w = k.w(r) * V;
      const double F = k.f(r) * V;
      m.m0 += w;
      m.m1x += rx * w;
      m.m1y += ry * w;
      m.d0x += rx * F;
      m.d0y += ry * F;
      m.d1xx += -rx * rx * F;
      m.d1xy += -rx * ry * F;
      m.d1yy += -ry * ry * F;
    }
  }
  return m;
}

TEST(Kernels, CubicSplineIntegratesToOne) {
  EXPECT_NEAR(integral(CubicSpline(0.013)), 1.0, 1e-8);
}
TEST(Kernels, WendlandIntegratesToOne) {
  EXPECT_NEAR(integral(WendlandC2(0.7)), 1.0, 1e-8);
}
TEST(Kernels, QuinticSplineIntegratesToOne) {
  EXPECT_NEAR(integral(QuinticSpline(0.013)), 1.0, 1e-8);
}
TEST(Kernels, QuinticSplineGradientIsDerivative) {
  expect_gradient_matches_w(QuinticSpline(0.02));
}
// The inner branch of F is the polynomial 24 - 24 q^2 + 10 q^3, not dW/dq / q: at q -> 0 it must
// meet the second derivative of W, -120 w_norm / h^2 (W = w_norm (66 - 60 q^2 + ...)).
TEST(Kernels, QuinticSplineGradientIsRegularAtTheOrigin) {
  const QuinticSpline k(0.5);
  EXPECT_NEAR(k.w(0.0), 66.0 * k.w_norm, 1e-12 * k.w_norm);
  EXPECT_NEAR(k.f(0.0), -120.0 * k.f_norm, 1e-12 * k.f_norm);
  const double eps = 1e-4 * k.h;
  const double d2w = (k.w(eps) - 2.0 * k.w(0.0) + k.w(-eps)) / (eps * eps);  // W is even
  EXPECT_NEAR(k.f(0.0), d2w, 1e-5 * std::abs(d2w));
}
TEST(Kernels, CubicSplineGradientIsDerivative) {
  expect_gradient_matches_w(CubicSpline(0.02));
}
TEST(Kernels, WendlandGradientIsDerivative) {
  expect_gradient_matches_w(WendlandC2(0.02));
}

// The criterion on a uniform lattice: M0 = 1, M1 = 0, M0' = 0, M1' = I within 1e-3.
// The lattice sum of M1' oscillates with h/dx for the cubic spline (-1.4e-2 at 1.15, +1.05e-2
// at our default 1.3, +1.7e-2 at 1.4, -9e-4 at 2.0) while the continuous integral is exactly 1
// (test below); all four moments meet 1e-3 at h/dx = 2.0, and M0, M1, M0' also at 1.3.
TEST(Kernels, LatticeMomentsWithinOneThousandth) {
  const double dx = 0.01;
  const Moments m = lattice_moments(CubicSpline(2.0 * dx), dx, 0.0, 0.0);
  EXPECT_NEAR(m.m0, 1.0, 1e-3);
  EXPECT_NEAR(m.m1x / dx, 0.0, 1e-3);
  EXPECT_NEAR(m.m1y / dx, 0.0, 1e-3);
  EXPECT_NEAR(m.d0x * dx, 0.0, 1e-3);
  EXPECT_NEAR(m.d0y * dx, 0.0, 1e-3);
  EXPECT_NEAR(m.d1xx, 1.0, 1e-3);
  EXPECT_NEAR(m.d1xy, 0.0, 1e-3);
  EXPECT_NEAR(m.d1yy, 1.0, 1e-3);
}

TEST(Kernels, LatticeZerothMomentsAtDefaultSmoothingLength) {
  const double dx = 0.01;
  const Moments m = lattice_moments(CubicSpline(1.3 * dx), dx, 0.0, 0.0);
  EXPECT_NEAR(m.m0, 1.0, 1e-3);
  EXPECT_NEAR(m.m1x / dx, 0.0, 1e-3);
  EXPECT_NEAR(m.m1y / dx, 0.0, 1e-3);
  EXPECT_NEAR(m.d0x * dx, 0.0, 1e-3);
  EXPECT_NEAR(m.d0y * dx, 0.0, 1e-3);
  EXPECT_NEAR(m.d1xy, 0.0, 1e-3);
}

// The continuous first moment of the gradient, -int r_x^2 F dA, is exactly 1 for both kernels.
template <class K>
double continuous_gradient_moment(const K& k) {
  const int n = 200000;
  const double dr = k.support_radius() / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    s += -0.5 * r * r * k.f(r) * 2.0 * M_PI * r * dr;  // <cos^2> = 1/2
  }
  return s;
}

TEST(Kernels, ContinuousGradientMomentIsIdentity) {
  EXPECT_NEAR(continuous_gradient_moment(CubicSpline(0.013)), 1.0, 1e-8);
  EXPECT_NEAR(continuous_gradient_moment(WendlandC2(0.013)), 1.0, 1e-8);
  EXPECT_NEAR(continuous_gradient_moment(QuinticSpline(0.013)), 1.0, 1e-8);
}

// Why the quintic is here: on the square lattice at h/dx = 0.9 and 1.25 its M1'_xx is within
// 2e-4 of 1, where the cubic spline's is 1.3 % off at 1.3 (the test above) and 0.7 % at 1.21,
// the only h/dx at which the cubic's lattice is stable (benchmarks/lattice_stability).
TEST(Kernels, QuinticLatticeGradientIsExactWhereItsLatticeIsStable) {
  const double dx = 0.01;
  for (double hdx : {0.9, 1.25}) {
    const Moments m = lattice_moments(QuinticSpline(hdx * dx), dx, 0.0, 0.0);
    EXPECT_NEAR(m.m0, 1.0, 1e-3) << hdx;
    EXPECT_NEAR(m.d1xx, 1.0, 2e-4) << hdx;
    EXPECT_NEAR(m.d1yy, 1.0, 2e-4) << hdx;
    EXPECT_NEAR(m.d1xy, 0.0, 1e-12) << hdx;
    EXPECT_NEAR(ghostfsi::kernels::lattice_gradient_moment(QuinticSpline(hdx * dx), dx), m.d1xx,
                1e-12)
        << hdx;
  }
}

}  // namespace
