// The fluid-fluid pass: continuity (6), momentum (7) with (8) and (9), and the particle
// displacement sums (12)-(13), gathered per particle over the cell grid. Each particle
// writes only its own rates, so the pass needs no atomics and gives the same bits with any
// number of threads. The physics switches are template parameters chosen once per scene.
#pragma once

#include <cmath>
#include <cstddef>

#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "sph/fluid_model.hpp"

namespace ghostfsi::boundary {
class WallSegments;
}

namespace ghostfsi::sph {

// Per-particle values the pair loop reads, in sorted order.
struct PairInputs {
  const double* x;
  const double* y;
  const double* vx;  // velocity at the evaluation time
  const double* vy;
  const double* m;
  const double* rho;
  const double* inv_rho;
  const double* vol;  // m / rho
  const double* p_over_rho2;
};

struct PairOutputs {
  double* ax;
  double* ay;
  double* drho;
  double* shift_x;  // displacement (12), m
  double* shift_y;
  double* shift_factor = nullptr;  // if set: beta v_max dt r0^2 / m_i, for the ghost pass
};

// Without walls no pair can be cut: the line-of-sight test compiles away.
struct NoSight {
  static constexpr bool active = false;
  struct Near {};
  bool gather(double, double, Near&) const { return true; }
  static bool blocked(const Near&, kernels::Vec2, kernels::Vec2) { return false; }
};

// pair(j, dx, dy, r2) for every neighbour j of i within rc whose line of sight to i crosses no
// wall segment, with dx = x_i - x_j.
template <class Sight, class Pair>
GHOSTFSI_FORCE_INLINE void for_each_visible_neighbour(const Sight& sight,
                                                      const parallel::CellRange* ranges, int nr,
                                                      const double* x, const double* y,
                                                      std::uint32_t i, double rc2, Pair&& pair) {
  [[maybe_unused]] typename Sight::Near walls_near;
  if constexpr (Sight::active) sight.gather(x[i], y[i], walls_near);
  parallel::for_each_neighbour(
      ranges, nr, x, y, x[i], y[i], rc2,
      [&](std::uint32_t j, double dx, double dy, double r2) GHOSTFSI_INLINE_LAMBDA {
        if constexpr (Sight::active) {
          const kernels::Vec2 xi{x[i], y[i]};
          if (walls_near.n > 0 && Sight::blocked(walls_near, xi, {xi.x - dx, xi.y - dy})) return;
        }
        pair(j, dx, dy, r2);
      });
}

template <class Kernel, bool Viscous, bool ArtVisc, bool Shift, class Sight = NoSight>
void fluid_pass(const Kernel& kernel, const parallel::CellGrid& grid, const FluidModel& model,
                const PairInputs& in, const PairOutputs& out, double shift_scale,
                const Sight& sight = Sight{}) {
  const double rc = kernel.support_radius();
  const double rc2 = rc * rc;
  const double h = model.h;
  const double nu = model.nu;
  const double eta2 = model.eta2;
  parallel::for_each_particle_by_cell(grid, [&](std::uint32_t i, const parallel::CellRange* ranges,
                                                int nr) {
    const double vxi = in.vx[i], vyi = in.vy[i];
    const double Pi = model.own_pressure_share(in.p_over_rho2[i]);
    const double rhoi = in.rho[i];
    const double inv_rhoi = in.inv_rho[i];
    double acc_x = 0.0, acc_y = 0.0, div = 0.0;
    double sh_x = 0.0, sh_y = 0.0, r_sum = 0.0;
    int n_near = 0;
    for_each_visible_neighbour(
        sight, ranges, nr, in.x, in.y, i, rc2,
        [&](std::uint32_t j, double dx, double dy, double r2) GHOSTFSI_INLINE_LAMBDA {
          const double r = std::sqrt(r2);
          const double inv_r = 1.0 / r;
          const double F = kernel.f(r, inv_r);
          const double gx = dx * F;  // grad_i W_ij
          const double gy = dy * F;
          const double dvx = vxi - in.vx[j];
          const double dvy = vyi - in.vy[j];
          const double mj = in.m[j];
          div += in.vol[j] * (dvx * gx + dvy * gy);                      // (6)
          double fac = kernels::pressure_factor(Pi, in.p_over_rho2[j]);  // (7)
          if constexpr (ArtVisc) {
            fac += kernels::artificial_viscosity(model.alpha, h, model.c, 0.5 * (rhoi + in.rho[j]),
                                                 dvx * dx + dvy * dy, r2);  // (8)
          }
          acc_x -= mj * fac * gx;
          acc_y -= mj * fac * gy;
          if constexpr (Viscous) {
            // (9): m_j (mu_i + mu_j)/(rho_i rho_j) = nu m_j (1/rho_i + 1/rho_j)
            const double k = nu * mj * (inv_rhoi + in.inv_rho[j]) * r2 * F / (r2 + eta2);
            acc_x += k * dvx;
            acc_y += k * dvy;
          }
          if constexpr (Shift) {
            const double w = mj * inv_r * inv_r * inv_r;  // (12): x_ij/|x_ij|^3 m_j
            sh_x += dx * w;
            sh_y += dy * w;
            r_sum += r;  // (13)
            ++n_near;
          }
        });
    out.ax[i] = acc_x + model.gx;
    out.ay[i] = acc_y + model.gy;
    out.drho[i] = rhoi * div;
    if constexpr (Shift) {
      const double r0 = n_near > 0 ? r_sum / n_near : 0.0;
      const double s = shift_scale * r0 * r0 / in.m[i];
      out.shift_x[i] = s * sh_x;
      out.shift_y[i] = s * sh_y;
      if (out.shift_factor != nullptr) out.shift_factor[i] = s;
    }
  });
}

// Chooses the instantiation for this scene's physics; shift_scale = beta v_max dt. With walls,
// pairs whose line of sight crosses a wall segment are cut (boundary/line_of_sight.hpp).
void compute_fluid_rates(KernelKind kind, const parallel::CellGrid& grid, const FluidModel& model,
                         const PairInputs& in, const PairOutputs& out, double shift_scale,
                         const boundary::WallSegments* walls = nullptr);

}  // namespace ghostfsi::sph
