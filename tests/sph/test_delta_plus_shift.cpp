// delta+-SPH's particle displacement (fluid.shifting = "delta_plus", Sun et al. 2017), the
// fluid pass's half: a lattice holds still, a particle moved off its site is sent back, and
// the displacement scales as beta v_max dt (the pass's shift_scale) times 4 h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"
#include "sph/fluid_pass.hpp"

namespace {

using ghostfsi::KernelKind;
using ghostfsi::parallel::CellGrid;
using ghostfsi::parallel::GridSpec;

struct Lattice {
  std::vector<double> x, y;  // in the grid's order
  std::vector<double> sx, sy;
};

// A 20 x 20 square lattice of spacing dx with particle `moved` (row-major index) displaced by
// (ex, ey) dx; returns the displacements of one fluid pass at shift_scale.
Lattice displace(double dx, int moved, double ex, double ey, double shift_scale) {
  const double h = 1.3 * dx;
  const int n_side = 20;
  std::vector<double> x0, y0;
  for (int j = 0; j < n_side; ++j) {
    for (int i = 0; i < n_side; ++i) {
      const bool is_moved = j * n_side + i == moved;
      x0.push_back((i + 0.5 + (is_moved ? ex : 0.0)) * dx);
      y0.push_back((j + 0.5 + (is_moved ? ey : 0.0)) * dx);
    }
  }
  GridSpec g;
  g.x_min = g.y_min = -dx;
  g.x_max = g.y_max = (n_side + 1) * dx;
  g.min_cell = 2.0 * h;
  CellGrid grid(g);
  EXPECT_TRUE(grid.bin(x0.data(), y0.data(), x0.size()));
  const std::size_t n = x0.size();
  Lattice l{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
            std::vector<double>(n)};
  for (std::size_t k = 0; k < n; ++k) {
    l.x[k] = x0[grid.order()[k]];
    l.y[k] = y0[grid.order()[k]];
  }
  std::vector<double> zero(n, 0.0), m(n, 1000.0 * dx * dx), rho(n, 1000.0), inv_rho(n, 1e-3);
  std::vector<double> vol(n, dx * dx), ax(n), ay(n), drho(n);
  ghostfsi::FluidSpec spec;
  spec.dx = dx;
  spec.h_over_dx = 1.3;
  spec.c0 = 10.0;
  spec.shifting_beta = 1.0;
  spec.shifting_delta_plus = true;
  const auto model = ghostfsi::sph::make_fluid_model(spec);
  const ghostfsi::sph::PairInputs in{l.x.data(), l.y.data(),     zero.data(), zero.data(), m.data(),
                                     rho.data(), inv_rho.data(), vol.data(),  zero.data()};
  const ghostfsi::sph::PairOutputs out{ax.data(), ay.data(), drho.data(), l.sx.data(), l.sy.data()};
  ghostfsi::sph::FluidPassScratch scratch;
  ghostfsi::sph::compute_fluid_rates(KernelKind::cubic_spline, grid, model, in, out, shift_scale,
                                     scratch);
  return l;
}

TEST(DeltaPlusDisplacement, SendsAMovedParticleBackAndLeavesTheLatticeAlone) {
  const double dx = 0.01, h = 1.3 * dx, scale = 1e-4;  // beta v_max dt, m
  const int moved = 10 * 20 + 10;
  const double ex = 0.2, ey = -0.1;
  const Lattice l = displace(dx, moved, ex, ey, scale);
  int checked = 0;
  for (std::size_t k = 0; k < l.x.size(); ++k) {
    const double rx = l.x[k] - 10.5 * dx, ry = l.y[k] - 10.5 * dx;
    if (std::hypot(rx - ex * dx, ry - ey * dx) < 1e-12) {
      // Back towards the site, and nearly along the way it came (the lattice is isotropic to
      // first order about its site).
      const double along = -(l.sx[k] * ex + l.sy[k] * ey) / std::hypot(ex, ey);
      EXPECT_GT(along, 0.8 * std::hypot(l.sx[k], l.sy[k]));
      // Of the size Sun et al. give: 4 h scale times a kernel-gradient sum of order 1/dx per
      // dx of displacement, so a fraction of a micrometre here, and well under the offset.
      EXPECT_GT(std::hypot(l.sx[k], l.sy[k]), 1e-3 * 4.0 * h * scale * std::hypot(ex, ey));
      EXPECT_LT(std::hypot(l.sx[k], l.sy[k]), 0.2 * dx * std::hypot(ex, ey));
      ++checked;
      continue;
    }
    // Particles of a whole support from the moved one and from the lattice's edge hold still,
    // to the round-off of a sum whose terms are about 4 h scale / dx.
    const double from_edge = std::min({l.x[k], l.y[k], 20 * dx - l.x[k], 20 * dx - l.y[k]});
    if (std::hypot(rx, ry) > 2.0 * h + dx && from_edge > 2.0 * h) {
      EXPECT_NEAR(l.sx[k], 0.0, 1e-12 * 4.0 * h * scale / dx);
      EXPECT_NEAR(l.sy[k], 0.0, 1e-12 * 4.0 * h * scale / dx);
    }
  }
  EXPECT_EQ(checked, 1);
}

// The pass's displacement of the moved particle against the sum written out over every other
// particle: -4 h scale sum_j V_j (1 + 0.2 (W_ij / W(dx))^4) F_ij x_ij.
TEST(DeltaPlusDisplacement, IsSunEtAlsSumOverTheNeighbours) {
  const double dx = 0.01, h = 1.3 * dx, scale = 1e-4;
  const Lattice l = displace(dx, 10 * 20 + 10, 0.2, -0.1, scale);
  const ghostfsi::kernels::CubicSpline w(h);
  const double xi = 10.7 * dx, yi = 10.4 * dx;
  double ex = 0.0, ey = 0.0;
  std::size_t self = l.x.size();
  for (std::size_t k = 0; k < l.x.size(); ++k) {
    const double rx = xi - l.x[k], ry = yi - l.y[k], r = std::hypot(rx, ry);
    if (r < 1e-12) {
      self = k;
      continue;
    }
    if (r >= 2.0 * h) continue;
    const double g = w.f(r) * (1.0 + 0.2 * std::pow(w.w(r) / w.w(dx), 4));
    ex -= 4.0 * h * scale * dx * dx * g * rx;
    ey -= 4.0 * h * scale * dx * dx * g * ry;
  }
  ASSERT_LT(self, l.x.size());
  EXPECT_NEAR(l.sx[self], ex, 1e-12 * std::hypot(ex, ey));
  EXPECT_NEAR(l.sy[self], ey, 1e-12 * std::hypot(ex, ey));
}

TEST(DeltaPlusDisplacement, ScalesWithBetaVmaxDt) {
  const double dx = 0.01;
  const Lattice a = displace(dx, 210, 0.2, -0.1, 1e-4);
  const Lattice b = displace(dx, 210, 0.2, -0.1, 3e-4);
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    EXPECT_NEAR(b.sx[k], 3.0 * a.sx[k], 1e-12 * std::abs(a.sx[k]) + 1e-22);
    EXPECT_NEAR(b.sy[k], 3.0 * a.sy[k], 1e-12 * std::abs(a.sy[k]) + 1e-22);
  }
}

}  // namespace
