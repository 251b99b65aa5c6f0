// Partition of FEM elements among ranks: METIS k-way on the element dual graph (elements are
// vertices, an edge where two quads share a side), so that each rank's elements form compact
// patches and few nodes are shared. Without MPI there is one part and METIS is not linked.
#pragma once

#include <array>
#include <vector>

namespace ghostfsi::parallel {

// The part (0 .. parts-1) of each quad; quads hold node ids in 0 .. num_nodes-1.
// The same on every rank (computed on rank 0 and broadcast).
[[nodiscard]] std::vector<int> partition_elements(const std::vector<std::array<int, 4>>& quads,
                                                  int num_nodes, int parts);

#ifndef GHOSTFSI_HAVE_MPI
inline std::vector<int> partition_elements(const std::vector<std::array<int, 4>>& quads, int, int) {
  return std::vector<int>(quads.size(), 0);
}
#endif

}  // namespace ghostfsi::parallel
