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
  kernels::GhostSegment around[kMaxAround];
  const int n = segments_around(grid, ix, iy, around, kMaxAround);
  if (n < 0) return false;
  for (int k = 0; k < n; ++k) {
    if (kernels::is_candidate(around[k], xi, R) && !out.push(around[k])) return false;
  }
  return true;
}

int WallSegments::segments_around(const parallel::CellGrid& grid, int ix, int iy,
                                  kernels::GhostSegment* out, int capacity) const {
  parallel::CellGrid::ShiftedCell cells[9];
  const int n = grid.neighbour_cells(ix, iy, cells);
  int ci[9], cj[9];
  for (int q = 0; q < n; ++q) {
    ci[q] = cells[q].cell % grid.nx();
    cj[q] = cells[q].cell / grid.nx();
  }
  int count = 0;
  for (int q = 0; q < n; ++q) {
    const kernels::Vec2 shift{cells[q].shift_x, cells[q].shift_y};
    const int cell = cells[q].cell;
    // The fixed and the moving entries of the cell merged in increasing segment index.
    std::uint32_t f = fixed_.start[cell], fe = fixed_.start[cell + 1];
    std::uint32_t m = moving_.start[cell], me = moving_.start[cell + 1];
    while (f < fe || m < me) {
      const bool take_fixed = m == me || (f < fe && fixed_.items[f] < moving_.items[m]);
      const std::uint32_t k = take_fixed ? fixed_.items[f++] : moving_.items[m++];
      // A segment listed in several cells is taken from the first of them visited with the
      // same periodic shift (the same copy): a test against its box, not against the list.
      const CellBox& b = boxes_[k];
      bool seen = false;
      if (b.i0 != b.i1 || b.j0 != b.j1) {
        for (int e = 0; e < q && !seen; ++e) {
          seen = cells[e].shift_x == shift.x && cells[e].shift_y == shift.y && ci[e] >= b.i0 &&
                 ci[e] <= b.i1 && cj[e] >= b.j0 && cj[e] <= b.j1;
        }
      }
      if (seen) continue;
      if (count == capacity) return -1;
      kernels::GhostSegment s = segs_[k];
      s.a = s.a + shift;
      s.b = s.b + shift;
      out[count++] = s;
    }
  }
  return count;
}

}  // namespace ghostfsi::boundary
