// The fluid-fluid pass: continuity (6), momentum (7) with (8) and (9), and the particle
// displacement sums (12)-(13) over the cell grid, each pair evaluated once. It needs no
// atomics, and every particle's sums come in an order fixed by the cell rows alone, so it
// gives the same bits on any number of threads (parallel/pair_once.hpp). The physics switches
// are template parameters chosen once per scene.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "ghostfsi/parallel/pair_once.hpp"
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
  // If set, each particle's own share in the pressure factor of (7), per particle instead of
  // the model's one rule: fluid.sum_at_walls takes the sum for the particles whose support
  // reaches a wall and the model's difference form for the others.
  const double* own_p_share = nullptr;

  [[nodiscard]] double own_share(std::uint32_t i, const FluidModel& model) const {
    return own_p_share != nullptr ? own_p_share[i] : model.own_pressure_share(p_over_rho2[i]);
  }
};

struct PairOutputs {
  double* ax;
  double* ay;
  double* drho;
  double* shift_x;  // displacement (12), m
  double* shift_y;
  double* shift_factor = nullptr;  // if set: the factor on the sums, for the ghost pass
};

// Without walls no pair can be cut: the line-of-sight test compiles away.
struct NoSight {
  static constexpr bool active = false;
  struct Near {};
  bool gather(double, double, Near&) const { return true; }
  static bool blocked(const Near&, kernels::Vec2, kernels::Vec2) { return false; }
};

// pair(j, dx, dy, r2) for every neighbour j of i in ranges within rc whose line of sight to i
// crosses none of the walls gathered around i, with dx = x_i - x_j.
template <class Sight, class Pair>
GHOSTFSI_FORCE_INLINE void for_each_visible_neighbour(const typename Sight::Near& walls_near,
                                                      const parallel::CellRange* ranges, int nr,
                                                      const double* x, const double* y,
                                                      std::uint32_t i, double rc2, Pair&& pair) {
  parallel::for_each_neighbour(
      ranges, nr, x, y, x[i], y[i], rc2,
      [&](std::uint32_t j, double dx, double dy, double r2) GHOSTFSI_INLINE_LAMBDA {
        if constexpr (Sight::active) {
          if (walls_near.n > 0) {
            // j's own coordinates unless the pair is through a periodic image: x_i - dx is x_j
            // only up to round-off, and both sides must ask about the same two points.
            const kernels::Vec2 xi{x[i], y[i]};
            const bool image = xi.x - x[j] != dx || xi.y - y[j] != dy;
            const kernels::Vec2 xj =
                image ? kernels::Vec2{xi.x - dx, xi.y - dy} : kernels::Vec2{x[j], y[j]};
            if (Sight::blocked(walls_near, xi, xj)) return;
          }
        }
        pair(j, dx, dy, r2);
      });
}

// The same, gathering the walls around i first.
template <class Sight, class Pair>
GHOSTFSI_FORCE_INLINE void for_each_visible_neighbour(const Sight& sight,
                                                      const parallel::CellRange* ranges, int nr,
                                                      const double* x, const double* y,
                                                      std::uint32_t i, double rc2, Pair&& pair) {
  [[maybe_unused]] typename Sight::Near walls_near;
  if constexpr (Sight::active) sight.gather(x[i], y[i], walls_near);
  for_each_visible_neighbour<Sight>(walls_near, ranges, nr, x, y, i, rc2,
                                    static_cast<Pair&&>(pair));
}

// What one pair gives its second particle j.
struct FluidShare {
  std::uint32_t j;
  double ax, ay;  // (7)-(9)
  double div;     // (6) without rho_j
  double sx, sy;  // (12) sums
  double r;       // (13) sum; one neighbour more
};

// The pass's accumulators beside its outputs, grown with the particle count and kept.
struct FluidPassScratch {
  std::vector<double> r_sum;   // (13): sum of neighbour distances
  std::vector<double> n_near;  // and their number
};

