// The fluid split among ranks in slabs along x (one per rank, cut by particle count), with
// halo copies of the particles within one support radius of a slab's edges (periodically
// wrapped when the domain is periodic in x) and particles migrating to the rank whose slab
// they drifted into. Inactive (every call a no-op) on one rank, so a single-rank run is the
// serial code path bit for bit.
//
// Life of the halo inside a step (see Simulation::step):
//   migrate -> attach_halo -> [bin + permute, after_permute] -> evaluation -> refresh_halo(rho)
//   before the density filter -> detach_halo.
// Between steps the state holds this rank's particles only (n_owned == size()), in cell order.
// The halo particles are appended after the owned ones, and binning keeps them there, sorted
// by cell among themselves: [0, n_owned) stays the owned set, in the order of the last step
// but for the few that changed cell, the passes' own-particle loops (CellGrid::cell_end) stop
// before the halo, and detaching it is a truncation. Halo particles are neighbours, never
// integrated or counted, and their segment forces are not added twice.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ghostfsi/parallel/communicator.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi {

class FluidDecomposition {
 public:
  FluidDecomposition() = default;  // inactive
  // Slabs of [x_min, x_max]; `support` is the kernel's support radius (the halo width).
  FluidDecomposition(const parallel::Communicator& comm, double x_min, double x_max,
                     bool periodic_x, double support);

  [[nodiscard]] bool active() const { return comm_ != nullptr && comm_->size() > 1; }
  [[nodiscard]] const std::vector<double>& cuts() const { return cuts_; }  // size + 1 edges

  // Cuts the slabs so each holds the same number of the (full, identical on every rank)
  // state's particles, then keeps this rank's. Throws CaseError-style std::invalid_argument
  // when a slab would be narrower than the halo width.
  void initialise(sph::FluidState& s);
  // Keeps this rank's particles of a full state cut by the given slab edges (a restart on the
  // rank count that wrote the checkpoint: its cuts come with it).
  void restore(sph::FluidState& s, const std::vector<double>& cuts);
  // On rank 0: every rank's particles, rank by rank, each in its own order (for output and
  // checkpoints); elsewhere `all` is left empty. Collective.
  void gather(const sph::FluidState& s, sph::FluidState& all) const;
  // [a, b] must stay in one slab whatever rebalance() does (an open boundary's buffer).
  void keep_in_one_slab(double a, double b) { together_.push_back({a, b}); }
  // When the dearest rank costs more than (1 + imbalance) times the mean, new cuts of equal
  // cost for the next migrate(), which then moves particles to their new ranks; kept only if
  // no slab gets narrower than the halo width and no keep_in_one_slab interval is cut. The
  // cost is the sum of `weight` (one per owned particle), or the particle count when it is
  // empty. Collective; returns whether the cuts changed.
  bool rebalance(const sph::FluidState& s, double imbalance,
                 const std::vector<double>& weight = {});
  [[nodiscard]] long rebalances() const { return rebalances_; }
  // Sends every particle outside this rank's slab to the rank whose slab holds it.
  void migrate(sph::FluidState& s);
  // Appends the other ranks' particles within one support radius of this slab; afterwards
  // s.n_owned counts this rank's particles and the rest are halo.
  void attach_halo(sph::FluidState& s);
  // The state was reordered, new[k] = old[order[k]] (owned and halo each within their own
  // block): follow the halo and the send lists.
  void after_permute(const std::vector<std::uint32_t>& order);
  // The halo copies of `field` (a per-particle array of s) get their owners' current values.
  void refresh_halo(std::vector<double>& field);
  // Removes the halo particles, [n_owned, size()), keeping the owned ones in their order.
  void detach_halo(sph::FluidState& s);
  [[nodiscard]] std::size_t halo_size() const { return halo_pos_.size(); }
  // Whether [a, b] lies in one slab (always, when inactive).
  [[nodiscard]] bool same_slab(double a, double b) const {
    return !active() || owner(a) == owner(b);
  }

 private:
  [[nodiscard]] int owner(double x) const;
  // Cuts of sorted x into equal counts, or equal sums of w (sorted with x) when w is not
  // empty; false if a slab would be narrower than the support or an interval of together_
  // would be cut.
  bool cuts_by_weight(const std::vector<double>& xs, const std::vector<double>& w,
                      std::vector<double>& cuts) const;
  void keep_own(sph::FluidState& s);
  void send_record(const sph::FluidState& s, std::size_t i, std::vector<double>& buf) const;
  void append_records(sph::FluidState& s, const std::vector<double>& recv) const;

  const parallel::Communicator* comm_ = nullptr;
  double x_min_ = 0.0, x_max_ = 0.0, support_ = 0.0;
  bool periodic_ = false;
  std::vector<double> cuts_;
  int fields_ = 0;
  std::vector<std::array<double, 2>> together_;
  long rebalances_ = 0;  // doubles per packed particle (one per array of FluidState)
  // Halo bookkeeping, valid from attach_halo to detach_halo (positions in the current order).
  std::vector<std::vector<std::uint32_t>> send_idx_;  // owned particles sent to each rank
  std::vector<std::uint32_t> halo_pos_;               // where each received copy sits
  std::vector<std::uint32_t> inverse_;
  // Reused buffers: no allocation in a step once they have grown.
  std::vector<std::vector<double>> send_;
  mutable std::vector<double> recv_;  // also gather()'s, a const operation on the slabs
  mutable std::vector<int> recv_counts_;
  std::vector<std::uint8_t> flag_;
  std::vector<double> counts_;  // rebalance(): cost per rank
};

}  // namespace ghostfsi
