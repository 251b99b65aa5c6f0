#include "boundary/lattice_calibration.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <vector>

#include "case/case_error.hpp"
#include "ghostfsi/kernels/ghost_particles.hpp"
#include "sph/physics_dispatch.hpp"

namespace ghostfsi::boundary {

namespace {

// Over a set of points around particle i with the wall below it (normal +y): sum V grad_i W,
// and the normal and tangential diagonal of sum V (x_j - x_i) (x) grad_i W.
struct NormalSums {
  double grad_x = 0.0, grad = 0.0, nn = 0.0, tt = 0.0;  // grad: along the normal
  template <class Kernel>
  void add(const Kernel& kernel, double vol, double rx, double ry) {  // (rx, ry) = x_i - x_j
    const double r = std::hypot(rx, ry);
    if (r == 0.0 || r >= kernel.support_radius()) return;
    const double F = kernel.f(r, 1.0 / r);
    grad_x += vol * rx * F;
    grad += vol * ry * F;
    nn -= vol * ry * ry * F;
    tt -= vol * rx * rx * F;
  }
};

// The lattice points (col dx, row dx) relative to a particle at distance da above a wall along
// y = 0 (and db right of one along x = 0, if given), the particle left out.
template <class Kernel>
NormalSums lattice_sums(const Kernel& kernel, double dx, double da,
                        double db = std::numeric_limits<double>::infinity()) {
  const int n = static_cast<int>(std::ceil(kernel.support_radius() / dx)) + 1;
  NormalSums s;
  for (int row = -n; row <= n; ++row) {
    for (int col = -n; col <= n; ++col) {
      if (da + row * dx <= 0.0 || db + col * dx <= 0.0) continue;  // behind a wall
      s.add(kernel, dx * dx, -col * dx, -row * dx);
    }
  }
  return s;
}

// The ghost pass's ghosts of particle xi beside the candidate walls.
template <class Kernel>
std::vector<kernels::Ghost> ghosts_of(const Kernel& kernel, kernels::Vec2 xi,
                                      const kernels::CandidateList& cands, double a_cr) {
  const double R = kernel.support_radius();
  std::vector<kernels::Ghost> buf(
      static_cast<std::size_t>(kernels::ghost_count_bound(R, a_cr, kernels::kMaxPieces)));
  kernels::GhostSink sink{buf.data(), static_cast<int>(buf.size()), 0};
  if (kernels::make_ghosts(xi, R, a_cr, cands, sink).status != kernels::GhostStatus::ok)
    throw SimulationError("the lattice calibration could not build the ghosts of its walls");
  buf.resize(static_cast<std::size_t>(sink.size));
  return buf;
}

// The ghosts of a straight wall along y = 0 (+y its fluid normal) for a particle d above it.
template <class Kernel>
NormalSums ghost_sums(const Kernel& kernel, double d, double a_cr) {
  const double L = 2.0 * kernel.support_radius();
  kernels::CandidateList cands;
  if (!cands.push({{L, 0.0}, {-L, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 0}))
    throw SimulationError("the lattice calibration's candidate list is full");
  const kernels::Vec2 xi{0.0, d};
  NormalSums s;
  for (const kernels::Ghost& g : ghosts_of(kernel, xi, cands, a_cr))
    s.add(kernel, g.vol, xi.x - g.x.x, xi.y - g.x.y);
  return s;
}

// A concave right-angled corner at the origin, the first wall along y = 0 (normal +y), the
// second along x = 0 (normal +x), and a particle da above the first and db right of the
// second: the residual sum V grad W of its quarter lattice plus its ghosts, and each wall's
// ghosts' sum along its own normal.
struct CornerSums {
  double rx = 0.0, ry = 0.0;  // residual
  double first = 0.0, second = 0.0;
};
template <class Kernel>
CornerSums corner_sums(const Kernel& kernel, double dx, double da, double db, double a_cr) {
  const double L = 3.0 * kernel.support_radius();
  kernels::CandidateList cands;
  if (!cands.push({{L, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 0}) ||
      !cands.push({{0.0, 0.0}, {0.0, L}, {0.0, 0.0}, {0.0, 0.0}, 1}))
    throw SimulationError("the lattice calibration's candidate list is full");
  const kernels::Vec2 xi{db, da};
  NormalSums all = lattice_sums(kernel, dx, da, db);
  NormalSums wall[2];
  for (const kernels::Ghost& g : ghosts_of(kernel, xi, cands, a_cr)) {
    all.add(kernel, g.vol, xi.x - g.x.x, xi.y - g.x.y);
    wall[g.segment].add(kernel, g.vol, xi.x - g.x.x, xi.y - g.x.y);
  }
  return {all.grad_x, all.grad, wall[0].grad, wall[1].grad_x};
}

// What the ghosts must supply over what they give; 0 where the lattice lacks nothing.
double weight(double lacking, double ghosts, double scale) {
  return std::abs(lacking) < 1e-12 * scale ? 0.0 : lacking / ghosts;
}

}  // namespace

LatticeCalibration calibrate_lattice_pressure(KernelKind kind, double h, double dx, double a_cr) {
  return sph::with_kernel(kind, h, [&](const auto& kernel) {
    LatticeCalibration c;
    c.dx = dx;
    c.R = kernel.support_radius();
    const double full = kernels::lattice_gradient_moment(kernel, dx);  // nn = tt off the walls
    for (int k = 0; (k + 0.5) * dx < c.R; ++k) {
      if (k == LatticeCalibration::kMaxRows)
        throw SimulationError("the lattice calibration holds at most 8 rows");
      const NormalSums lat = lattice_sums(kernel, dx, (k + 0.5) * dx);
      const NormalSums gh = ghost_sums(kernel, (k + 0.5) * dx, a_cr);
      LatticeCalibration::Row r;
      r.residual = lat.grad + gh.grad;  // the full lattice's is zero
      r.normal = weight(full - lat.nn, gh.nn, full);
      r.tangential = weight(full - lat.tt, gh.tt, full);
      if (!(r.normal >= 0.0 && r.tangential >= 0.0)) {
        throw CaseError(fmt::format(
            "boundary.ghost_pressure = \"calibrated\": at h/dx = {:.4g} the lattice's row {} "
            "would need the weights {:.4g} (normal) and {:.4g} (tangential) on its ghosts' "
            "pressure gradient, and a negative one reverses it; change fluid.h_over_dx or use "
            "ghost_pressure = \"symmetric\"",
            h / dx, k + 1, r.normal, r.tangential));
      }
      c.row[static_cast<std::size_t>(k)] = r;
      c.rows = k + 1;
    }
    for (int j = 0; j < LatticeCalibration::kSamples; ++j) {
      c.ghost_sum[static_cast<std::size_t>(j)] =
          ghost_sums(kernel, (j + 0.5) * c.R / LatticeCalibration::kSamples, a_cr).grad;
    }
    // The corner's residual less what the two walls' corrections give it there, as the ghost
    // pass computes them (residual times the share of the straight wall's ghost sum).
    for (int ka = 0; ka < c.rows; ++ka) {
      for (int kb = 0; kb < c.rows; ++kb) {
        const double da = (ka + 0.5) * dx, db = (kb + 0.5) * dx;
        const CornerSums cs = corner_sums(kernel, dx, da, db, a_cr);
        const double given_a = c.at(da).residual * c.share(cs.first, da);
        const double given_b = c.at(db).residual * c.share(cs.second, db);
        c.corner[static_cast<std::size_t>(ka)][static_cast<std::size_t>(kb)] = {cs.ry - given_a,
                                                                                cs.rx - given_b};
      }
    }
    return c;
  });
}

}  // namespace ghostfsi::boundary