// Each pair is evaluated once (parallel/pair_once.hpp) and its terms go to both particles
// with their signs: every term of (6)-(9) and (12) is symmetric in i and j up to the sign of
// x_ij and v_ij (kernels/wcsph.hpp), so the momentum the pair gives i is exactly what it takes
// from j. The tensile control's pressure share is each particle's own and is taken per side.
template <class Kernel, bool Viscous, bool ArtVisc, int Shift, class Sight = NoSight>
void fluid_pass(const Kernel& kernel, const parallel::CellGrid& grid, const FluidModel& model,
                const PairInputs& in, const PairOutputs& out, double shift_scale,
                FluidPassScratch& scratch, const Sight& sight = Sight{}) {
  const double rc = kernel.support_radius();
  const double rc2 = rc * rc;
  const double h = model.h;
  const double nu = model.nu;
  const double eta2 = model.eta2;
  const double inv_wdx = model.inv_w_dx;
  const std::size_t owned = grid.cell_begin(grid.nx() * grid.ny());
  // Only (12) scales by the mean neighbour distance (13); delta+ needs no such sums.
  constexpr bool kMeanSpacing = Shift == kShiftXu;
  if constexpr (kMeanSpacing) {
    if (scratch.r_sum.size() < owned) scratch.r_sum.resize(owned);
    if (scratch.n_near.size() < owned) scratch.n_near.resize(owned);
  }
  double* const r_sum = scratch.r_sum.data();
  double* const n_near = scratch.n_near.data();
  auto begin = [&](std::uint32_t lo, std::uint32_t hi) {
    for (std::uint32_t i = lo; i < hi; ++i) {
      out.ax[i] = out.ay[i] = out.drho[i] = 0.0;
      if constexpr (Shift) out.shift_x[i] = out.shift_y[i] = 0.0;
      if constexpr (kMeanSpacing) r_sum[i] = n_near[i] = 0.0;
    }
  };
  auto add = [&](const FluidShare& s) GHOSTFSI_INLINE_LAMBDA {
    out.ax[s.j] += s.ax;
    out.ay[s.j] += s.ay;
    out.drho[s.j] += s.div;
    if constexpr (Shift) {
      out.shift_x[s.j] += s.sx;
      out.shift_y[s.j] += s.sy;
    }
    if constexpr (kMeanSpacing) {
      r_sum[s.j] += s.r;
      n_near[s.j] += 1.0;
    }
  };
  auto particle = [&](std::uint32_t i, const parallel::CellRange* forward, int nf,
                      const parallel::CellRange* halo, int nh) {
    const double vxi = in.vx[i], vyi = in.vy[i];
    const double p_i = in.p_over_rho2[i];
    const double Pi = in.own_share(i, model);
    const double mi = in.m[i];
    const double rhoi = in.rho[i];
    const double inv_rhoi = in.inv_rho[i];
    const double voli = in.vol[i];
    double acc_x = 0.0, acc_y = 0.0, div = 0.0;
    double sh_x = 0.0, sh_y = 0.0, rs = 0.0, nn = 0.0;
    // The pair's terms: i's into the sums above, j's returned.
    auto pair = [&](std::uint32_t j, double dx, double dy, double r2) GHOSTFSI_INLINE_LAMBDA {
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double F = kernel.f(r, inv_r);
      const double gx = dx * F;  // grad_i W_ij = -grad_j W_ji
      const double gy = dy * F;
      const double dvx = vxi - in.vx[j];
      const double dvy = vyi - in.vy[j];
      const double mj = in.m[j];
      const double p_j = in.p_over_rho2[j];
      const double dv_g = dvx * gx + dvy * gy;
      div += in.vol[j] * dv_g;  // (6)
      FluidShare sj{j, 0.0, 0.0, voli * dv_g, 0.0, 0.0, r};
      double fac_i = kernels::pressure_factor(Pi, p_j);  // (7)
      double fac_j = kernels::pressure_factor(in.own_share(j, model), p_i);
      if constexpr (ArtVisc) {
        const double art = kernels::artificial_viscosity(
            model.alpha, h, model.c, 0.5 * (rhoi + in.rho[j]), dvx * dx + dvy * dy, r2);  // (8)
        fac_i += art;
        fac_j += art;
      }
      acc_x -= mj * fac_i * gx;
      acc_y -= mj * fac_i * gy;
      sj.ax = mi * fac_j * gx;
      sj.ay = mi * fac_j * gy;
      if constexpr (Viscous) {
        // (9): m_j (mu_i + mu_j)/(rho_i rho_j) = nu m_j (1/rho_i + 1/rho_j)
        const double k = nu * (inv_rhoi + in.inv_rho[j]) * r2 * F / (r2 + eta2);
        acc_x += k * mj * dvx;
        acc_y += k * mj * dvy;
        sj.ax -= k * mi * dvx;
        sj.ay -= k * mi * dvy;
      }
      if constexpr (Shift) {
        if constexpr (Shift == kShiftDeltaPlus) {
          const double g = kernels::delta_plus_shift_weight(F, kernel.w(r) * inv_wdx);
          sh_x += dx * (in.vol[j] * g);
          sh_y += dy * (in.vol[j] * g);
          sj.sx = -dx * (voli * g);
          sj.sy = -dy * (voli * g);
        } else {
          const double inv_r3 = inv_r * inv_r * inv_r;  // (12): x_ij/|x_ij|^3 m_j
          sh_x += dx * (mj * inv_r3);
          sh_y += dy * (mj * inv_r3);
          sj.sx = -dx * (mi * inv_r3);
          sj.sy = -dy * (mi * inv_r3);
          rs += r;  // (13)
          nn += 1.0;
        }
      }
      return sj;
    };
    [[maybe_unused]] typename Sight::Near walls_near;
    if constexpr (Sight::active) sight.gather(in.x[i], in.y[i], walls_near);
    for_each_visible_neighbour<Sight>(walls_near, forward, nf, in.x, in.y, i, rc2,
                                      [&](std::uint32_t j, double dx, double dy, double r2)
                                          GHOSTFSI_INLINE_LAMBDA { add(pair(j, dx, dy, r2)); });
    if (nh > 0) {
      for_each_visible_neighbour<Sight>(walls_near, halo, nh, in.x, in.y, i, rc2,
                                        [&](std::uint32_t j, double dx, double dy, double r2)
                                            GHOSTFSI_INLINE_LAMBDA { (void)pair(j, dx, dy, r2); });
    }
    out.ax[i] += acc_x;
    out.ay[i] += acc_y;
    out.drho[i] += div;
    if constexpr (Shift) {
      out.shift_x[i] += sh_x;
      out.shift_y[i] += sh_y;
    }
    if constexpr (kMeanSpacing) {
      r_sum[i] += rs;
      n_near[i] += nn;
    }
  };
  auto end = [&](std::uint32_t lo, std::uint32_t hi) {
    for (std::uint32_t i = lo; i < hi; ++i) {
      out.ax[i] += model.gx;
      out.ay[i] += model.gy;
      out.drho[i] *= in.rho[i];
      if constexpr (Shift) {
        // delta+: beta CFL Ma (2h)^2 = 4 h beta v_max dt; (12): beta v_max dt r0^2 / m_i.
        double s = -4.0 * h * shift_scale;
        if constexpr (kMeanSpacing) {
          const double r0 = n_near[i] > 0.0 ? r_sum[i] / n_near[i] : 0.0;
          s = shift_scale * r0 * r0 / in.m[i];
        }
        out.shift_x[i] *= s;
        out.shift_y[i] *= s;
        if (out.shift_factor != nullptr) out.shift_factor[i] = s;
      }
    }
  };
  parallel::for_each_particle_pairs_once(grid, begin, particle, end);
}

// Chooses the instantiation for this scene's physics; shift_scale = beta v_max dt. With walls,
// pairs whose line of sight crosses a wall segment are cut (boundary/line_of_sight.hpp).
void compute_fluid_rates(KernelKind kind, const parallel::CellGrid& grid, const FluidModel& model,
                         const PairInputs& in, const PairOutputs& out, double shift_scale,
                         FluidPassScratch& scratch, const boundary::WallSegments* walls = nullptr);

}  // namespace ghostfsi::sph
