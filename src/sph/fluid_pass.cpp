#include "sph/fluid_pass.hpp"

#include "boundary/line_of_sight.hpp"
#include "sph/physics_dispatch.hpp"

namespace ghostfsi::sph {

namespace {
template <class Sight>
void run_fluid_pass(KernelKind kind, const parallel::CellGrid& grid, const FluidModel& model,
                    const PairInputs& in, const PairOutputs& out, double shift_scale,
                    FluidPassScratch& scratch, const Sight& sight) {
  dispatch_physics(kind, model, [&](const auto& k, auto visc, auto art, auto shift) {
    fluid_pass<std::decay_t<decltype(k)>, decltype(visc)::value, decltype(art)::value,
               decltype(shift)::value, Sight>(k, grid, model, in, out, shift_scale, scratch, sight);
  });
}
}  // namespace

void compute_fluid_rates(KernelKind kind, const parallel::CellGrid& grid, const FluidModel& model,
                         const PairInputs& in, const PairOutputs& out, double shift_scale,
                         FluidPassScratch& scratch, const boundary::WallSegments* walls) {
  if (walls != nullptr) {
    run_fluid_pass(
        kind, grid, model, in, out, shift_scale, scratch,
        boundary::WallSight::make(walls, &grid, in.x, in.y, support_radius(kind, model.h)));
  } else {
    run_fluid_pass(kind, grid, model, in, out, shift_scale, scratch, NoSight{});
  }
}

}  // namespace ghostfsi::sph
