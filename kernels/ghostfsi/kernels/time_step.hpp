// Explicit stability limits of WCSPH (Morris, Fox & Zhu 1997, eqs. 4.5-4.7; Monaghan 1992).
#pragma once

#include <cmath>
#include <limits>

namespace ghostfsi::kernels {

struct StepLimits {
  double acoustic = std::numeric_limits<double>::infinity();
  double viscous = std::numeric_limits<double>::infinity();
  double force = std::numeric_limits<double>::infinity();
  [[nodiscard]] double min() const {
    const double m = acoustic < viscous ? acoustic : viscous;
    return m < force ? m : force;
  }
};

// How far the step may go on the particle lattice's fastest modes (lattice_spectrum.hpp). The
// kick-drift-kick step with its predictor (Simulation::evaluate_rates) keeps a sound wave stable
// while omega dt < 0.755, the density being predicted with its extrapolated mid-step rate, and
// the viscous term while lambda dt < 1, the velocity being predicted by Euler (the amplification
// of one mode per step, by eigenvalues). The bounds leave a margin for what the lattice does
// not hold, disordered particles and walls: still water (cubic spline, h/dx = 1.25) goes
// unstable at omega dt = 0.75 of the lattice, Poiseuille flow at lambda dt = 0.91.
inline constexpr double kAcousticStepBound = 0.70;  // omega_max dt
inline constexpr double kViscousStepBound = 0.85;   // lambda_max dt

// Acoustic: dt <= C h / (c + |v|max); viscous: dt <= C h^2 / nu; force: dt <= C sqrt(h/|a|max).
inline StepLimits step_limits(double h, double c, double v_max, double nu, double a_max,
                              double cfl_acoustic, double cfl_viscous, double cfl_force) {
  StepLimits s;
  s.acoustic = cfl_acoustic * h / (c + v_max);
  if (nu > 0.0) s.viscous = cfl_viscous * h * h / nu;
  if (a_max > 0.0) s.force = cfl_force * std::sqrt(h / a_max);
  return s;
}

}  // namespace ghostfsi::kernels
