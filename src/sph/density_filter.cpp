#include "sph/density_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "boundary/line_of_sight.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "sph/fluid_pass.hpp"
#include "sph/physics_dispatch.hpp"

namespace ghostfsi::sph {

namespace {

// The part of rho_i - rho_j that (14) corrects: all of it (the paper's), or its departure from
// the hydrostatic difference rho (g / c^2).(x_i - x_j) at the pair's mean density, which is
// dp = rho g.dx of (10) integrated to second order (fluid.density_filter_hydrostatic).
template <bool Hydrostatic>
GHOSTFSI_FORCE_INLINE double corrected_difference(double rhoi, double rhoj, double dx, double dy,
                                                  const FluidModel& model) {
  if constexpr (Hydrostatic) {
    return rhoi - rhoj - model.filter_hydrostatic_part(0.5 * (rhoi + rhoj), dx, dy);
  } else {
    return rhoi - rhoj;
  }
}

template <bool Hydrostatic, class Kernel, class Sight>
void correct_density_with(const Kernel& k, const parallel::CellGrid& grid, const FluidModel& model,
                          double omega, const double* x, const double* y, const double* m,
                          const double* rho, const double* wall_w, const double* wall_dw,
                          double* rho_out, const Sight& sight) {
  const double rc2 = k.support_radius() * k.support_radius();
  const double w0 = k.w(0.0);
  parallel::for_each_particle_by_cell(
      grid, [&](std::uint32_t i, const parallel::CellRange* ranges, int nr) {
        const double rhoi = rho[i];
        // The particle itself and its wall particles' sums, then its fluid neighbours.
        double num = wall_dw != nullptr ? wall_dw[i] : 0.0;
        double den = w0 * m[i] / rhoi + (wall_w != nullptr ? wall_w[i] : 0.0);
        for_each_visible_neighbour(
            sight, ranges, nr, x, y, i, rc2,
            [&](std::uint32_t j, double dx, double dy, double r2) GHOSTFSI_INLINE_LAMBDA {
              const double w = k.w(std::sqrt(r2)) * m[j] / rho[j];
              num += corrected_difference<Hydrostatic>(rhoi, rho[j], dx, dy, model) * w;
              den += w;
            });
        rho_out[i] = rhoi - omega * num / den;  // (14)
      });
}

template <class Kernel>
std::array<double, 4> interpolation_sums_with(const Kernel& k, const parallel::CellGrid& grid,
                                              double px, double py, const double* x,
                                              const double* y, const double* vx, const double* vy,
                                              const double* p, const double* m, const double* rho) {
  parallel::CellRange ranges[parallel::kMaxRanges];
  const int nr = parallel::ranges_of_point(grid, px, py, ranges);
  const double rc2 = k.support_radius() * k.support_radius();
  double sw = 0.0, su = 0.0, sv = 0.0, sp = 0.0;
  auto add = [&](std::uint32_t j, double r2) {
    const double w = k.w(std::sqrt(r2)) * m[j] / rho[j];
    sw += w;
    su += w * vx[j];
    sv += w * vy[j];
    sp += w * p[j];
  };
  parallel::for_each_neighbour(ranges, nr, x, y, px, py, rc2,
                               [&](std::uint32_t j, double, double, double r2)
                                   GHOSTFSI_INLINE_LAMBDA { add(j, r2); });
  // A particle sitting exactly on the point is skipped by the r2 > 0 rule; count it here.
  for (int q = 0; q < nr; ++q) {
    for (std::uint32_t j = ranges[q].begin; j < ranges[q].end; ++j) {
      if (x[j] + ranges[q].shift_x == px && y[j] + ranges[q].shift_y == py) add(j, 0.0);
    }
  }
  return {sw, su, sv, sp};
}

}  // namespace

void correct_density(KernelKind kind, const parallel::CellGrid& grid, const FluidModel& model,
                     double omega, const double* x, const double* y, const double* m,
                     const double* rho, const double* wall_w, const double* wall_dw,
                     double* rho_out, const boundary::WallSegments* walls) {
  auto with = [&](const auto& sight) {
    with_kernel(kind, model.h, [&](const auto& k) {
      if (model.filter_hydrostatic()) {
        correct_density_with<true>(k, grid, model, omega, x, y, m, rho, wall_w, wall_dw, rho_out,
                                   sight);
      } else {
        correct_density_with<false>(k, grid, model, omega, x, y, m, rho, wall_w, wall_dw, rho_out,
                                    sight);
      }
    });
  };
  if (walls != nullptr) {
    // The grid was binned before the step's drift, which moves a particle far less than a cell.
    const double slack = std::max(grid.cell_size_x(), grid.cell_size_y());
    with(boundary::WallSight::make(walls, &grid, x, y, support_radius(kind, model.h), slack));
  } else {
    with(sph::NoSight{});
  }
}

std::array<double, 4> interpolation_sums_at(KernelKind kind, const parallel::CellGrid& grid,
                                            double h, double px, double py, const double* x,
                                            const double* y, const double* vx, const double* vy,
                                            const double* p, const double* m, const double* rho) {
  return with_kernel(kind, h, [&](const auto& k) {
    return interpolation_sums_with(k, grid, px, py, x, y, vx, vy, p, m, rho);
  });
}

}  // namespace ghostfsi::sph
