// Which fluid particles have a wall in their support: the ones the ghost pass gives ghosts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundary/wall_segments.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"

namespace ghostfsi::boundary {

// reaches[i] = 1 where particle i's support circle of radius R is cut by a segment that faces
// it, (19) as the ghost pass tests it; else 0. Particles 0 .. n-1 in the grid's sorted order.
void mark_wall_supported(const parallel::CellGrid& grid, const WallSegments& walls, const double* x,
                         const double* y, std::size_t n, double R,
                         std::vector<std::uint8_t>& reaches);

}  // namespace ghostfsi::boundary
