#include "boundary/wall_segments.hpp"

#include <algorithm>
#include <cmath>

namespace ghostfsi::boundary {

void WallSegments::update(const fem::Structure& st, const std::vector<Slip>& slip_of_body,
                          bool join_rigid_runs) {
  const auto& segs = st.segments();
  const auto &x = st.x(), &y = st.y(), &vx = st.vx(), &vy = st.vy();
  const auto &ax = st.ax(), &ay = st.ay();
  segs_.resize(segs.size());
  accel_.resize(segs.size());
  accelerates_ = false;
  slip_.resize(segs.size());
  body_.resize(segs.size());
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const auto& s = segs[k];
    segs_[k] = {{x[s.a], y[s.a]},
                {x[s.b], y[s.b]},
                {vx[s.a], vy[s.a]},
                {vx[s.b], vy[s.b]},
                static_cast<std::int32_t>(k),
                join_rigid_runs && st.body_is_rigid(s.body) ? s.body : -1};
    accel_[k] = {ax[s.a], ay[s.a], ax[s.b], ay[s.b]};
    accelerates_ =
        accelerates_ || ax[s.a] != 0.0 || ay[s.a] != 0.0 || ax[s.b] != 0.0 || ay[s.b] != 0.0;
    slip_[k] = slip_of_body[s.body];
    body_[k] = s.body;
  }
  if (moves_.size() != segs.size()) {  // which bodies move does not change during a run
    moves_.resize(segs.size());
    for (std::size_t k = 0; k < segs.size(); ++k) moves_[k] = st.body_moves(segs[k].body) ? 1 : 0;
    fixed_binned_ = false;
  }
}

// A segment just outside the grid is still seen from its edge cells.
WallSegments::CellBox WallSegments::cell_box(const parallel::CellGrid& grid,
                                             const kernels::GhostSegment& s) {
  const auto& g = grid.spec();
  auto cx = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v - g.x_min) / grid.cell_size_x())), 0,
                      grid.nx() - 1);
  };
  auto cy = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v - g.y_min) / grid.cell_size_y())), 0,
                      grid.ny() - 1);
  };
  return {cx(std::min(s.a.x, s.b.x)), cx(std::max(s.a.x, s.b.x)), cy(std::min(s.a.y, s.b.y)),
          cy(std::max(s.a.y, s.b.y))};
}

void WallSegments::Bins::build(const parallel::CellGrid& grid,
                               const std::vector<kernels::GhostSegment>& segs,
                               const std::vector<std::uint8_t>& moves, bool moving,
                               std::vector<CellBox>& boxes) {
  const int nx = grid.nx();
  const std::size_t ncell = static_cast<std::size_t>(nx) * grid.ny();
  start.assign(ncell + 1, 0);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    if ((moves[k] != 0) != moving) continue;
    const CellBox b = boxes[k] = cell_box(grid, segs[k]);
    for (int j = b.j0; j <= b.j1; ++j) {
      for (int i = b.i0; i <= b.i1; ++i) ++start[j * nx + i + 1];
    }
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  items.resize(start[ncell]);
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    if ((moves[k] != 0) != moving) continue;
    const CellBox& b = boxes[k];
    for (int j = b.j0; j <= b.j1; ++j) {
      for (int i = b.i0; i <= b.i1; ++i) items[fill[j * nx + i]++] = static_cast<std::uint32_t>(k);
    }
  }
}

void WallSegments::bin(const parallel::CellGrid& grid) {
  const int nx = grid.nx(), ny = grid.ny();
  const std::size_t ncell = static_cast<std::size_t>(nx) * ny;
  parallel::CellGrid::ShiftedCell cells[9];
  // Each cell's entries counted into the 3 x 3 cells around it (the relation is symmetric).
  auto count_around = [&](const Bins& bins, std::vector<int>& around) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int c = j * nx + i;
        const int entries = static_cast<int>(bins.start[c + 1] - bins.start[c]);
        if (entries == 0) continue;
        const int n = grid.neighbour_cells(i, j, cells);
        for (int q = 0; q < n; ++q) around[cells[q].cell] += entries;
      }
    }
  };
  boxes_.resize(segs_.size());
  if (!fixed_binned_ || fixed_.start.size() != ncell + 1) {
    fixed_.build(grid, segs_, moves_, false, boxes_);
    fixed_around_.assign(ncell, 0);
    count_around(fixed_, fixed_around_);
    fixed_binned_ = true;
  }
  moving_.build(grid, segs_, moves_, true, boxes_);
  around_ = fixed_around_;
  count_around(moving_, around_);
  near_.resize(ncell);
  max_around_ = 0;
  for (std::size_t c = 0; c < ncell; ++c) {
    near_[c] = around_[c] > 0 ? 1 : 0;
    max_around_ = std::max(max_around_, around_[c]);
  }
}

