// Smoothing kernels in 2-D. Each kernel gives W(r) and F(r) = (1/r) dW/dr, so that
// grad_i W_ij = x_ij * F(r_ij) without a square root or a division in the pair loop.
#pragma once

#include <cmath>

namespace ghostfsi::kernels {

inline constexpr double pi = 3.14159265358979323846;

// What every kernel below holds: h, 1/h, W's normalisation num / (den pi h^2) and F's, w_norm / h^2
// (F carries 1/(r h), q = r/h). The normalisation is evaluated in that order, so that each
// kernel keeps the bits it had when it computed it itself.
struct KernelScale {
  double h;
  double inv_h;
  double w_norm;
  double f_norm;

  KernelScale(double smoothing_length, double num, double den)
      : h(smoothing_length),
        inv_h(1.0 / smoothing_length),
        w_norm(num / (den * pi * smoothing_length * smoothing_length)),
        f_norm(w_norm / (smoothing_length * smoothing_length)) {}
};

// Cubic B-spline of Monaghan & Lattanzio (1985), 2-D normalisation 10/(7 pi h^2), support 2h.
struct CubicSpline : KernelScale {
  static constexpr double support_over_h = 2.0;
  static constexpr const char* name = "cubic_spline";

  explicit CubicSpline(double smoothing_length) : KernelScale(smoothing_length, 10.0, 7.0) {}

  [[nodiscard]] double support_radius() const { return support_over_h * h; }

  [[nodiscard]] double w(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return w_norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return w_norm * 0.25 * t * t * t;
    }
    return 0.0;
  }

  // (1/r) dW/dr; finite as r -> 0 (the inner branch has dW/dq = -3q + 9/4 q^2).
  [[nodiscard]] double f(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return f_norm * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -f_norm * 0.75 * t * t / q;
    }
    return 0.0;
  }

  // The same F for 0 < r < 2h when the pair loop already holds 1/r: no division (1/q = h/r),
  // and both branches computed, so the compiler can select without a mispredicted jump.
  [[nodiscard]] double f(double r, double inv_r) const {
    const double q = r * inv_h;
    const double t = 2.0 - q;
    const double inner = f_norm * (-3.0 + 2.25 * q);
    const double outer = -f_norm * 0.75 * t * t * h * inv_r;
    return q < 1.0 ? inner : outer;
  }
};

// Wendland C2 (Wendland 1995) in 2-D, normalisation 7/(4 pi h^2), support 2h.
struct WendlandC2 : KernelScale {
  static constexpr double support_over_h = 2.0;
  static constexpr const char* name = "wendland_c2";

  explicit WendlandC2(double smoothing_length) : KernelScale(smoothing_length, 7.0, 4.0) {}

  [[nodiscard]] double support_radius() const { return support_over_h * h; }

  [[nodiscard]] double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return w_norm * t2 * t2 * (2.0 * q + 1.0);
  }

  // dW/dq = -5 q (1 - q/2)^3, so F = w_norm/h^2 * (-5) (1 - q/2)^3.
  [[nodiscard]] double f(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * f_norm * t * t * t;
  }
  [[nodiscard]] double f(double r, double /*inv_r*/) const { return f(r); }
};

// Quintic B-spline (Morris, Fox & Zhu 1997) in 2-D, normalisation 7/(478 pi h^2), support 3h.
// Why a third kernel: its square lattice holds a positive pressure (no negative stiffness in the
// Brillouin zone, benchmarks/lattice_stability) at h/dx = 0.86-0.93 and 1.20-1.30 while its
// gradient of a linear field is exact to 1e-4 there (M1'_xx = 0.9999 at 0.9, 1.0000 at 1.25); the
// cubic spline has both nowhere (README, "Walls").
struct QuinticSpline : KernelScale {
  static constexpr double support_over_h = 3.0;
  static constexpr const char* name = "quintic_spline";

  explicit QuinticSpline(double smoothing_length) : KernelScale(smoothing_length, 7.0, 478.0) {}

  [[nodiscard]] double support_radius() const { return support_over_h * h; }

  [[nodiscard]] double w(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
    const double a5 = a * a * a * a * a;
    if (q >= 2.0) return w_norm * a5;
    const double b5 = b * b * b * b * b;
    if (q >= 1.0) return w_norm * (a5 - 6.0 * b5);
    return w_norm * (a5 - 6.0 * b5 + 15.0 * c * c * c * c * c);
  }

  // dW/dq = -5 w_norm [(3-q)^4 - 6 (2-q)^4 + 15 (1-q)^4]; for q < 1 that bracket is
  // 24 q - 24 q^3 + 10 q^4, so F = dW/dq / (q h^2) has no 0/0 at r = 0.
  [[nodiscard]] double f(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    if (q < 1.0) return -5.0 * f_norm * (24.0 - 24.0 * q * q + 10.0 * q * q * q);
    const double a = 3.0 - q, b = 2.0 - q;
    const double a4 = a * a * a * a;
    const double bracket = q >= 2.0 ? a4 : a4 - 6.0 * b * b * b * b;
    return -5.0 * f_norm * bracket / q;
  }
  [[nodiscard]] double f(double r, double /*inv_r*/) const { return f(r); }
};

// M1'_xx of the square lattice of spacing dx: the SPH gradient sum_j V_j (f_j - f_i) grad W_ij
// of f = x at a lattice point, 1 where the lattice sum is exact. A hydrostatic column on the
// lattice holds still only where its pressure gradient is rho g / M1'_xx (benchmarks/
// lattice_stability prints the same number).
template <class Kernel>
double lattice_gradient_moment(const Kernel& kernel, double dx) {
  const double rc = kernel.support_radius();
  const int n = static_cast<int>(std::ceil(rc / dx));
  double sum = 0.0;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const double x = i * dx, y = j * dx;
      const double r = std::hypot(x, y);
      if (r > 0.0 && r < rc) sum -= x * x * kernel.f(r);  // grad W = x F, f_j - f_i = -x_ij
    }
  }
  return sum * dx * dx;
}

}  // namespace ghostfsi::kernels
