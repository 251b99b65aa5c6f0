#include "boundary/ghost_pass.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>

#include "boundary/boundary_particle.hpp"
#include "case/case_error.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "ghostfsi/parallel/inline.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"

namespace ghostfsi::boundary {

void GhostWorkspace::prepare(int threads, std::size_t segments, int ghost_capacity) {
  ghosts.assign(threads, std::vector<kernels::Ghost>(ghost_capacity));
  fx.assign(threads, std::vector<double>(segments, 0.0));
  fy.assign(threads, std::vector<double>(segments, 0.0));
  viscous_fx.assign(threads, std::vector<double>(segments, 0.0));
  viscous_fy.assign(threads, std::vector<double>(segments, 0.0));
  seg_fx.assign(segments, 0.0);
  seg_fy.assign(segments, 0.0);
  seg_viscous_fx.assign(segments, 0.0);
  seg_viscous_fy.assign(segments, 0.0);
}

namespace {

// The two segments meet where they are a concave right-angled corner, seen from the fluid:
// normals perpendicular, a common end (to `tol`: two bodies' nodes placed from different ends
// differ at round-off), and each lying on the other's fluid side.
bool right_angled_corner(const kernels::GhostSegment& s1, const kernels::GhostSegment& s2,
                         kernels::Vec2 n1, kernels::Vec2 n2, double tol) {
  if (std::abs(kernels::dot(n1, n2)) > 1e-9) return false;
  const kernels::Vec2 ends1[2] = {s1.a, s1.b}, ends2[2] = {s2.a, s2.b};
  for (const kernels::Vec2 p : ends1) {
    for (const kernels::Vec2 q : ends2) {
      if (kernels::norm(p - q) > tol) continue;
      const kernels::Vec2 m1 = 0.5 * (s1.a + s1.b), m2 = 0.5 * (s2.a + s2.b);
      return kernels::dot(m2 - p, n1) > 0.0 && kernels::dot(m1 - p, n2) > 0.0;
    }
  }
  return false;
}

// The corner's part of the lattice residual that the two walls' shares leave over, 2 P_i rho_i
// times it along each wall's normal, to that wall's segment (lattice_calibration.hpp).
void add_corner_residuals(const LatticeCalibration& cal, const kernels::CandidateList& cands,
                          const double* d1, const detail::PressureWeights* w, double two_p_over_rho,
                          detail::SegmentAccelerations& acc) {
  for (int s1 = 0; s1 < cands.size(); ++s1) {
    for (int s2 = s1 + 1; s2 < cands.size(); ++s2) {
      if (!right_angled_corner(cands[s1], cands[s2], w[s1].n, w[s2].n, 1e-6 * cal.dx)) continue;
      const LatticeCalibration::Corner c = cal.corner_at(d1[s1], d1[s2]);
      acc.ax[s1] += two_p_over_rho * c.a * w[s1].n.x;
      acc.ay[s1] += two_p_over_rho * c.a * w[s1].n.y;
      acc.ax[s2] += two_p_over_rho * c.b * w[s2].n.x;
      acc.ay[s2] += two_p_over_rho * c.b * w[s2].n.y;
    }
  }
}

template <class Kernel, bool Viscous, bool ArtVisc, int Shift>
void ghost_pass_with(const Kernel& kernel, const parallel::CellGrid& grid,
                     const WallSegments& walls, const sph::FluidModel& model,
                     const GhostSettings& set, const GhostPassInputs& gin,
                     const sph::PairOutputs& out, const std::int64_t* ids, GhostWorkspace& ws) {
  const auto& in = gin.fluid;
  const double R = kernel.support_radius();
  const double a_cr = kernels::critical_area(set.dx * set.dx, set.area_ratio);
  const int nx = grid.nx();
  const int ncell = grid.nx() * grid.ny();
  // A failure is kept per thread (no critical section) and reported after the pass.
  std::vector<std::int64_t> failed_id(ws.ghosts.size(), -1);
  std::vector<std::string> failure(ws.ghosts.size());
  std::size_t near = 0, made = 0;
  const bool wall_acceleration = set.wall_acceleration && walls.accelerates();
  const detail::HydrostaticFilterPart filter_hydrostatic(model);
  detail::clear_segment_buffers(ws);
#pragma omp parallel reduction(+ : near, made) \
    if (static_cast<long>(grid.cell_end(ncell - 1)) > parallel::kMinParallelPairs)
  {
    const int tid = omp_get_thread_num();
    auto& buf = ws.ghosts[tid];
    kernels::CandidateList cands;
    detail::SegmentAccelerations acc;
    // Static, in chunks of 4 cells dealt round-robin: each particle's forces land in the same
    // thread's segment buffer in every run, so the reduced sums are the same bits run after run
    // on a given thread count. With dynamic scheduling they differed at round-off, which the
    // FSI2 flutter amplified to 1.4 % in frequency within 1.2 s
    // (tests/integrator/test_fsi2_flutter).
#pragma omp for schedule(static, 4)
    for (int c = 0; c < ncell; ++c) {
      if (!walls.near_wall(c) || grid.cell_begin(c) == grid.cell_end(c)) continue;
      for (std::uint32_t i = grid.cell_begin(c); i < grid.cell_end(c); ++i) {
        const kernels::Vec2 xi{in.x[i], in.y[i]};
        bool ok = walls.gather(grid, c % nx, c / nx, xi, R, cands);
        if (ok && cands.empty()) continue;
        kernels::GhostSink sink{buf.data(), static_cast<int>(buf.size()), 0};
        const kernels::GhostResult res =
            ok ? kernels::make_ghosts(xi, R, a_cr, cands, sink)
               : kernels::GhostResult{kernels::GhostStatus::too_many_candidates, 0, 0};
        if (res.status != kernels::GhostStatus::ok) {
          failed_id[tid] = ids[i];
          failure[tid] =
              fmt::format("{} at ({:.6g}, {:.6g}) m", kernels::to_string(res.status), xi.x, xi.y);
          continue;
        }
        ++near;
        made += static_cast<std::size_t>(sink.size);
        acc.clear(cands.size());
        const detail::NearWallParticle pi{xi,       {in.vx[i], in.vy[i]}, in.rho[i],
                                          gin.p[i], in.p_over_rho2[i],    in.inv_rho[i]};
        detail::BoundarySums sums;
        double seg_w[kernels::kMaxCandidates];
        // Per candidate, not per ghost: d1 of (25) (a square root each), the slip condition
        // and the pressure term's weights (none: the paper's term).
        double d1_of[kernels::kMaxCandidates];
        bool no_slip[kernels::kMaxCandidates];
        // The wall's acceleration, where it is not zero: subtracting a zero changes no bit.
        bool accelerating[kernels::kMaxCandidates];
        detail::PressureWeights weights[kernels::kMaxCandidates];
        double residual[kernels::kMaxCandidates];  // calibrated: r(d1) of the uniform part
        double seg_mg[kernels::kMaxCandidates];    // calibrated: sum m_k grad W . n of its ghosts
        for (int s = 0; s < cands.size(); ++s) {
          seg_w[s] = 0.0;
          no_slip[s] = walls.slip(cands[s].id) == Slip::no_slip;
          accelerating[s] = wall_acceleration && walls.accelerates(cands[s].id);
          if (no_slip[s] || set.calibrated_pressure)
            d1_of[s] = kernels::signed_distance_to_line(cands[s], xi);
          weights[s] = detail::kPaperPressure;
          if (set.consistent_pressure) weights[s].uniform = 0.0;
          if (set.calibrated_pressure) {
            const LatticeCalibration::Row r = set.calibration.at(d1_of[s]);
            weights[s] = {1.0, true, r.normal, r.tangential, kernels::fluid_normal(cands[s])};
            residual[s] = r.residual;
            seg_mg[s] = 0.0;
          }
        }
        for (int k = 0; k < sink.size; ++k) {
          const kernels::Ghost& g = sink.data[k];
          const double dx = xi.x - g.x.x;
          const double dy = xi.y - g.x.y;
          const double r2 = dx * dx + dy * dy;
          if (r2 >= R * R || r2 == 0.0) continue;
          const kernels::GhostSegment& seg = cands[g.segment];
          double gx = model.gx, gy = model.gy;
          if (accelerating[g.segment]) {
            const kernels::Vec2 aw = walls.acceleration_at(seg.id, g.t_foot);
            gx -= aw.x;
            gy -= aw.y;
          }
          const detail::BoundaryState gs =
              detail::hydrostatic_state(pi.p, pi.rho, -dx, -dy, gx, gy, model);  // (28)-(29)
          const kernels::Vec2 vm = kernels::wall_velocity_at(seg, g.t_foot);
          kernels::Vec2 vk;
          if (no_slip[g.segment]) {
            vk = kernels::takeda_no_slip_velocity(pi.v, vm, d1_of[g.segment], g.d2,
                                                  set.beta_max);  // (25)
          } else {
            vk = detail::free_slip_velocity(pi.v, vm, kernels::fluid_normal(seg));
          }
          const detail::BoundaryParticle bk{dx,     dy,   r2,    gs.rho * g.vol /* (24) */,
                                            gs.rho, gs.p, g.vol, vk};
          const double sw_before = sums.sw;
          const double mgx_before = sums.mgx, mgy_before = sums.mgy;
          // (26): the segment's force is the sum over its ghosts
          acc.add<Viscous>(g.segment,
                           detail::add_boundary_particle<Kernel, Viscous, ArtVisc, Shift>(
                               kernel, model, pi, bk, sums, weights[g.segment]));
          filter_hydrostatic.take_out(sums, dx, dy, sw_before);
          seg_w[g.segment] += sums.sw - sw_before;
          if (set.calibrated_pressure) {
            const kernels::Vec2& n = weights[g.segment].n;
            seg_mg[g.segment] += (sums.mgx - mgx_before) * n.x + (sums.mgy - mgy_before) * n.y;
          }
        }
        if (set.calibrated_pressure) {
          // The lattice's residual of the uniform part, 2 P_i rho_i r(d1) n, each segment
          // taking its ghosts' share of a straight wall's sum (at most all of it).
          const double two_p_over_rho = 2.0 * pi.p_over_rho2 * pi.rho;
          for (int s = 0; s < cands.size(); ++s) {
            const double share = set.calibration.share(seg_mg[s] / pi.rho, d1_of[s]);
            const double a = two_p_over_rho * residual[s] * share;
            acc.ax[s] += a * weights[s].n.x;
            acc.ay[s] += a * weights[s].n.y;
          }
          add_corner_residuals(set.calibration, cands, d1_of, weights, two_p_over_rho, acc);
        }
        if (set.consistent_pressure && sums.sw > 0.0) {
          // The constant part of the pressure term, -2 P_i sum_{fluid} m_j grad W, is what the
          // ghosts must cancel; with the fluid's own lattice sum it cancels exactly. Each
          // segment takes the share of its ghosts in sum W V.
          double sfx = 0.0, sfy = 0.0;
          parallel::CellRange ranges[parallel::kMaxRanges];
          const int nr = grid.neighbour_ranges(c % nx, c / nx, ranges);
          parallel::for_each_neighbour(ranges, nr, in.x, in.y, xi.x, xi.y, R * R,
                                       [&](std::uint32_t j, double dx, double dy, double r2)
                                           GHOSTFSI_INLINE_LAMBDA {
                                             const double r = std::sqrt(r2);
                                             const double F = kernel.f(r, 1.0 / r) * in.m[j];
                                             sfx += dx * F;
                                             sfy += dy * F;
                                           });
          // Only along the ghosts' own direction: a free surface beside the wall truncates the
          // support too, and that part is not the wall's to cancel (cancelling all of it let a
          // particle below the surface escape through the wall). At a corner this leaves the
          // component across the ghosts' mean direction: an open point.
          // The direction is the walls' normal weighted by each segment's share of the ghosts
          // (not sum m_k grad W itself, whose quadrature error tilts it along the wall).
          double nx_ = 0.0, ny_ = 0.0;
          for (int s = 0; s < cands.size(); ++s) {
            const kernels::Vec2 n = kernels::fluid_normal(cands[s]);
            nx_ += seg_w[s] * n.x;
            ny_ += seg_w[s] * n.y;
          }
          const double nb = std::hypot(nx_, ny_);
          const double ux = nb > 0.0 ? nx_ / nb : 0.0, uy = nb > 0.0 ? ny_ / nb : 0.0;
          const double along = sfx * ux + sfy * uy;
          const double cx = 2.0 * pi.p_over_rho2 * along * ux;
          const double cy = 2.0 * pi.p_over_rho2 * along * uy;
          for (int s = 0; s < cands.size(); ++s) {
            acc.ax[s] += cx * seg_w[s] / sums.sw;
            acc.ay[s] += cy * seg_w[s] / sums.sw;
          }
        }
        detail::finish_near_wall_particle<Viscous, Shift>(
            i, cands, acc, in.m[i], pi.rho, sums, Shift ? gin.shift_factor[i] : 0.0, out, tid, ws,
            pi.p_over_rho2 - in.own_share(i, model));
      }
    }
  }
  detail::finish_boundary_pass(failed_id, failure, "ghost particles",
                               "a particle inside or on a wall, or walls finer than dx/2 "
                               "(boundary.ghost_area_ratio, element size)",
                               near, made, ws);
}

}  // namespace

void ghost_pass(KernelKind kind, const parallel::CellGrid& grid, const WallSegments& walls,
                const sph::FluidModel& model, const GhostSettings& settings,
                const GhostPassInputs& in, const sph::PairOutputs& out, const std::int64_t* ids,
                GhostWorkspace& ws) {
  sph::dispatch_physics(kind, model, [&](const auto& k, auto visc, auto art, auto shift) {
    ghost_pass_with<std::decay_t<decltype(k)>, decltype(visc)::value, decltype(art)::value,
                    decltype(shift)::value>(k, grid, walls, model, settings, in, out, ids, ws);
  });
}

}  // namespace ghostfsi::boundary
