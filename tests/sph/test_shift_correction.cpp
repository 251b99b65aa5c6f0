// The velocity correction of the displacement (12), src/sph/shift_correction.hpp: with the
// renormalised gradient, (grad v) dr is exact for a linear velocity field on a disordered
// cloud, also where the cloud ends and the support is cut (a wall or a free surface).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "ghostfsi/parallel/cell_grid.hpp"
#include "sph/shift_correction.hpp"

namespace {

using ghostfsi::KernelKind;
using ghostfsi::parallel::CellGrid;
using ghostfsi::parallel::GridSpec;

TEST(ShiftVelocityCorrection, ExactForALinearFieldInTheBulkAndAtTheCloudsEdge) {
  const double dx = 0.01, h = 1.3 * dx;
  const int nx = 30, ny = 30;
  std::vector<double> x, y;
  std::uint32_t state = 7u;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state) / 4294967296.0 - 0.5;
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      x.push_back((i + 0.5 + 0.3 * next()) * dx);
      y.push_back((j + 0.5 + 0.3 * next()) * dx);
    }
  }
  GridSpec g;
  g.x_min = g.y_min = -dx;
  g.x_max = g.y_max = (nx + 1) * dx;
  g.min_cell = 2.0 * h;
  CellGrid grid(g);
  ASSERT_TRUE(grid.bin(x.data(), y.data(), x.size()));
  const std::size_t n = x.size();
  std::vector<double> xs(n), ys(n), vx(n), vy(n), m(n, 1000.0 * dx * dx), rho(n, 1000.0);
  std::vector<double> inv_rho(n, 1e-3), vol(n, dx * dx), p(n, 0.0), sx(n), sy(n);
  // grad v = [[a, b], [c, d]]
  const double a = 0.7, b = -2.0, c = 1.3, d = -0.7;
  for (std::size_t k = 0; k < n; ++k) {
    const auto o = grid.order()[k];
    xs[k] = x[o];
    ys[k] = y[o];
    vx[k] = 0.2 + a * xs[k] + b * ys[k];
    vy[k] = -0.1 + c * xs[k] + d * ys[k];
    sx[k] = 1e-5 * next();  // displacements of the size (12) makes
    sy[k] = 1e-5 * next();
  }
  const ghostfsi::sph::PairInputs in{xs.data(),  ys.data(),      vx.data(),  vy.data(), m.data(),
                                     rho.data(), inv_rho.data(), vol.data(), p.data()};
  std::vector<double> dvx(n), dvy(n);
  ghostfsi::sph::compute_shift_velocity_correction(KernelKind::cubic_spline, h, grid, in, sx.data(),
                                                   sy.data(), {dvx.data(), dvy.data()});
  int edge = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double ex = a * sx[k] + b * sy[k], ey = c * sx[k] + d * sy[k];
    const double scale = 1e-12 * (std::abs(sx[k]) + std::abs(sy[k]));
    EXPECT_NEAR(dvx[k], ex, scale) << "particle at (" << xs[k] << ", " << ys[k] << ")";
    EXPECT_NEAR(dvy[k], ey, scale);
    edge += xs[k] < dx || ys[k] < dx;
  }
  EXPECT_GT(edge, 0);
}

}  // namespace
