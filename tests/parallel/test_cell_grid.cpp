// The cell-grid neighbour search against brute force on random points, periodic and not.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "ghostfsi/parallel/pair_once.hpp"

namespace {

using ghostfsi::parallel::CellGrid;
using ghostfsi::parallel::CellRange;
using ghostfsi::parallel::GridSpec;
using ghostfsi::parallel::kMaxRanges;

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

// v in the grid's sorted order.
std::vector<double> sorted(const std::vector<double>& v, const std::vector<std::uint32_t>& order) {
  std::vector<double> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[order[k]];
  return out;
}

std::vector<std::pair<int, int>> with_grid(const std::vector<double>& x,
                                           const std::vector<double>& y, double rc,
                                           const GridSpec& g) {
  CellGrid grid(g);
  EXPECT_TRUE(grid.bin(x.data(), y.data(), x.size()));
  const auto& order = grid.order();
  const std::vector<double> xs = sorted(x, order), ys = sorted(y, order);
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

// The same pairs from the pass that takes each pair once (forward half stencil, rows in
// colours), both orientations recorded: i's from its own loop, j's written by the thread that
// holds i, which the colours make the only one writing j at that time.
std::vector<std::pair<int, int>> with_pairs_once(const std::vector<double>& x,
                                                 const std::vector<double>& y, double rc,
                                                 const GridSpec& g, int threads) {
  CellGrid grid(g);
  EXPECT_TRUE(grid.bin(x.data(), y.data(), x.size()));
  const auto& order = grid.order();
  const std::vector<double> xs = sorted(x, order), ys = sorted(y, order);
  std::vector<std::vector<std::pair<int, int>>> per(x.size());
  std::vector<int> used(threads, 0);
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  ghostfsi::parallel::for_each_particle_pairs_once(
      grid, [](std::uint32_t, std::uint32_t) {},
      [&](std::uint32_t i, const CellRange* f, int nf, const CellRange*, int) {
        used[omp_get_thread_num()] = 1;
        ghostfsi::parallel::for_each_neighbour(f, nf, xs.data(), ys.data(), xs[i], ys[i], rc * rc,
                                               [&](std::uint32_t j, double, double, double) {
                                                 per[i].emplace_back(int(order[i]), int(order[j]));
                                                 per[j].emplace_back(int(order[j]), int(order[i]));
                                               });
      },
      [](std::uint32_t, std::uint32_t) {});
  omp_set_num_threads(before);
  for (int t = 0; t < threads; ++t) EXPECT_EQ(used[t], 1) << "thread " << t << " took no row";
  std::vector<std::pair<int, int>> out;
  for (const auto& v : per) out.insert(out.end(), v.begin(), v.end());
  std::sort(out.begin(), out.end());
  return out;
}

void compare_on_random_points(bool px, bool py, double y_max = 0.65) {
  std::mt19937 rng(42);
  GridSpec g;
  g.x_min = -0.3;
  g.x_max = 0.7;
  g.y_min = 0.1;
  g.y_max = y_max;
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
  for (int threads : {1, 2, 3}) EXPECT_EQ(a, with_pairs_once(x, y, g.min_cell, g, threads));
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
// Seven rows: the last row of a periodic y writes into row 0 and takes a colour of its own.
TEST(CellGrid, MatchesBruteForcePeriodicYWithAnOddNumberOfRows) {
  compare_on_random_points(false, true, 0.73);
  compare_on_random_points(true, true, 0.73);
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

// A rank's halo (points from n_owned on) is binned after all the owned points, by cell among
// itself: the owned points keep [0, n_owned) and the order bin() without a halo gives them,
// and the neighbour ranges hold each neighbour exactly once, owned or halo.
TEST(CellGrid, HaloPointsComeAfterAllTheOwnedOnes) {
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
  CellGrid owned_only(g);
  ASSERT_TRUE(owned_only.bin(x.data(), y.data(), n_owned));
  const int ncell = grid.nx() * grid.ny();
  EXPECT_EQ(grid.cell_begin(ncell), n_owned);
  EXPECT_EQ(grid.halo_begin(0), n_owned);
  EXPECT_EQ(grid.halo_end(ncell - 1), x.size());
  for (std::size_t k = 0; k < n_owned; ++k) EXPECT_EQ(grid.order()[k], owned_only.order()[k]);
  for (int c = 0; c < ncell; ++c) {
    EXPECT_EQ(grid.cell_begin(c), owned_only.cell_begin(c));
    for (auto k = grid.halo_begin(c); k < grid.halo_end(c); ++k) {
      const auto i = grid.order()[k];
      EXPECT_GE(i, n_owned);
      EXPECT_EQ(grid.cell_y(y[i]) * grid.nx() + grid.cell_x(x[i]), c);
    }
  }
  // Every cell's ranges cover its 3 x 3 block's points, owned and halo, each once.
  for (int c = 0; c < ncell; ++c) {
    const int ix = c % grid.nx(), iy = c / grid.nx();
    CellRange ranges[kMaxRanges];
    const int nr = grid.neighbour_ranges(ix, iy, ranges);
    std::vector<int> seen(x.size(), 0);
    for (int r = 0; r < nr; ++r) {
      for (auto k = ranges[r].begin; k < ranges[r].end; ++k) ++seen[grid.order()[k]];
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool near =
          std::abs(grid.cell_x(x[i]) - ix) <= 1 && std::abs(grid.cell_y(y[i]) - iy) <= 1;
      EXPECT_EQ(seen[i], near ? 1 : 0) << "point " << i << " around cell " << c;
    }
  }
  // Dropping the halo leaves the grid of the owned points alone.
  grid.drop_halo();
  for (int c = 0; c < ncell; ++c) {
    EXPECT_EQ(grid.halo_begin(c), grid.halo_end(c));
    CellRange a[kMaxRanges], b[kMaxRanges];
    const int na = grid.neighbour_ranges(c % grid.nx(), c / grid.nx(), a);
    ASSERT_EQ(na, owned_only.neighbour_ranges(c % grid.nx(), c / grid.nx(), b));
    for (int r = 0; r < na; ++r) {
      EXPECT_EQ(a[r].begin, b[r].begin);
      EXPECT_EQ(a[r].end, b[r].end);
    }
  }
}

}  // namespace
