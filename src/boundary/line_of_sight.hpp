// Fluid-fluid pairs must not interact through a wall: a plate thinner than 2h would otherwise
// let pressure and momentum leak across it. A pair is cut when the line between the particles
// properly crosses a segment; the ghosts of that segment fill the support on each side.
#pragma once

#include "boundary/wall_segments.hpp"
#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/parallel/inline.hpp"

namespace ghostfsi::boundary {

// Proper crossing of p-q with a-b; touching or collinear does not cut. The decision uses
// orientations against a-b first, which are the same numbers seen from either particle.
// ThroughEnds: p-q passing exactly through a or b (p and q strictly on either side of the
// line) counts as crossing too, as the mirror pass needs for reflections of a lattice row.
template <bool ThroughEnds = false>
GHOSTFSI_FORCE_INLINE bool crosses(kernels::Vec2 p, kernels::Vec2 q,
                                   const kernels::GhostSegment& s) {
  const kernels::Vec2 ab = s.b - s.a;
  const double d1 = kernels::cross(ab, p - s.a);
  const double d2 = kernels::cross(ab, q - s.a);
  if (!((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))) return false;
  const kernels::Vec2 pq = q - p;
  const double d3 = kernels::cross(pq, s.a - p);
  const double d4 = kernels::cross(pq, s.b - p);
  if constexpr (ThroughEnds) return (d3 >= 0.0 && d4 <= 0.0) || (d3 <= 0.0 && d4 >= 0.0);
  return (d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0);
}

// The walls near particle i, gathered once per particle, then asked once per pair. Only the
// segments that WallSegments::mark_two_sided() found points on both sides of can cut a pair;
// make() marks them for the points about to be passed over.
struct WallSight {
  static constexpr bool active = true;
  static constexpr int kCapacity = WallSegments::kMaxAround;
  const WallSegments* walls;
  const parallel::CellGrid* grid;
  double reach;  // the support radius: no pair is longer

  // slack: how far the points may have moved since the grid binned them (mark_two_sided).
  static WallSight make(const WallSegments* walls, const parallel::CellGrid* grid, const double* x,
                        const double* y, double reach, double slack = 0.0) {
    walls->mark_two_sided(*grid, x, y, reach, slack);
    return {walls, grid, reach};
  }

  struct Near {
    kernels::GhostSegment segs[kCapacity];
    int n = 0;
  };
  // False if more segments lie around the particle than Near holds.
  bool gather(double x, double y, Near& near) const {
    near.n = 0;
    const int ix = grid->cell_x(x), iy = grid->cell_y(y);
    const int cell = iy * grid->nx() + ix;
    if (!walls->near_wall(cell) || !walls->near_two_sided(cell)) return true;
    const int m = walls->segments_around(*grid, ix, iy, near.segs, kCapacity);
    if (m < 0) return false;
    // A pair i-j with |x_j - x_i| < reach can only cross a segment that comes within reach of
    // x_i; the 3 x 3 cells hold about three times as many, each tested for every pair.
    const kernels::Vec2 xi{x, y};
    const double r2 = reach * reach;
    for (int k = 0; k < m; ++k) {
      if (!walls->two_sided(near.segs[k].id)) continue;
      const double d = kernels::distance_to_segment(near.segs[k], xi);
      if (d * d < r2) near.segs[near.n++] = near.segs[k];
    }
    return true;
  }
  // The two points are put in one order first, so that i and j, asking about the same two
  // points, compute the same numbers. A lattice row can put a particle on a wall's line and the
  // line to a neighbour through a node (the open channel at dx = 0.02); there the sign of an
  // orientation is round-off, and a pair cut from one side only broke the balance of momentum
  // (a residual of 0.05 there) wherever a pair is evaluated from both sides (across ranks).
  GHOSTFSI_FORCE_INLINE static bool blocked(const Near& near, kernels::Vec2 xi, kernels::Vec2 xj) {
    const bool i_first = xi.x < xj.x || (xi.x == xj.x && xi.y < xj.y);
    const kernels::Vec2 p = i_first ? xi : xj, q = i_first ? xj : xi;
    for (int k = 0; k < near.n; ++k) {
      if (crosses(p, q, near.segs[k])) return true;
    }
    return false;
  }
};

}  // namespace ghostfsi::boundary
