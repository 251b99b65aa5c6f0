#include "ghostfsi/parallel/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ghostfsi::parallel {

namespace {
// Number of cells along a side of length L with cells no smaller than min_cell.
int cell_count(double length, double min_cell) {
  const int n = static_cast<int>(std::floor(length / min_cell));
  return n < 1 ? 1 : n;
}
}  // namespace

CellGrid::CellGrid(const GridSpec& spec) : spec_(spec) {
  const double lx = spec.x_max - spec.x_min;
  const double ly = spec.y_max - spec.y_min;
  if (!(lx > 0.0) || !(ly > 0.0) || !(spec.min_cell > 0.0)) {
    throw std::invalid_argument("CellGrid: empty box or non-positive cell size");
  }
  nx_ = cell_count(lx, spec.min_cell);
  ny_ = cell_count(ly, spec.min_cell);
  // A periodic direction needs three distinct cells or a neighbour would be seen twice.
  if ((spec.periodic_x && nx_ < 3) || (spec.periodic_y && ny_ < 3)) {
    throw std::invalid_argument(
        "CellGrid: a periodic direction must be at least three support radii long");
  }
  cx_ = lx / nx_;
  cy_ = ly / ny_;
  inv_cx_ = 1.0 / cx_;
  inv_cy_ = 1.0 / cy_;
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  halo_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

bool CellGrid::bin(const double* x, const double* y, std::size_t n, std::size_t n_owned) {
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;
  cell_of_.resize(n);
  order_.resize(n);
  std::fill(start_.begin(), start_.end(), 0U);
  std::fill(halo_start_.begin(), halo_start_.end(), 0U);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = cell_x(x[k]);
    const int j = cell_y(y[k]);
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) {
      first_outside_ = k;
      return false;
    }
    const auto c = static_cast<std::uint32_t>(j * nx_ + i);
    cell_of_[k] = c;
    ++(k < n_owned ? start_ : halo_start_)[c + 1];
  }
  halo_start_[0] = static_cast<std::uint32_t>(n_owned);
  for (std::size_t c = 0; c < ncell; ++c) {
    start_[c + 1] += start_[c];
    halo_start_[c + 1] += halo_start_[c];
  }
  has_halo_ = n > n_owned;
  // Stable placement: particles keep their relative order inside a cell, so a restart
  // from a checkpoint written in sorted order reproduces the same order bit for bit.
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n_owned; ++k)
    order_[fill_[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
  if (has_halo_) {
    fill_.assign(halo_start_.begin(), halo_start_.end() - 1);
    for (std::size_t k = n_owned; k < n; ++k)
      order_[fill_[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
  }
  return true;
}

void CellGrid::drop_halo() {
  const std::uint32_t n_owned = start_.back();
  std::fill(halo_start_.begin(), halo_start_.end(), n_owned);
  has_halo_ = false;
  order_.resize(n_owned);
  std::iota(order_.begin(), order_.end(), 0U);
}

int CellGrid::neighbour_ranges(int ix, int iy, CellRange* out) const {
  ShiftedCell cells[9];
  const int n = neighbour_cells(ix, iy, cells);
  const int owned = owned_ranges_of(cells, n, out);
  return has_halo_ ? owned + halo_ranges_of(cells, n, out + owned) : owned;
}

int CellGrid::forward_ranges(int ix, int iy, CellRange* out) const {
  static constexpr int kForward[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  ShiftedCell cells[5];
  int n = 0;
  for (const auto& d : kForward) n += static_cast<int>(shifted_cell(ix, iy, d[0], d[1], cells[n]));
  return owned_ranges_of(cells, n, out);
}

int CellGrid::halo_ranges(int ix, int iy, CellRange* out) const {
  if (!has_halo_) return 0;
  ShiftedCell cells[9];
  const int n = neighbour_cells(ix, iy, cells);
  return halo_ranges_of(cells, n, out);
}

int CellGrid::owned_ranges_of(const ShiftedCell* cells, int n, CellRange* out) const {
  int count = 0;
  for (int q = 0; q < n; ++q) {
    const ShiftedCell& c = cells[q];
    // Cells side by side in a row with the same shift are contiguous in the sorted order.
    if (count > 0 && out[count - 1].end == start_[c.cell] && out[count - 1].shift_x == c.shift_x &&
        out[count - 1].shift_y == c.shift_y && q > 0 && cells[q - 1].cell + 1 == c.cell) {
      out[count - 1].end = start_[c.cell + 1];
      continue;
    }
    out[count++] = {start_[c.cell], start_[c.cell + 1], c.shift_x, c.shift_y};
  }
  return count;
}

int CellGrid::halo_ranges_of(const ShiftedCell* cells, int n, CellRange* out) const {
  int count = 0;
  for (int q = 0; q < n; ++q) {
    const ShiftedCell& c = cells[q];
    const std::uint32_t b = halo_start_[c.cell], e = halo_start_[c.cell + 1];
    if (b == e) continue;
    if (count > 0 && out[count - 1].end == b && out[count - 1].shift_x == c.shift_x &&
        out[count - 1].shift_y == c.shift_y) {
      out[count - 1].end = e;  // the halo is sorted row-major too
      continue;
    }
    out[count++] = {b, e, c.shift_x, c.shift_y};
  }
  return count;
}

bool CellGrid::shifted_cell(int ix, int iy, int di, int dj, ShiftedCell& out) const {
  int i = ix + di, j = iy + dj;
  double sx = 0.0, sy = 0.0;
  if (j < 0 || j >= ny_) {
    if (!spec_.periodic_y) return false;
    const double ly = spec_.y_max - spec_.y_min;
    sy = j < 0 ? -ly : ly;
    j = j < 0 ? j + ny_ : j - ny_;
  }
  if (i < 0 || i >= nx_) {
    if (!spec_.periodic_x) return false;
    const double lx = spec_.x_max - spec_.x_min;
    sx = i < 0 ? -lx : lx;
    i = i < 0 ? i + nx_ : i - nx_;
  }
  out = {j * nx_ + i, sx, sy};
  return true;
}

int CellGrid::neighbour_cells(int ix, int iy, ShiftedCell* out) const {
  int count = 0;
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di)
      count += static_cast<int>(shifted_cell(ix, iy, di, dj, out[count]));
  }
  return count;
}

}  // namespace ghostfsi::parallel
