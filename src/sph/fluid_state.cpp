#include "sph/fluid_state.hpp"

#include "ghostfsi/parallel/inline.hpp"

namespace ghostfsi::sph {

void FluidState::resize(std::size_t n) {
  for_each_array([n](auto& a) { a.resize(n, {}); });  // zone: Zone{} = Zone::fluid
  n_owned = n;
}

std::size_t FluidState::push_copy(std::size_t i) {
  for_each_array([i](auto& a) {
    const auto v = a[i];  // a copy: push_back may reallocate
    a.push_back(v);
  });
  n_owned = size();
  return size() - 1;
}

std::vector<std::int64_t> FluidState::zone_codes(std::size_t n) const {
  std::vector<std::int64_t> codes(n);
  for (std::size_t i = 0; i < n; ++i) codes[i] = static_cast<std::int64_t>(zone[i]);
  return codes;
}

void FluidState::remove_flagged(const std::vector<std::uint8_t>& flag) {
  for_each_array([&flag](auto& a) {
    std::size_t w = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (!flag[k]) a[w++] = a[k];
    }
    a.resize(w);
  });
  n_owned = size();
}

void FluidState::permute(const std::vector<std::uint32_t>& order, PermuteScratch& scratch) {
  const std::size_t n = size();
  // From one step to the next few particles change cell (FSI2 at dx = 0.005: about 1 %), so
  // mostly only those entries are copied, instead of every array read and written whole.
  auto& moved = scratch.moved;
  moved.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (order[k] != k) moved.push_back(static_cast<std::uint32_t>(k));
  }
  FluidState& g = scratch.arrays;
  if (moved.size() * 8 < n) {
    for_each_array_with(g, [&](auto& a, auto& tmp) {
      tmp.resize(moved.size());
      for (std::size_t q = 0; q < moved.size(); ++q) tmp[q] = a[order[moved[q]]];
      for (std::size_t q = 0; q < moved.size(); ++q) a[moved[q]] = tmp[q];
    });
    return;
  }
  g.resize(n);
  // One loop for all arrays: a single barrier, which matters when the cores are shared.
#pragma omp parallel for schedule(static) if (static_cast <long>(n) > parallel::kMinParallelStream)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t o = order[k];
    g.x[k] = x[o];
    g.y[k] = y[o];
    g.vx[k] = vx[o];
    g.vy[k] = vy[o];
    g.rho[k] = rho[o];
    g.p[k] = p[o];
    g.m[k] = m[o];
    g.ax[k] = ax[o];
    g.ay[k] = ay[o];
    g.drho[k] = drho[o];
    g.drho_prev[k] = drho_prev[o];
    g.shift_x[k] = shift_x[o];
    g.shift_y[k] = shift_y[o];
    g.id[k] = id[o];
    g.zone[k] = zone[o];
  }
  g.n_owned = n_owned;
  std::swap(*this, g);
}

}  // namespace ghostfsi::sph
