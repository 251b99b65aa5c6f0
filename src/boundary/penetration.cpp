#include "boundary/penetration.hpp"

#include <algorithm>
#include <cmath>

#include "ghostfsi/parallel/inline.hpp"

namespace ghostfsi::boundary {

std::int64_t count_penetrations(const parallel::CellGrid& grid, const WallSegments& walls,
                                const double* x, const double* y, std::size_t n) {
  std::int64_t inside = 0;
#pragma omp parallel for schedule(static) reduction(+ : inside) if (static_cast<long>(n) > parallel::kMinParallelStream)
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = grid.cell_x(x[i]), iy = grid.cell_y(y[i]);
    if (!walls.near_wall(iy * grid.nx() + ix)) continue;
    kernels::GhostSegment around[WallSegments::kMaxAround];
    const int m = walls.segments_around(grid, ix, iy, around, WallSegments::kMaxAround);
    double best_d2 = INFINITY, best_off = 0.0;
    for (int k = 0; k < m; ++k) {
      const auto& s = around[k];
      const double tx = s.b.x - s.a.x, ty = s.b.y - s.a.y;
      const double rx = x[i] - s.a.x, ry = y[i] - s.a.y;
      const double len2 = tx * tx + ty * ty;
      const double u = std::clamp((rx * tx + ry * ty) / len2, 0.0, 1.0);
      const double fx = rx - u * tx, fy = ry - u * ty;  // from the foot point
      const double d2 = fx * fx + fy * fy;
      const kernels::Vec2 nrm = kernels::fluid_normal(s);
      const double off = rx * nrm.x + ry * nrm.y;  // signed distance from the line
      const bool nearer = d2 < best_d2 * (1.0 - 1e-12);
      const bool tie = !nearer && d2 <= best_d2 * (1.0 + 1e-12);
      if (nearer || (tie && std::fabs(off) > std::fabs(best_off))) {
        best_d2 = std::min(best_d2, d2);
        best_off = off;
      }
    }
    inside += (m > 0 && best_off < 0.0) ? 1 : 0;
  }
  return inside;
}

}  // namespace ghostfsi::boundary
