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

void FluidState::permute(const std::vector<std::uint32_t>& order, FluidState& scratch) {
  const std::size_t n = size();
  scratch.resize(n);
  // One loop for all arrays: a single barrier, which matters when the cores are shared.
#pragma omp parallel for schedule(static) if (static_cast <long>(n) > parallel::kMinParallelStream)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t o = order[k];
    scratch.x[k] = x[o];
    scratch.y[k] = y[o];
    scratch.vx[k] = vx[o];
    scratch.vy[k] = vy[o];
    scratch.rho[k] = rho[o];
    scratch.p[k] = p[o];
    scratch.m[k] = m[o];
    scratch.ax[k] = ax[o];
    scratch.ay[k] = ay[o];
    scratch.drho[k] = drho[o];
    scratch.shift_x[k] = shift_x[o];
    scratch.shift_y[k] = shift_y[o];
    scratch.id[k] = id[o];
    scratch.zone[k] = zone[o];
  }
  scratch.n_owned = n_owned;
  std::swap(*this, scratch);
}

}  // namespace ghostfsi::sph
