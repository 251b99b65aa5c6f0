// Loop templates over the cell grid: a thread-parallel pass over particles in cell order,
// and the inner loop over the neighbours of one point. Physics supplies the bodies.
#pragma once

#include <omp.h>

#include <cstdint>

#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/inline.hpp"

namespace ghostfsi::parallel {

// Calls pair(j, dx, dy, r2) for every binned point j with 0 < r2 < rc2, where (dx, dy) is
// x_i - x_j with the periodic image taken into account, in the binned order.
// Two phases: a branch-free scan writes every candidate into a small buffer and advances only
// past the accepted ones, then the physics runs over the accepted ones. About two thirds of the
// candidates of a 3 x 3 stencil are rejected, in no predictable pattern; tested inline, each
// rejection was a mispredicted branch.
template <class Pair>
GHOSTFSI_FORCE_INLINE void for_each_neighbour(const CellRange* ranges, int n_ranges,
                                              const double* x, const double* y, double xi,
                                              double yi, double rc2, Pair&& pair) {
  constexpr int kChunk = 64;
  std::uint32_t idx[kChunk + 1];
  double bdx[kChunk + 1], bdy[kChunk + 1], br2[kChunk + 1];
  int n = 0;
  // The analyzer does not see that n only grows past an entry just written, so it takes
  // idx[k] for uninitialised; zeroing the buffers would cost a memset per particle.
  auto flush = [&]() GHOSTFSI_INLINE_LAMBDA {
    // NOLINTNEXTLINE(clang-analyzer-core.CallAndMessage)
    for (int k = 0; k < n; ++k) pair(idx[k], bdx[k], bdy[k], br2[k]);
    n = 0;
  };
  for (int q = 0; q < n_ranges; ++q) {
    const CellRange& R = ranges[q];
    const double ox = xi - R.shift_x;
    const double oy = yi - R.shift_y;
    for (std::uint32_t j = R.begin; j < R.end; ++j) {
      const double dx = ox - x[j];
      const double dy = oy - y[j];
      const double r2 = dx * dx + dy * dy;
      idx[n] = j;
      bdx[n] = dx;
      bdy[n] = dy;
      br2[n] = r2;
      n += static_cast<int>((r2 < rc2) & (r2 > 0.0));
      if (n == kChunk) flush();
    }
  }
  flush();
}

// The first cell whose points start at or after sorted index k (ncell when none does).
inline int first_cell_at(const CellGrid& grid, int ncell, std::uint32_t k) {
  int lo = 0, hi = ncell;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (grid.cell_begin(mid) < k) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

// Calls particle(i, ranges, n_ranges) for every sorted particle. Each thread takes one block of
// whole cells holding an equal share of the particles: a particle then stays on the same core
// in every pass and in the integration loops (static over the sorted index), where handing out
// cells dynamically moved it between cores and their caches (benchmarks/README.md).
// Each call may write only particle i's outputs: that is what makes the pass race-free.
template <class Particle>
inline void for_each_particle_by_cell(const CellGrid& grid, Particle&& particle) {
  const int nx = grid.nx();
  const int ncell = grid.nx() * grid.ny();
  const std::uint32_t total = grid.cell_begin(ncell);
#pragma omp parallel if (static_cast <long>(total) > kMinParallelPairs)
  {
    const auto threads = static_cast<std::uint64_t>(omp_get_num_threads());
    const auto t = static_cast<std::uint64_t>(omp_get_thread_num());
    const int c0 =
        t == 0 ? 0 : first_cell_at(grid, ncell, static_cast<std::uint32_t>(total * t / threads));
    const int c1 =
        t + 1 == threads
            ? ncell
            : first_cell_at(grid, ncell, static_cast<std::uint32_t>(total * (t + 1) / threads));
    for (int c = c0; c < c1; ++c) {
      const std::uint32_t cb = grid.cell_begin(c);
      const std::uint32_t ce = grid.cell_end(c);
      if (cb == ce) continue;
      CellRange ranges[kMaxRanges];
      const int nr = grid.neighbour_ranges(c % nx, c / nx, ranges);
      for (std::uint32_t i = cb; i < ce; ++i) particle(i, ranges, nr);
    }
  }
}

// The neighbour ranges of an arbitrary point inside the grid (probes, diagnostics).
// Returns 0 where the point lies outside a non-periodic grid.
inline int ranges_of_point(const CellGrid& grid, double x, double y, CellRange* ranges) {
  const int ix = grid.cell_x(x);
  const int iy = grid.cell_y(y);
  if (ix < 0 || ix >= grid.nx() || iy < 0 || iy >= grid.ny()) return 0;
  return grid.neighbour_ranges(ix, iy, ranges);
}

}  // namespace ghostfsi::parallel
