// The cell-grid neighbour search against brute force on random points, periodic and not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"

namespace {

using ghostfsi::parallel::CellGrid;
using ghostfsi::parallel::CellRange;
using ghostfsi::parallel::GridSpec;

// Pairs (i, j) of input indices with 0 < |x_i - x_j| < rc, by the minimum-image convention.
std::vector<std::pair<int, int>> brute_force(const std::vector<double>& x,
                                             const std::vector<double>& y, double rc,
                                             const GridSpec& g) {
  const double lx = g.x_max - g.x_min, ly = g.y_max - g.y_min;
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      double dx = x[i] - x[j], dy = y[i] - y[j];
      if (g.periodic_x) dx -= lx * std::round(dx / lx);
      if (g.periodic_y) dy -= ly * std::round(dy / ly);
      const double r2 = dx * dx + dy * dy;
      if (r2 > 0.0 && r2 < rc * rc) out.emplace_back(int(i), int(j));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> with_grid(const std::vector<double>& x,
                                           const std::vector<double>& y, double rc,
                                           const GridSpec& g) {
  CellGrid grid(g);
  EXPECT_TRUE(grid.bin(x.data(), y.data(), x.size()));
  const auto& order = grid.order();
  std::vector<double> xs(x.size()), ys(y.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    xs[k] = x[order[k]];
    ys[k] = y[order[k]];
  }
  std::vector<std::vector<std::pair<int, int>>> per(x.size());
  ghostfsi::parallel::for_each_particle_by_cell(
      grid, [&](std::uint32_t i, const CellRange* r, int nr) {
        ghostfsi::parallel::for_each_neighbour(r, nr, xs.data(), ys.data(), xs[i], ys[i], rc * rc,
                                               [&](std::uint32_t j, double, double, double) {
                                                 per[i].emplace_back(int(order[i]), int(order[j]));
                                               });
      });
  std::vector<std::pair<int, int>> out;
  for (const auto& v : per) out.insert(out.end(), v.begin(), v.end());
  std::sort(out.begin(), out.end());
  return out;
}

void compare_on_random_points(bool px, bool py) {
  std::mt19937 rng(42);
  GridSpec g;
  g.x_min = -0.3;
  g.x_max = 0.7;
  g.y_min = 0.1;
  g.y_max = 0.65;
  g.min_cell = 0.08;
  g.periodic_x = px;
  g.periodic_y = py;
  std::uniform_real_distribution<double> ux(g.x_min, g.x_max), uy(g.y_min, g.y_max);
  std::vector<double> x(1500), y(1500);
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = ux(rng);
    y[k] = uy(rng);
  }
  // Points on the box edges and corners exercise the wrap and the last cell.
  x[0] = g.x_min;
  y[0] = g.y_min;
  x[1] = std::nextafter(g.x_max, g.x_min);
  y[1] = std::nextafter(g.y_max, g.y_min);
  const auto a = brute_force(x, y, g.min_cell, g);
  const auto b = with_grid(x, y, g.min_cell, g);
  ASSERT_GT(a.size(), 10000U);
  EXPECT_EQ(a, b);
}

TEST(CellGrid, MatchesBruteForceOpenBox) {
  compare_on_random_points(false, false);
}
TEST(CellGrid, MatchesBruteForcePeriodicX) {
  compare_on_random_points(true, false);
}
TEST(CellGrid, MatchesBruteForcePeriodicY) {
  compare_on_random_points(false, true);
}
TEST(CellGrid, MatchesBruteForceDoublyPeriodic) {
  compare_on_random_points(true, true);
}

TEST(CellGrid, SortIsStableInsideACell) {
  GridSpec g;
  g.min_cell = 0.5;
  CellGrid grid(g);
  const std::vector<double> x{0.1, 0.9, 0.2, 0.8, 0.3}, y{0.1, 0.1, 0.2, 0.2, 0.3};
  ASSERT_TRUE(grid.bin(x.data(), y.data(), x.size()));
  EXPECT_EQ(grid.order(), (std::vector<std::uint32_t>{0, 2, 4, 1, 3}));
}

TEST(CellGrid, ReportsAPointOutsideAnOpenBox) {
  GridSpec g;
  g.min_cell = 0.25;
  CellGrid grid(g);
  const std::vector<double> x{0.5, 1.2}, y{0.5, 0.5};
  EXPECT_FALSE(grid.bin(x.data(), y.data(), x.size()));
  EXPECT_EQ(grid.first_outside(), 1U);
}

TEST(CellGrid, RejectsAPeriodicBoxShorterThanThreeCells) {
  GridSpec g;
  g.min_cell = 0.4;
  g.periodic_x = true;
  EXPECT_THROW(CellGrid{g}, std::invalid_argument);
}

}  // namespace

namespace {

// A rank's halo (points from n_owned on) is binned after the owned points of each cell:
// cell_end() stops before it, cell_end_all() and the neighbour ranges include it.
TEST(CellGrid, HaloPointsComeAfterTheOwnedOnesOfTheirCell) {
  GridSpec g;
  g.min_cell = 0.25;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(200), y(200);
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = u(rng);
    y[k] = u(rng);
  }
  const std::size_t n_owned = 150;
  CellGrid grid(g);
  ASSERT_TRUE(grid.bin(x.data(), y.data(), x.size(), n_owned));
  std::size_t owned = 0, all = 0;
  for (int c = 0; c < grid.nx() * grid.ny(); ++c) {
    for (auto k = grid.cell_begin(c); k < grid.cell_end(c); ++k) {
      EXPECT_LT(grid.order()[k], n_owned);
      ++owned;
    }
    for (auto k = grid.cell_end(c); k < grid.cell_end_all(c); ++k) {
      EXPECT_GE(grid.order()[k], n_owned);
    }
    all += grid.cell_end_all(c) - grid.cell_begin(c);
  }
  EXPECT_EQ(owned, n_owned);
  EXPECT_EQ(all, x.size());
  // Without a halo both ends are the same, and the order is that of bin() without n_owned.
  CellGrid plain(g);
  ASSERT_TRUE(plain.bin(x.data(), y.data(), x.size()));
  for (int c = 0; c < plain.nx() * plain.ny(); ++c)
    EXPECT_EQ(plain.cell_end(c), plain.cell_end_all(c));
}

}  // namespace
