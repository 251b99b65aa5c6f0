#include "integrator/fluid_decomposition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace ghostfsi {

namespace {
// A particle travels as one double per array of FluidState, the integers bit-copied.
template <class T>
double pack(const T& v) {
  static_assert(sizeof(T) <= sizeof(double));
  double d = 0.0;
  std::memcpy(&d, &v, sizeof(T));
  return d;
}
template <class T>
T unpack(double d) {
  T v;
  std::memcpy(&v, &d, sizeof(T));
  return v;
}
}  // namespace

FluidDecomposition::FluidDecomposition(const parallel::Communicator& comm, double x_min,
                                       double x_max, bool periodic_x, double support)
    : comm_(&comm), x_min_(x_min), x_max_(x_max), support_(support), periodic_(periodic_x) {
  sph::FluidState probe;
  probe.for_each_array([this](auto&) { ++fields_; });
  send_.resize(comm.size());
  send_idx_.resize(comm.size());
}

int FluidDecomposition::owner(double x) const {
  // cuts_[r] <= x < cuts_[r + 1]; x_max itself belongs to the last slab.
  const auto it = std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, x);
  return static_cast<int>(it - (cuts_.begin() + 1));
}

bool FluidDecomposition::cuts_by_weight(const std::vector<double>& xs, const std::vector<double>& w,
                                        std::vector<double>& cuts) const {
  const int p = comm_->size();
  cuts.assign(p + 1, x_min_);
  cuts[p] = x_max_;
  const double total = w.empty() ? 0.0 : std::accumulate(w.begin(), w.end(), 0.0);
  std::size_t k = 0;
  double below = 0.0;  // the weight of xs[0, k)
  for (int r = 1; r < p; ++r) {
    if (w.empty()) {
      // Between the k-th and (k+1)-th smallest x: equal counts, a cut between lattice columns.
      k = xs.size() * static_cast<std::size_t>(r) / static_cast<std::size_t>(p);
    } else {
      const double share = total * r / p;
      while (k < xs.size() && below + w[k] <= share) below += w[k++];
    }
    cuts[r] =
        k == 0 || k >= xs.size() ? x_min_ + (x_max_ - x_min_) * r / p : 0.5 * (xs[k - 1] + xs[k]);
  }
  for (int r = 0; r < p; ++r) {
    if (cuts[r + 1] - cuts[r] < support_) return false;
  }
  for (const auto& iv : together_) {
    for (int r = 1; r < p; ++r) {
      if (cuts[r] > iv[0] && cuts[r] <= iv[1]) return false;
    }
  }
  return true;
}

void FluidDecomposition::initialise(sph::FluidState& s) {
  if (!active()) return;
  const int p = comm_->size();
  std::vector<double> xs(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(s.n_owned));
  std::sort(xs.begin(), xs.end());
  if (!cuts_by_weight(xs, {}, cuts_)) {
    // A halo from the adjacent slabs only: every slab at least one support radius wide.
    for (int r = 0; r < p; ++r) {
      if (cuts_[r + 1] - cuts_[r] >= support_) continue;
      throw std::invalid_argument(fmt::format(
          "{} ranks cut the fluid into slabs along x as narrow as {:.4g} m (rank {}: {:.6g} to "
          "{:.6g} m), less than the kernel support {:.4g} m; run on fewer ranks",
          p, cuts_[r + 1] - cuts_[r], r, cuts_[r], cuts_[r + 1], support_));
    }
  }
  keep_own(s);
}

void FluidDecomposition::keep_own(sph::FluidState& s) {
  flag_.assign(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i) flag_[i] = owner(s.x[i]) != comm_->rank();
  s.remove_flagged(flag_);
}

bool FluidDecomposition::rebalance(const sph::FluidState& s, double imbalance,
                                   const std::vector<double>& weight) {
  if (!active() || imbalance <= 0.0) return false;
  const int p = comm_->size();
  const auto n = static_cast<std::ptrdiff_t>(s.n_owned);
  // Every rank's cost in one exact sum (each rank fills its own entry).
  auto& counts = counts_;  // reused: this runs every step
  counts.assign(p, 0.0);
  counts[comm_->rank()] = weight.empty() ? static_cast<double>(s.n_owned)
                                         : std::accumulate(weight.begin(), weight.end(), 0.0);
  comm_->sum(counts.data(), counts.size());
  double total = 0.0, largest = 0.0;
  for (double c : counts) {
    total += c;
    largest = std::max(largest, c);
  }
  if (largest <= (1.0 + imbalance) * total / p) return false;
  std::vector<double> local(s.x.begin(), s.x.begin() + n);
  std::vector<double> xs, ws, cuts(p + 1, 0.0);
  comm_->gather(local, xs, recv_counts_);
  if (!weight.empty()) comm_->gather(weight, ws, recv_counts_);
  double ok = 0.0;
  if (comm_->is_root()) {
    if (ws.empty()) {
      std::sort(xs.begin(), xs.end());
    } else {
      // x and weight sorted together, ties by weight: the same cuts however the ranks held them
      std::vector<std::pair<double, double>> xw(xs.size());
      for (std::size_t k = 0; k < xs.size(); ++k) xw[k] = {xs[k], ws[k]};
      std::sort(xw.begin(), xw.end());
      for (std::size_t k = 0; k < xs.size(); ++k) std::tie(xs[k], ws[k]) = xw[k];
    }
    ok = cuts_by_weight(xs, ws, cuts) ? 1.0 : 0.0;
  }
  comm_->broadcast(&ok, 1);
  if (ok == 0.0) return false;  // the old cuts stay: no valid cut now
  comm_->broadcast(cuts.data(), cuts.size());
  cuts_ = cuts;
  ++rebalances_;
  return true;
}

