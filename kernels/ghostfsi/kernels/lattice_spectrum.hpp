// The fastest modes of the pair sums on the square lattice of spacing dx: what bounds a stable
// time step. Linearised about rest, a plane wave exp(i k.x) on the lattice evolves by
// - (6), (7) and (10): a sound wave of frequency omega(k) = c |S(k)|, with
//   S(k) = sum_j V_j sin(k.x_ij) grad_i W_ij (the cosine part cancels, grad W being odd);
// - (9) alone, for a shear wave: a decay rate lambda(k) = nu L(k), with
//   L(k) = sum_j 2 V_j (-x_ij.grad_i W_ij) / (r_ij^2 + eta^2) (1 - cos k.x_ij).
// For k -> 0 both tend to the continuum's, |S| -> |k| and L -> k^2; their largest values over
// the Brillouin zone set how far the time integrator may step.
#pragma once

#include <algorithm>
#include <cmath>

namespace ghostfsi::kernels {

struct LatticeRates {
  double acoustic;  // max_k |S(k)|, 1/m: omega_max / c
  double viscous;   // max_k L(k), 1/m^2: lambda_max / nu
};

// Every neighbour x_ij = (a dx, b dx) of a lattice site within the support, with F = W'/r.
template <class Kernel, class Visit>
void for_each_lattice_neighbour(const Kernel& kernel, double dx, Visit&& visit) {
  const double rc = kernel.support_radius();
  const int n = static_cast<int>(std::ceil(rc / dx));
  for (int a = -n; a <= n; ++a) {
    for (int b = -n; b <= n; ++b) {
      const double x = a * dx, y = b * dx, r = std::hypot(x, y);
      if (r > 0.0 && r < rc) visit(x, y, r, kernel.f(r));
    }
  }
}

// |S(k)| of the sound wave with wave vector (kx, ky), 1/m.
template <class Kernel>
double lattice_acoustic_rate(const Kernel& kernel, double dx, double kx, double ky) {
  double sx = 0.0, sy = 0.0;
  for_each_lattice_neighbour(kernel, dx, [&](double x, double y, double, double F) {
    const double s = std::sin(kx * x + ky * y) * dx * dx * F;
    sx += s * x;
    sy += s * y;
  });
  return std::hypot(sx, sy);
}

// L(k) of the shear wave with wave vector (kx, ky) under (9), 1/m^2; eta2 = (0.1 h)^2.
template <class Kernel>
double lattice_viscous_rate(const Kernel& kernel, double dx, double eta2, double kx, double ky) {
  double sum = 0.0;
  for_each_lattice_neighbour(kernel, dx, [&](double x, double y, double r, double F) {
    sum += 2.0 * dx * dx * (-r * r * F) / (r * r + eta2) * (1.0 - std::cos(kx * x + ky * y));
  });
  return sum;
}

// The largest of both over the Brillouin zone [0, pi/dx]^2 (the lattice's symmetry gives the
// rest), on a grid of 64 x 64 wave vectors: the maxima are smooth, so the grid's step of
// pi/(64 dx) costs them well under 1 %.
template <class Kernel>
LatticeRates lattice_rates(const Kernel& kernel, double dx, double eta2) {
  constexpr int kSteps = 64;
  const double dk = 3.14159265358979323846 / (kSteps * dx);
  LatticeRates m{0.0, 0.0};
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= i; ++j) {  // and its mirror (j, i)
      const double kx = i * dk, ky = j * dk;
      m.acoustic = std::max(m.acoustic, lattice_acoustic_rate(kernel, dx, kx, ky));
      m.viscous = std::max(m.viscous, lattice_viscous_rate(kernel, dx, eta2, kx, ky));
    }
  }
  return m;
}

}  // namespace ghostfsi::kernels
