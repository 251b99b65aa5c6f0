// The ghosts integrate a particle's truncated support exactly (to A_cr); the fluid beside them
// is a lattice, whose sums over the rows a wall leaves differ from the integrals over that
// region by a few per cent (README, "Walls"). For the cubic spline at h/dx = 1.25:
// - sum V grad W along the normal: +0.020/dx (0.026/h) for the first row, -0.020/dx for the
//   second. Under the symmetric pressure term it is a net force 2 p/rho times it: the first
//   row is pulled into the wall and the second pushed off it.
// - the gradient of a linear field, sum V (x_j - x_i) (x) grad W: 1.026 along a wall and 0.966
//   across it for the first row, against 1.001 in the interior, so a column beside a side wall
//   feels 2.5 % of g more than its neighbours and rises along it.
// The paper's term leaves all of it in place.
#pragma once

#include <algorithm>
#include <array>

#include "case/case.hpp"

namespace ghostfsi::boundary {

// The correction of boundary.ghost_pressure = "calibrated", by the particle's distance d from
// the line of a ghost's segment. The pressure term splits as P_i + P_k = 2 P_i + (P_k - P_i).
// - The uniform part 2 P_i is corrected by adding 2 P_i rho_i r(d) n, r the lattice's residual
//   sum V grad W beside a straight wall (lattice rows plus ghosts), shared among the segments
//   by their ghosts' part of the straight wall's sum G(d). It is added, not a weight on the
//   ghosts: a weight would scale the ghosts' stiffness G'(d) too, and the second row, with
//   0.69 of it, went unstable (GHOST_NOTES.md, "Calibrating the ghosts against the lattice").
// - In a concave right-angled corner (two segments with perpendicular normals and a common
//   node) the quarter lattice's residual is not the two walls' shares of theirs: 0.026/dx per
//   component for the corner particle against 0.9 x 0.020/dx. What is left over is added too,
//   from a table over both distances.
// - The difference part, the gradient of a linear field, is weighted along the normal and
//   along the segment so that the rows see the interior's gradient.
// The values are exact at the lattice's distances d_k = (k + 1/2) dx, linear in d between them
// and held below d_0. Past the last d_k the weights are held and the residuals fall linearly
// to zero at d = R, where the support is whole.
struct LatticeCalibration {
  static constexpr int kMaxRows = 8;
  static constexpr int kSamples = 128;  // of G(d) over 0 < d < R
  struct Row {
    double residual = 0.0, normal = 1.0, tangential = 1.0;
  };
  struct Corner {
    double a = 0.0, b = 0.0;  // left over along the first wall's normal and the second's
  };
  double dx = 0.0, R = 0.0;
  int rows = 0;  // rows whose support the wall cuts: d_k < R
  std::array<Row, kMaxRows> row{};
  std::array<std::array<Corner, kMaxRows>, kMaxRows>
      corner{};                              // [k from the first][from the second]
  std::array<double, kSamples> ghost_sum{};  // G at (j + 1/2) R / kSamples, negative

  // Where d lies among the d_k: nodes k0 and k1 with weight f on k1, and the residuals' fade.
  struct Node {
    int k0, k1;
    double f, fade;
  };
  [[nodiscard]] Node node(double d) const {
    const double u = d / dx - 0.5;
    if (u <= 0.0) return {0, 0, 0.0, 1.0};
    const int k = static_cast<int>(u);
    if (k >= rows - 1) {
      const double d_last = (rows - 0.5) * dx;
      return {rows - 1, rows - 1, 0.0, d >= R ? 0.0 : (R - d) / (R - d_last)};
    }
    return {k, k + 1, u - k, 1.0};
  }
  [[nodiscard]] Row at(double d) const {
    const Node n = node(d);
    const Row& a = row[static_cast<std::size_t>(n.k0)];
    const Row& b = row[static_cast<std::size_t>(n.k1)];
    return {n.fade * (a.residual + n.f * (b.residual - a.residual)),
            a.normal + n.f * (b.normal - a.normal),
            a.tangential + n.f * (b.tangential - a.tangential)};
  }
  [[nodiscard]] Corner corner_at(double da, double db) const {
    const Node na = node(da), nb = node(db);
    Corner c;
    const int ka[2] = {na.k0, na.k1}, kb[2] = {nb.k0, nb.k1};
    const double wa[2] = {1.0 - na.f, na.f}, wb[2] = {1.0 - nb.f, nb.f};
    for (int p = 0; p < 2; ++p) {
      for (int q = 0; q < 2; ++q) {
        const Corner& t = corner[static_cast<std::size_t>(ka[p])][static_cast<std::size_t>(kb[q])];
        c.a += wa[p] * wb[q] * t.a;
        c.b += wa[p] * wb[q] * t.b;
      }
    }
    const double fade = na.fade * nb.fade;
    return {fade * c.a, fade * c.b};
  }
  // A segment's part of the straight wall's correction: its ghosts' sum V grad W . n over the
  // straight wall's G(d), at most all of it.
  [[nodiscard]] double share(double sum, double d) const {
    const double whole = straight_wall_sum(d);
    return whole < 0.0 ? std::min(1.0, sum / whole) : 0.0;
  }
  [[nodiscard]] double straight_wall_sum(double d) const {
    const double u = d / R * kSamples - 0.5;
    if (u <= 0.0) return ghost_sum[0];
    const int j = static_cast<int>(u);
    if (j >= kSamples - 1) return ghost_sum[kSamples - 1];
    const double f = u - j;
    return ghost_sum[static_cast<std::size_t>(j)] +
           f * (ghost_sum[static_cast<std::size_t>(j) + 1] -
                ghost_sum[static_cast<std::size_t>(j)]);
  }
};

// From the ghost pass's own ghosts (same kernel, h and A_cr), so that their subdivision error
// is calibrated together with the lattice's. Throws CaseError naming fluid.h_over_dx where a
// gradient weight would be negative (a lattice sum of the wrong sign).
LatticeCalibration calibrate_lattice_pressure(KernelKind kind, double h, double dx, double a_cr);

}  // namespace ghostfsi::boundary
