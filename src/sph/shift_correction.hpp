// The velocity that goes with the particle displacement (12): a particle moved by dr off its
// path lands where the flow is v + (grad v) dr, and keeps its old velocity unless told.
// Uncorrected, the displacement carries momentum across a shear layer at the drift speed
// dr / dt = beta v_max |sum|, a few per cent of the flow's in a disordered wake, which damps
// the layer. The correction is the first-order Taylor step of Xu, Stansby & Laurence (2009),
// with the gradient renormalised, grad v_i = G_i B_i^-1, where
//   G_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij,   B_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij,
// over the fluid neighbours only: B makes the gradient exact for a linear field also where a
// wall or a free surface cuts the support, so the ghosts are not needed. Not the paper's.
#pragma once

#include <cmath>

#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "sph/fluid_pass.hpp"

namespace ghostfsi::sph {

struct ShiftCorrectionOutputs {
  double* dvx;  // (grad v) dr, m/s, added to the velocity with the step's last kick
  double* dvy;
};

template <class Kernel, class Sight>
void shift_velocity_correction(const Kernel& kernel, const parallel::CellGrid& grid,
                               const PairInputs& in, const double* shift_x, const double* shift_y,
                               const ShiftCorrectionOutputs& out, const Sight& sight) {
  const double rc = kernel.support_radius();
  const double rc2 = rc * rc;
  parallel::for_each_particle_by_cell(
      grid, [&](std::uint32_t i, const parallel::CellRange* ranges, int nr) {
        const double vxi = in.vx[i], vyi = in.vy[i];
        // -G and -B, from (v_i - v_j) and (x_i - x_j) with grad_i W = (x_i - x_j) F.
        double gxx = 0.0, gxy = 0.0, gyx = 0.0, gyy = 0.0;
        double bxx = 0.0, bxy = 0.0, byy = 0.0;
        for_each_visible_neighbour(sight, ranges, nr, in.x, in.y, i, rc2,
                                   [&](std::uint32_t j, double dx, double dy, double r2)
                                       GHOSTFSI_INLINE_LAMBDA {
                                         const double r = std::sqrt(r2);
                                         const double vf = in.vol[j] * kernel.f(r, 1.0 / r);
                                         const double dvx = vxi - in.vx[j], dvy = vyi - in.vy[j];
                                         gxx += vf * dvx * dx;
                                         gxy += vf * dvx * dy;
                                         gyx += vf * dvy * dx;
                                         gyy += vf * dvy * dy;
                                         bxx += vf * dx * dx;
                                         bxy += vf * dx * dy;
                                         byy += vf * dy * dy;
                                       });
        const double det = bxx * byy - bxy * bxy;
        // B is -I for a full support on a lattice; a particle with a sliver of one (a few
        // neighbours on a line) has no gradient to speak of and keeps its velocity.
        if (!(std::abs(det) > 1e-2)) {
          out.dvx[i] = 0.0;
          out.dvy[i] = 0.0;
          return;
        }
        // grad v = G B^-1 = (-G)(-B)^-1
        const double ixx = byy / det, ixy = -bxy / det, iyy = bxx / det;
        const double dudx = gxx * ixx + gxy * ixy, dudy = gxx * ixy + gxy * iyy;
        const double dvdx = gyx * ixx + gyy * ixy, dvdy = gyx * ixy + gyy * iyy;
        out.dvx[i] = dudx * shift_x[i] + dudy * shift_y[i];
        out.dvy[i] = dvdx * shift_x[i] + dvdy * shift_y[i];
      });
}

// Chooses the kernel's instantiation; with walls, pairs whose line of sight crosses a wall
// segment are cut as in the fluid pass.
void compute_shift_velocity_correction(KernelKind kind, double h, const parallel::CellGrid& grid,
                                       const PairInputs& in, const double* shift_x,
                                       const double* shift_y, const ShiftCorrectionOutputs& out,
                                       const boundary::WallSegments* walls = nullptr);

}  // namespace ghostfsi::sph
