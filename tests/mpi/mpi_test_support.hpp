// What the MPI tests share: the two communicators and the serial yardstick of reversed order.
#pragma once

#include <cstdint>
#include <vector>

#include "ghostfsi/parallel/communicator.hpp"
#include "integrator/simulation.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi::testing {

inline const parallel::Communicator& world() {
  return parallel::Communicator::world();
}
inline const parallel::Communicator& single() {
  return parallel::Communicator::single();
}

// Reverses the order of the particles before the first step: the same physics summed in
// another order, which is all the decomposition changes, so the serial solver against itself
// this way is the yardstick of what the ranks may change.
inline void reverse_particle_order(Simulation& sim) {
  std::vector<std::uint32_t> rev(sim.fluid().size());
  for (std::size_t k = 0; k < rev.size(); ++k)
    rev[k] = static_cast<std::uint32_t>(rev.size() - 1 - k);
  sph::PermuteScratch scratch;
  sim.fluid().permute(rev, scratch);
}

}  // namespace ghostfsi::testing
