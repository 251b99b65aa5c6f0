// The scene's kernel and physics switches as compile-time arguments: each pass is compiled once
// per combination and the choice is made once per pass, never inside a pair loop.
#pragma once

#include <type_traits>

#include "case/case.hpp"
#include "sph/fluid_model.hpp"
#include "sph/kernel_dispatch.hpp"

namespace ghostfsi::sph {

// Calls f(kernel, Viscous, ArtVisc, Shift) with the switches as std::bool_constant and the
// displacement's kind (fluid_model.hpp) as std::integral_constant<int>.
template <class F>
void dispatch_physics(KernelKind kind, const FluidModel& m, F&& f) {
  with_kernel(kind, m.h, [&](const auto& k) {
    using T = std::true_type;
    using N = std::false_type;
    auto with_shift = [&](auto visc, auto art) {
      switch (m.shift_kind()) {
        case kNoShift:
          return f(k, visc, art, std::integral_constant<int, kNoShift>{});
        case kShiftXu:
          return f(k, visc, art, std::integral_constant<int, kShiftXu>{});
        default:
          return f(k, visc, art, std::integral_constant<int, kShiftDeltaPlus>{});
      }
    };
    switch ((m.viscous() ? 2 : 0) | (m.artificial_viscosity() ? 1 : 0)) {
      case 0:
        return with_shift(N{}, N{});
      case 1:
        return with_shift(N{}, T{});
      case 2:
        return with_shift(T{}, N{});
      default:
        return with_shift(T{}, T{});
    }
  });
}

}  // namespace ghostfsi::sph
