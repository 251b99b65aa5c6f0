// METIS partition of the FEM elements (compiled only with -DGHOSTFSI_MPI=ON).
#include "ghostfsi/parallel/element_partition.hpp"

#include <metis.h>

#include <stdexcept>
#include <string>

#include "ghostfsi/parallel/communicator.hpp"

namespace ghostfsi::parallel {

std::vector<int> partition_elements(const std::vector<std::array<int, 4>>& quads, int num_nodes,
                                    int parts) {
  const std::size_t ne = quads.size();
  std::vector<int> part(ne, 0);
  // METIS rejects one part and cannot give more parts than vertices: then the first elements
  // go one to a rank and the others get none.
  if (parts <= 1 || ne == 0) return part;
  if (static_cast<std::size_t>(parts) >= ne) {
    for (std::size_t e = 0; e < ne; ++e) part[e] = static_cast<int>(e);
    return part;
  }
  const auto& comm = Communicator::world();
  std::vector<double> shared(ne, 0.0);
  if (comm.is_root()) {
    idx_t n_el = static_cast<idx_t>(ne), n_nodes = num_nodes, ncommon = 2;
    std::vector<idx_t> eptr(ne + 1), eind(4 * ne);
    for (std::size_t e = 0; e < ne; ++e) {
      eptr[e] = static_cast<idx_t>(4 * e);
      for (int k = 0; k < 4; ++k) eind[4 * e + k] = quads[e][k];
    }
    eptr[ne] = static_cast<idx_t>(4 * ne);
    idx_t *xadj = nullptr, *adjncy = nullptr, numflag = 0;
    int rc = METIS_MeshToDual(&n_el, &n_nodes, eptr.data(), eind.data(), &ncommon, &numflag, &xadj,
                              &adjncy);
    if (rc != METIS_OK) throw std::runtime_error("METIS_MeshToDual failed: " + std::to_string(rc));
    idx_t ncon = 1, nparts = parts, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;  // reproducible partitions
    std::vector<idx_t> p(ne, 0);
    rc = METIS_PartGraphKway(&n_el, &ncon, xadj, adjncy, nullptr, nullptr, nullptr, &nparts,
                             nullptr, nullptr, options, &objval, p.data());
    METIS_Free(xadj);
    METIS_Free(adjncy);
    if (rc != METIS_OK)
      throw std::runtime_error("METIS_PartGraphKway failed: " + std::to_string(rc));
    for (std::size_t e = 0; e < ne; ++e) shared[e] = static_cast<double>(p[e]);
  }
  comm.broadcast(shared.data(), ne);
  for (std::size_t e = 0; e < ne; ++e) part[e] = static_cast<int>(shared[e]);
  return part;
}

}  // namespace ghostfsi::parallel
