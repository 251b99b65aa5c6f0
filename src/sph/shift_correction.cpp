#include "sph/shift_correction.hpp"

#include "boundary/line_of_sight.hpp"
#include "sph/physics_dispatch.hpp"

namespace ghostfsi::sph {

void compute_shift_velocity_correction(KernelKind kind, double h, const parallel::CellGrid& grid,
                                       const PairInputs& in, const double* shift_x,
                                       const double* shift_y, const ShiftCorrectionOutputs& out,
                                       const boundary::WallSegments* walls) {
  with_kernel(kind, h, [&](const auto& k) {
    if (walls != nullptr) {
      shift_velocity_correction(
          k, grid, in, shift_x, shift_y, out,
          boundary::WallSight::make(walls, &grid, in.x, in.y, support_radius(kind, h)));
    } else {
      shift_velocity_correction(k, grid, in, shift_x, shift_y, out, NoSight{});
    }
  });
}

}  // namespace ghostfsi::sph
