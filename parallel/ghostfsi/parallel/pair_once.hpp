// A loop template for passes that evaluate each neighbour pair once and give its share to both
// particles, so that a pair's arithmetic is done once instead of once from each side.
//
// Particle i takes the forward half of its stencil (CellGrid::forward_ranges: j after i in its
// own cell, then the cells to the right and above), so a pass over the cells of row r writes
// only into rows r and r + 1. The rows are taken in colours, the even rows first, then the odd
// ones (and, in a periodic y with an odd number of rows, the last row on its own, since it
// writes into row 0): rows of one colour are two apart and write into disjoint rows, so the
// threads share a colour's rows without atomics or buffers, with a barrier between colours.
// Every particle then receives its shares in an order fixed by the rows alone: the same bits
// on any number of threads. A rank's halo points (MPI) are taken from the owned side only,
// over all nine cells: the other rank computes their own sums.
#pragma once

#include <omp.h>

#include <cstdint>

#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/inline.hpp"

namespace ghostfsi::parallel {

// Row k of colour `colour`: colours 0 and 1 are the even and odd rows, colour 2 the last row
// of a periodic y with an odd number of rows (taken out of colour 0). Returns the number of
// rows of the colour.
inline int rows_of_colour(const CellGrid& grid, int colour) {
  const int ny = grid.ny();
  const bool odd_wrap = grid.spec().periodic_y && ny % 2 == 1;
  if (colour == 2) return odd_wrap ? 1 : 0;
  const int n = (ny - colour + 1) / 2;
  return colour == 0 && odd_wrap ? n - 1 : n;
}
inline int row_of_colour(const CellGrid& grid, int colour, int k) {
  return colour == 2 ? grid.ny() - 1 : colour + 2 * k;
}

// The rows [k0, k1) of a colour that thread t of `threads` takes: contiguous, each row going
// to the thread whose equal share of the colour's particles holds the row's middle particle.
struct RowShare {
  int k0, k1;
};
inline RowShare thread_rows(const CellGrid& grid, int colour, int t, int threads) {
  const int nx = grid.nx();
  const int n = rows_of_colour(grid, colour);
  auto count = [&](int k) {
    const int r = row_of_colour(grid, colour, k);
    return static_cast<std::uint64_t>(grid.cell_begin((r + 1) * nx) - grid.cell_begin(r * nx));
  };
  std::uint64_t total = 0;
  for (int k = 0; k < n; ++k) total += count(k);
  const auto T = static_cast<std::uint64_t>(threads);
  // Row k goes to the thread whose share holds the row's middle particle.
  auto owner = [&](std::uint64_t mid2) {  // twice the middle's rank
    if (total == 0) return std::uint64_t{0};
    const std::uint64_t o = mid2 * T / (2 * total);
    return o < T ? o : T - 1;
  };
  RowShare share{n, n};
  std::uint64_t before = 0;  // particles in the rows before k
  for (int k = 0; k < n; ++k) {
    const std::uint64_t o = owner(2 * before + count(k));
    if (share.k0 == n && o >= static_cast<std::uint64_t>(t)) share.k0 = k;
    if (o >= static_cast<std::uint64_t>(t) + 1) {
      share.k1 = k;
      break;
    }
    before += count(k);
  }
  if (share.k1 < share.k0) share.k1 = share.k0;
  return share;
}

// begin(lo, hi): clear the accumulators of the sorted points [lo, hi).
// particle(i, forward, n_forward, halo, n_halo): i's pairs; forward[0] starts after i. It may
//   write i's accumulators and those of the j it is given.
// end(lo, hi): finish [lo, hi) once every share is in.
template <class Begin, class Particle, class End>
void for_each_particle_pairs_once(const CellGrid& grid, Begin&& begin, Particle&& particle,
                                  End&& end) {
  const int nx = grid.nx();
  const std::uint32_t total = grid.cell_begin(nx * grid.ny());
#pragma omp parallel if (static_cast <long>(total) > kMinParallelPairs)
  {
    const int threads = omp_get_num_threads();
    const int t = omp_get_thread_num();
    const auto T = static_cast<std::uint64_t>(threads);
    const auto lo = static_cast<std::uint32_t>(total * static_cast<std::uint64_t>(t) / T);
    const auto hi = static_cast<std::uint32_t>(total * static_cast<std::uint64_t>(t + 1) / T);
    begin(lo, hi);
#pragma omp barrier
    for (int colour = 0; colour < 3; ++colour) {
      const RowShare rows = thread_rows(grid, colour, t, threads);
      for (int k = rows.k0; k < rows.k1; ++k) {
        const int iy = row_of_colour(grid, colour, k);
        for (int ix = 0; ix < nx; ++ix) {
          const int c = iy * nx + ix;
          const std::uint32_t cb = grid.cell_begin(c);
          const std::uint32_t ce = grid.cell_end(c);
          if (cb == ce) continue;
          CellRange forward[kMaxForwardRanges];
          CellRange halo[kMaxRanges];
          const int nf = grid.forward_ranges(ix, iy, forward);
          const int nh = grid.halo_ranges(ix, iy, halo);
          for (std::uint32_t i = cb; i < ce; ++i) {
            forward[0].begin = i + 1;
            particle(i, forward, nf, halo, nh);
          }
        }
      }
#pragma omp barrier
    }
    end(lo, hi);
  }
}

}  // namespace ghostfsi::parallel
