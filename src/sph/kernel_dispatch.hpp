// The scene's smoothing kernel as its concrete type: the choice is made once per pass, never
// inside a pair loop.
#pragma once

#include <type_traits>

#include "case/case.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"

namespace ghostfsi::sph {

// Calls f(kernel) with the scene's smoothing kernel as its concrete type.
template <class F>
decltype(auto) with_kernel(KernelKind kind, double h, F&& f) {
  if (kind == KernelKind::cubic_spline) return f(kernels::CubicSpline(h));
  if (kind == KernelKind::quintic_spline) return f(kernels::QuinticSpline(h));
  return f(kernels::WendlandC2(h));
}

// The chosen kernel's support radius (m) for smoothing length h.
inline double support_radius(KernelKind kind, double h) {
  return with_kernel(kind, h, [](const auto& k) { return k.support_radius(); });
}

inline const char* kernel_name(KernelKind kind) {
  return with_kernel(kind, 1.0, [](const auto& k) { return std::decay_t<decltype(k)>::name; });
}

}  // namespace ghostfsi::sph
