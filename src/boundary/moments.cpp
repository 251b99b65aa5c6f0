#include "boundary/moments.hpp"

#include <cmath>
#include <vector>

#include "ghostfsi/kernels/ghost_particles.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "sph/physics_dispatch.hpp"

namespace ghostfsi::boundary {

KernelMoments kernel_moments_at(KernelKind kind, double x, double y, double h, double dx,
                                double ghost_area_ratio, const parallel::CellGrid& grid,
                                const sph::FluidState& s, const WallSegments* walls) {
  return sph::with_kernel(kind, h, [&](const auto& k) {
    const double R = k.support_radius();
    KernelMoments m;
    auto add = [&](double rx, double ry, double V, bool ghost) {
      const double r = std::hypot(rx, ry);
      if (r >= R) return;
      const double w = k.w(r) * V;
      const double F = r > 0.0 ? k.f(r) * V : 0.0;
      m.m0 += w;
      if (ghost) m.ghost_m0 += w;
      m.m1_z += ry * w / h;     // (15)/(17), z = y
      m.d0_z += ry * F * h;     // (16)/(18): dW/dz = (z - z_j) F
      m.d1_zz += -ry * ry * F;  // (x_j - x) dW/dx, so that it tends to +1
    };
    parallel::CellRange ranges[parallel::kMaxRanges];
    const int nr = parallel::ranges_of_point(grid, x, y, ranges);
    for (int q = 0; q < nr; ++q) {
      for (std::uint32_t j = ranges[q].begin; j < ranges[q].end; ++j) {
        add(x - (s.x[j] + ranges[q].shift_x), y - (s.y[j] + ranges[q].shift_y), s.m[j] / s.rho[j],
            false);
      }
    }
    if (walls != nullptr) {
      kernels::CandidateList cands;
      if (walls->gather(grid, grid.cell_x(x), grid.cell_y(y), {x, y}, R, cands) && !cands.empty()) {
        const double a_cr = kernels::critical_area(dx * dx, ghost_area_ratio);
        std::vector<kernels::Ghost> buf(kernels::ghost_count_bound(R, a_cr, kernels::kMaxPieces));
        kernels::GhostSink sink{buf.data(), static_cast<int>(buf.size()), 0};
        if (kernels::make_ghosts({x, y}, R, a_cr, cands, sink).status == kernels::GhostStatus::ok) {
          for (int g = 0; g < sink.size; ++g) add(x - buf[g].x.x, y - buf[g].x.y, buf[g].vol, true);
        }
      }
    }
    return m;
  });
}

}  // namespace ghostfsi::boundary
