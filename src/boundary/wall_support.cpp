#include "boundary/wall_support.hpp"

#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/parallel/inline.hpp"

namespace ghostfsi::boundary {

void mark_wall_supported(const parallel::CellGrid& grid, const WallSegments& walls, const double* x,
                         const double* y, std::size_t n, double R,
                         std::vector<std::uint8_t>& reaches) {
  reaches.assign(n, 0);
  const int nx = grid.nx();
  const int ncell = nx * grid.ny();
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static, 4) if (count > parallel::kMinParallelStream)
  for (int c = 0; c < ncell; ++c) {
    if (!walls.near_wall(c) || grid.cell_begin(c) == grid.cell_end(c)) continue;
    kernels::GhostSegment around[WallSegments::kMaxAround];
    const int m = walls.segments_around(grid, c % nx, c / nx, around, WallSegments::kMaxAround);
    for (std::uint32_t i = grid.cell_begin(c); i < grid.cell_end(c) && i < n; ++i) {
      // More segments than the list holds: the ghost pass will stop on it; count it as near.
      bool near = m < 0;
      for (int k = 0; k < m && !near; ++k) near = kernels::is_candidate(around[k], {x[i], y[i]}, R);
      reaches[i] = near ? 1 : 0;
    }
  }
}

}  // namespace ghostfsi::boundary