bool WallSegments::gather(const parallel::CellGrid& grid, int ix, int iy, kernels::Vec2 xi,
                          double R, kernels::CandidateList& out) const {
  out.clear();
  // A segment whose bounding box lies a little beyond R is no candidate, whatever the round-off
  // of is_candidate's distance: that box test spares most of the 3 x 3 cells' segments its
  // square roots and division, and leaves the list as it was.
  const double far2 = (1.0 + 1e-9) * (1.0 + 1e-9) * R * R;
  return visit_segments_around(grid, ix, iy, [&](std::uint32_t k, kernels::Vec2 shift) {
    const kernels::GhostSegment& s0 = segs_[k];
    const kernels::Vec2 a = s0.a + shift, b = s0.b + shift;
    const double ox = std::max({std::min(a.x, b.x) - xi.x, xi.x - std::max(a.x, b.x), 0.0});
    const double oy = std::max({std::min(a.y, b.y) - xi.y, xi.y - std::max(a.y, b.y), 0.0});
    if (ox * ox + oy * oy >= far2) return true;
    kernels::GhostSegment s = s0;
    s.a = a;
    s.b = b;
    return !kernels::is_candidate(s, xi, R) || out.push(s);
  });
}

int WallSegments::segments_around(const parallel::CellGrid& grid, int ix, int iy,
                                  kernels::GhostSegment* out, int capacity) const {
  int count = 0;
  const bool fits = visit_segments_around(grid, ix, iy, [&](std::uint32_t k, kernels::Vec2 shift) {
    if (count == capacity) return false;
    kernels::GhostSegment s = segs_[k];
    s.a = s.a + shift;
    s.b = s.b + shift;
    out[count++] = s;
    return true;
  });
  return fits ? count : -1;
}

void WallSegments::mark_two_sided(const parallel::CellGrid& grid, const double* x, const double* y,
                                  double reach, double slack) const {
  const int nx = grid.nx(), ny = grid.ny();
  const std::size_t ns = segs_.size();
  two_sided_.resize(ns);
  near_two_sided_.resize(static_cast<std::size_t>(nx) * ny);
  const auto& g = grid.spec();
  if (g.periodic_x || g.periodic_y) {
    std::fill(two_sided_.begin(), two_sided_.end(), std::uint8_t{1});
    std::fill(near_two_sided_.begin(), near_two_sided_.end(), std::uint8_t{1});
    return;
  }
  const double margin = 1.001 * reach + slack;  // the points within reach, and round-off
#pragma omp parallel for schedule(static) if (static_cast <long>(ns) > 256)
  for (std::size_t k = 0; k < ns; ++k) {
    const kernels::GhostSegment& s = segs_[k];
    const kernels::Vec2 ab = s.b - s.a;
    // The orientation of line_of_sight.hpp's crosses(), and a margin far above its round-off.
    const double len = kernels::norm(ab);
    const double tol = 1e-9 * len * (reach + len);
    // The cells of the points within the margin, as CellGrid::bin put them (floor is monotone).
    const int i0 = std::clamp(grid.cell_x(std::min(s.a.x, s.b.x) - margin), 0, nx - 1);
    const int i1 = std::clamp(grid.cell_x(std::max(s.a.x, s.b.x) + margin), 0, nx - 1);
    const int j0 = std::clamp(grid.cell_y(std::min(s.a.y, s.b.y) - margin), 0, ny - 1);
    const int j1 = std::clamp(grid.cell_y(std::max(s.a.y, s.b.y) + margin), 0, ny - 1);
    bool pos = false, neg = false;
    const auto look = [&](std::uint32_t lo, std::uint32_t hi) {
      for (std::uint32_t i = lo; i < hi && !(pos && neg); ++i) {
        const double o = kernels::cross(ab, kernels::Vec2{x[i], y[i]} - s.a);
        pos = pos || o > -tol;
        neg = neg || o < tol;
      }
    };
    for (int j = j0; j <= j1 && !(pos && neg); ++j) {
      for (int i = i0; i <= i1 && !(pos && neg); ++i) {
        const int c = j * nx + i;
        look(grid.cell_begin(c), grid.cell_end(c));
        look(grid.halo_begin(c), grid.halo_end(c));
      }
    }
    two_sided_[k] = pos && neg ? 1 : 0;
  }
  std::fill(near_two_sided_.begin(), near_two_sided_.end(), std::uint8_t{0});
  for (std::size_t k = 0; k < ns; ++k) {
    if (two_sided_[k] == 0) continue;
    // The cells whose segments_around lists k: those within one of the box it is binned in.
    const CellBox& b = boxes_[k];
    for (int j = std::max(b.j0 - 1, 0); j <= std::min(b.j1 + 1, ny - 1); ++j) {
      for (int i = std::max(b.i0 - 1, 0); i <= std::min(b.i1 + 1, nx - 1); ++i) {
        near_two_sided_[j * nx + i] = 1;
      }
    }
  }
}

}  // namespace ghostfsi::boundary
