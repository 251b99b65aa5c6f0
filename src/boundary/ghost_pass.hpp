// The ghost pass of the arbitrary-boundary ghost particle method (Long et al. 2017, sections
// 5-6): for every fluid particle near a wall, ghosts from the visible parts of the segments
// (19)-(22), their density and pressure (23)/(28)-(29), velocity (25), and their share of the
// continuity (6), momentum (7) with (8)-(9), and displacement (12) sums. The force of each
// segment on the particle (26) goes, with the opposite sign, to that segment (27) through
// per-thread buffers summed after the pass: no atomics, and the fluid's momentum change plus
// the segment forces is zero to round-off.
#pragma once

#include <string>
#include <vector>

#include "boundary/lattice_calibration.hpp"
#include "boundary/wall_segments.hpp"
#include "case/case.hpp"
#include "ghostfsi/kernels/ghost_particles.hpp"
#include "sph/fluid_pass.hpp"

namespace ghostfsi::boundary {

struct GhostSettings {
  double area_ratio = 0.1;                    // A_cr = ratio * dx^2 (section 5.2)
  double beta_max = kernels::kTakedaBetaMax;  // bound of the Takeda ratio (25)
  double dx = 0.0;
  // false: the paper's symmetric pressure term (26). true: the ghosts carry only the pressure
  // differences and the constant part is taken from the fluid's own sum, so that a uniform
  // pressure exerts no force on a near-wall particle (boundary.ghost_pressure = "consistent").
  bool consistent_pressure = false;
  // boundary.ghost_pressure = "calibrated": the lattice's residual added to the ghosts'
  // uniform-pressure part 2 P_i of (7), and their gradient weighted, by the particle's distance
  // from each segment's line (lattice_calibration.hpp).
  bool calibrated_pressure = false;
  LatticeCalibration calibration;
  // The ghosts' hydrostatic offset (29) uses g - a_wall, a_wall interpolated along the segment
  // like its velocity (boundary.wall_acceleration).
  bool wall_acceleration = true;
};

// Per-thread storage, sized once per scene; the mirror pass uses all of it but the ghosts.
struct GhostWorkspace {
  std::vector<std::vector<kernels::Ghost>> ghosts;          // per thread
  std::vector<std::vector<double>> fx, fy;                  // per thread, per segment
  std::vector<std::vector<double>> viscous_fx, viscous_fy;  // of it the viscous term (9)
  std::vector<double> seg_fx, seg_fy;                  // reduced: force of the fluid on segment
  std::vector<double> seg_viscous_fx, seg_viscous_fy;  // reduced: its viscous part
  std::vector<double> filter_w, filter_dw;  // per particle: sum W V, sum (rho_i-rho_k) W V
  std::size_t near_wall_particles = 0;
  std::size_t ghosts_made = 0;
  void prepare(int threads, std::size_t segments, int ghost_capacity);
};

struct GhostPassInputs {
  sph::PairInputs fluid;
  const double* p;             // pressure at the evaluation time
  const double* shift_factor;  // factor on each particle's displacement sums, from the fluid pass
};

// Adds the ghosts' terms to out (rates and displacement) and fills ws.seg_fx/fy.
// Throws SimulationError when a particle's ghost set cannot be built (names the particle).
void ghost_pass(KernelKind kind, const parallel::CellGrid& grid, const WallSegments& walls,
                const sph::FluidModel& model, const GhostSettings& settings,
                const GhostPassInputs& in, const sph::PairOutputs& out, const std::int64_t* ids,
                GhostWorkspace& ws);

}  // namespace ghostfsi::boundary
