// Fills the fluid regions of a case with particles on a lattice and sets their initial state.
#pragma once

#include "case/case.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi::sph {

// Particles at x_min + (i + 1/2) dx; a lattice point belongs to the first region that holds it.
// A region with lattice = "shape" is filled on its own lattice, carried with its rotation.
// Throws CaseError naming a region that received no particle.
FluidState make_initial_state(const Case& c);

// The analytic Taylor-Green field u = U sin(kx) cos(ky), v = -U cos(kx) sin(ky), k = 2 pi / L,
// and its pressure rho U^2/4 (cos 2kx + cos 2ky), all decaying with viscosity nu.
struct TaylorGreenField {
  double U, k, nu, rho0;
  [[nodiscard]] double decay(double t) const;  // exp(-2 k^2 nu t) for velocity
  [[nodiscard]] double u(double x, double y, double t) const;
  [[nodiscard]] double v(double x, double y, double t) const;
  [[nodiscard]] double p(double x, double y, double t) const;
};

}  // namespace ghostfsi::sph
