// Pair terms of the weakly compressible SPH equations of Long et al. (2017), section 3.
// Every function is symmetric in (i, j) up to the sign of x_ij and v_ij, so that a pair
// evaluated from both sides gives exactly opposite momentum contributions.
#pragma once

#include <cmath>

namespace ghostfsi::kernels {

// Continuity summand of (6) without the leading rho_i: m_j/rho_j (v_ij . grad_i W_ij).
inline double continuity_term(double mj, double rhoj, double vij_dot_gradw) {
  return mj / rhoj * vij_dot_gradw;
}

// Pressure factor of (7): p_i/rho_i^2 + p_j/rho_j^2 (each particle's share precomputed).
inline double pressure_factor(double pi_over_rho2_i, double pi_over_rho2_j) {
  return pi_over_rho2_i + pi_over_rho2_j;
}

// Monaghan artificial viscosity Pi_ij (8); zero for separating pairs.
inline double artificial_viscosity(double alpha, double h, double c_mean, double rho_mean,
                                   double vij_dot_xij, double r2) {
  if (vij_dot_xij >= 0.0) return 0.0;
  return -alpha * c_mean / rho_mean * h * vij_dot_xij / r2;
}

// Morris laminar viscosity coefficient (9) for the summand k * v_ij.
// We use Morris et al. (1997)'s own form with mu = rho nu, (mu_i + mu_j)/(rho_i rho_j):
// it equals the paper's (nu_i + nu_j)/rho_j when rho_i = rho_j, and unlike that form it
// is symmetric in i and j, so the viscous force conserves momentum to round-off.
// xij_dot_gradw = r^2 F(r); eta2 = (0.1 h)^2.
inline double morris_viscosity_coefficient(double mj, double mu_i, double mu_j, double rhoi,
                                           double rhoj, double xij_dot_gradw, double r2,
                                           double eta2) {
  return mj * (mu_i + mu_j) * xij_dot_gradw / (rhoi * rhoj * (r2 + eta2));
}

// Pair weight of delta+-SPH's particle displacement (Sun et al. 2017) on x_ij:
// (1 + R (W_ij / W(dx))^4) F(r_ij), with grad_i W_ij = x_ij F and R = 0.2. Without the
// fourth-power term a cubic spline's gradient vanishes as r -> 0 and lets pairs close.
inline double delta_plus_shift_weight(double F, double w_over_wdx) {
  const double w2 = w_over_wdx * w_over_wdx;
  return F * (1.0 + 0.2 * w2 * w2);
}

// Linear equation of state (10): p = p0 + c^2 (rho - rho0).
inline double pressure_from_density(double rho, double rho0, double c2, double p0) {
  return p0 + c2 * (rho - rho0);
}

inline double density_from_pressure(double p, double rho0, double c2, double p0) {
  return rho0 + (p - p0) / c2;
}

// Sound-speed rule (11) after Morris et al. (1997): c^2 = phi max(V^2, nu V / L0, F L0) / delta.
// The paper's typeset form is garbled; this is Morris's eq. (4.4) with its problem factor phi.
inline double sound_speed_morris(double phi, double delta, double v_max, double nu, double L0,
                                 double body_force) {
  const double a = v_max * v_max;
  const double b = nu * v_max / L0;
  const double c = body_force * L0;
  const double m = a > b ? (a > c ? a : c) : (b > c ? b : c);
  return std::sqrt(phi * m / delta);
}

}  // namespace ghostfsi::kernels
