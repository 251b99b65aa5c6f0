// Fluid particles found inside a body: behind the wetted surface, where no fluid can be.
#pragma once

#include <cstdint>

#include "boundary/wall_segments.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"

namespace ghostfsi::boundary {

// Counts the particles whose nearest wetted segment within the cells around them faces away
// from them (n . (x - foot) < 0). At a vertex shared by two segments the one the particle
// lies farther off the line of decides, which is the side of the corner's pseudo-normal.
// Particles with no segment around are not inside a body.
[[nodiscard]] std::int64_t count_penetrations(const parallel::CellGrid& grid,
                                              const WallSegments& walls, const double* x,
                                              const double* y, std::size_t n);

}  // namespace ghostfsi::boundary
