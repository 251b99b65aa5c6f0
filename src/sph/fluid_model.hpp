// The constants of the fluid equations, fixed when the scene is built.
#pragma once

#include "case/case.hpp"

namespace ghostfsi::sph {

struct FluidModel {
  double rho0 = 1000.0;
  double c = 0.0, c2 = 0.0;  // sound speed of (10)
  double p0 = 0.0;
  double h = 0.0;
  double nu = 0.0;
  double eta2 = 0.0;  // (0.1 h)^2 of (9)
  double alpha = 0.0;
  double gx = 0.0, gy = 0.0;
  double beta = 0.0;  // particle displacement (12)
  // Where p_i < 0, (7) takes p_j - p_i: the pair sum of the pressures pulls particles
  // together at negative pressure (the tensile instability); their difference does not.
  bool tensile_control = false;
  bool shift_velocity_correction = false;  // v += (grad v) dr with the displacement (12)

  // The particle's own share in the pressure factor of (7): P_i, or -P_i under the control.
  [[nodiscard]] double own_pressure_share(double p_over_rho2) const {
    return tensile_control && p_over_rho2 < 0.0 ? -p_over_rho2 : p_over_rho2;
  }
  // What a boundary pass adds times sum_k m_k grad W_ik to turn the sums with its boundary
  // particles into the differences the control asks for: 2 P_i where it acts, else 0.
  [[nodiscard]] double boundary_tensile_share(double p_over_rho2) const {
    return p_over_rho2 - own_pressure_share(p_over_rho2);
  }

  [[nodiscard]] bool viscous() const { return nu > 0.0; }
  [[nodiscard]] bool artificial_viscosity() const { return alpha > 0.0; }
  [[nodiscard]] bool shifting() const { return beta > 0.0; }
};

inline FluidModel make_fluid_model(const FluidSpec& f) {
  FluidModel m;
  m.rho0 = f.rho0;
  m.c = f.c0;
  m.c2 = f.c0 * f.c0;
  m.p0 = f.p0;
  m.h = f.h();
  m.nu = f.nu;
  m.eta2 = 0.01 * m.h * m.h;
  m.alpha = f.alpha_pi;
  m.gx = f.body_force[0];
  m.gy = f.body_force[1];
  m.beta = f.shifting_beta;
  m.tensile_control = f.tensile_control;
  m.shift_velocity_correction = f.shifting_velocity_correction && f.shifting_beta > 0.0;
  return m;
}

}  // namespace ghostfsi::sph