void FluidDecomposition::restore(sph::FluidState& s, const std::vector<double>& cuts) {
  if (!active()) return;
  if (cuts.size() != static_cast<std::size_t>(comm_->size()) + 1) {
    throw std::invalid_argument(fmt::format("the checkpoint was written on {} ranks, not {}",
                                            cuts.size() - 1, comm_->size()));
  }
  cuts_ = cuts;
  keep_own(s);
}

void FluidDecomposition::gather(const sph::FluidState& s, sph::FluidState& all) const {
  std::vector<double> local;
  local.reserve(s.n_owned * static_cast<std::size_t>(fields_));
  for (std::size_t i = 0; i < s.n_owned; ++i) send_record(s, i, local);
  comm_->gather(local, recv_, recv_counts_);
  all = sph::FluidState{};
  if (!comm_->is_root()) return;
  append_records(all, recv_);
  all.n_owned = all.size();
}

void FluidDecomposition::send_record(const sph::FluidState& s, std::size_t i,
                                     std::vector<double>& buf) const {
  s.for_each_array([&](auto& a) { buf.push_back(pack(a[i])); });
}

void FluidDecomposition::append_records(sph::FluidState& s, const std::vector<double>& recv) const {
  const std::size_t n0 = s.size();
  const std::size_t m = recv.size() / static_cast<std::size_t>(fields_);
  const std::size_t owned = s.n_owned;
  int f = 0;
  s.for_each_array([&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    a.resize(n0 + m);
    for (std::size_t j = 0; j < m; ++j) a[n0 + j] = unpack<T>(recv[j * fields_ + f]);
    ++f;
  });
  s.n_owned = owned;
}

void FluidDecomposition::migrate(sph::FluidState& s) {
  if (!active()) return;
  const int me = comm_->rank();
  for (auto& b : send_) b.clear();
  const std::size_t n = s.size();
  flag_.assign(n, 0);
  bool leaving = false;
  for (std::size_t i = 0; i < n; ++i) {
    const int r = owner(s.x[i]);
    if (r == me) continue;
    flag_[i] = 1;
    leaving = true;
    send_record(s, i, send_[r]);
  }
  if (leaving) s.remove_flagged(flag_);
  comm_->exchange(send_, recv_, recv_counts_);
  s.n_owned = s.size();
  append_records(s, recv_);
  s.n_owned = s.size();
}

void FluidDecomposition::attach_halo(sph::FluidState& s) {
  if (!active()) return;
  const int me = comm_->rank(), p = comm_->size();
  const double lo = cuts_[me], hi = cuts_[me + 1];
  // The neighbours across each edge (-1: a wall or the domain's end, no neighbour).
  const int left = me > 0 ? me - 1 : (periodic_ ? p - 1 : -1);
  const int right = me + 1 < p ? me + 1 : (periodic_ ? 0 : -1);
  for (auto& b : send_) b.clear();
  for (auto& l : send_idx_) l.clear();
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = s.x[i];
    const bool to_left = left >= 0 && x - lo < support_;
    const bool to_right = right >= 0 && hi - x < support_;
    // On two ranks in a periodic domain both neighbours are the same rank: one copy, which
    // its periodic cell grid sees across both edges.
    if (to_left) {
      send_idx_[left].push_back(static_cast<std::uint32_t>(i));
      send_record(s, i, send_[left]);
    }
    if (to_right && !(to_left && right == left)) {
      send_idx_[right].push_back(static_cast<std::uint32_t>(i));
      send_record(s, i, send_[right]);
    }
  }
  comm_->exchange(send_, recv_, recv_counts_);
  s.n_owned = n;
  append_records(s, recv_);
  const std::size_t m = s.size() - n;
  halo_pos_.resize(m);
  for (std::size_t j = 0; j < m; ++j) halo_pos_[j] = static_cast<std::uint32_t>(n + j);
}

void FluidDecomposition::after_permute(const std::vector<std::uint32_t>& order) {
  if (!active()) return;
  inverse_.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inverse_[order[k]] = static_cast<std::uint32_t>(k);
  for (auto& l : send_idx_) {
    for (auto& i : l) i = inverse_[i];
  }
  for (auto& i : halo_pos_) i = inverse_[i];
}

void FluidDecomposition::refresh_halo(std::vector<double>& field) {
  if (!active()) return;
  for (std::size_t r = 0; r < send_.size(); ++r) {
    send_[r].clear();
    for (const auto i : send_idx_[r]) send_[r].push_back(field[i]);
  }
  comm_->exchange(send_, recv_, recv_counts_);
  if (recv_.size() != halo_pos_.size())
    throw std::logic_error("FluidDecomposition: halo refresh does not match the halo");
  for (std::size_t j = 0; j < halo_pos_.size(); ++j) field[halo_pos_[j]] = recv_[j];
}

void FluidDecomposition::detach_halo(sph::FluidState& s) {
  if (!active()) return;
  s.resize(s.n_owned);  // the halo is [n_owned, size()) in any order
  halo_pos_.clear();
  for (auto& l : send_idx_) l.clear();
}

}  // namespace ghostfsi
