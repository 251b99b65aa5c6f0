// One uniform cell grid (cell size >= kernel support) binning particles by a stable
// counting sort, with optional periodic wrap in x and/or y.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostfsi::parallel {

struct GridSpec {
  double x_min = 0.0, y_min = 0.0;  // lower-left corner of the binned box (m)
  double x_max = 1.0, y_max = 1.0;  // upper-right corner (m)
  double min_cell = 0.1;            // smallest allowed cell size: the support radius (m)
  bool periodic_x = false;
  bool periodic_y = false;
};

// A contiguous run of sorted particles [begin, end) seen through a periodic shift:
// the neighbour's position is x_j + shift_x, y_j + shift_y.
struct CellRange {
  std::uint32_t begin, end;
  double shift_x, shift_y;
};
// 3 x 3 cells, each at most one range of owned points and one of halo points.
inline constexpr int kMaxRanges = 18;
// The forward half stencil: its 5 cells, owned points only.
inline constexpr int kMaxForwardRanges = 5;

class CellGrid {
 public:
  CellGrid() = default;
  explicit CellGrid(const GridSpec& spec);

  // Bins n points; afterwards order()[k] is the index (in the input) of the k-th sorted point.
  // Returns false (and bins nothing) if a point lies outside a non-periodic box.
  // Points from n_owned on are a rank's halo (copies of other ranks' particles, MPI builds):
  // they are sorted by cell among themselves after all the owned points, so the owned points
  // keep [0, n_owned) and their order from step to step (the reorder then copies only the few
  // that changed cell). The neighbour ranges see a cell's halo points as ranges of their own;
  // the passes, which loop over [cell_begin, cell_end), compute and count owned points only.
  bool bin(const double* x, const double* y, std::size_t n) { return bin(x, y, n, n); }
  bool bin(const double* x, const double* y, std::size_t n, std::size_t n_owned);
  // Forgets the halo points (the state dropped them), keeping the owned points' cells; the
  // order becomes the identity, which is what the sorted state is.
  void drop_halo();

  [[nodiscard]] const std::vector<std::uint32_t>& order() const { return order_; }
  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] double cell_size_x() const { return cx_; }
  [[nodiscard]] double cell_size_y() const { return cy_; }
  [[nodiscard]] const GridSpec& spec() const { return spec_; }
  [[nodiscard]] std::size_t first_outside() const { return first_outside_; }

  // Inline: the wall passes ask for every particle near a wall.
  [[nodiscard]] int cell_x(double x) const {
    const int i = static_cast<int>(std::floor((x - spec_.x_min) * inv_cx_));
    // Round-off can put x = x_max into cell nx; that point belongs to the last cell.
    return i == nx_ && x <= spec_.x_max ? nx_ - 1 : i;
  }
  [[nodiscard]] int cell_y(double y) const {
    const int j = static_cast<int>(std::floor((y - spec_.y_min) * inv_cy_));
    return j == ny_ && y <= spec_.y_max ? ny_ - 1 : j;
  }
  // The cell's owned points.
  [[nodiscard]] std::uint32_t cell_begin(int c) const { return start_[c]; }
  [[nodiscard]] std::uint32_t cell_end(int c) const { return start_[c + 1]; }
  // The cell's halo points (none on one rank).
  [[nodiscard]] std::uint32_t halo_begin(int c) const { return halo_start_[c]; }
  [[nodiscard]] std::uint32_t halo_end(int c) const { return halo_start_[c + 1]; }

  // The neighbour ranges of cell (ix, iy): at most kMaxRanges, written to out; returns how
  // many. Cells of one row that need no wrap are merged into one range (sorted row-major);
  // with a halo, its points in those cells follow as ranges of their own, empty ones left out.
  int neighbour_ranges(int ix, int iy, CellRange* out) const;
  // The owned points of the forward half of the 3 x 3 stencil, for passes that take each pair
  // once: cell (ix, iy) itself first (ranges[0] begins at its first point; the caller starts
  // past i), then (ix + 1, iy) and (ix - 1 .. ix + 1, iy + 1). Over all cells every
  // unordered pair of neighbouring cells appears once (three distinct cells per periodic
  // direction, which the constructor demands). At most kMaxForwardRanges.
  int forward_ranges(int ix, int iy, CellRange* out) const;
  // The halo points of all 3 x 3 cells (none on one rank): a rank's pairs with them are taken
  // from its own side only.
  int halo_ranges(int ix, int iy, CellRange* out) const;

  // The (at most 9) cells around (ix, iy), each with the periodic shift of what it holds.
  struct ShiftedCell {
    int cell;
    double shift_x, shift_y;
  };
  int neighbour_cells(int ix, int iy, ShiftedCell* out) const;

 private:
  // The cell (ix + di, iy + dj) with its periodic shift; false if it lies off a closed edge.
  bool shifted_cell(int ix, int iy, int di, int dj, ShiftedCell& out) const;
  // The owned points of cells, merged into one range where cells follow each other in a row.
  int owned_ranges_of(const ShiftedCell* cells, int n, CellRange* out) const;
  int halo_ranges_of(const ShiftedCell* cells, int n, CellRange* out) const;

  GridSpec spec_{};
  int nx_ = 0, ny_ = 0;
  double cx_ = 0.0, cy_ = 0.0, inv_cx_ = 0.0, inv_cy_ = 0.0;
  std::vector<std::uint32_t> start_;       // nx*ny + 1 offsets of the owned points
  std::vector<std::uint32_t> halo_start_;  // nx*ny + 1 offsets of the halo points, from n_owned
  bool has_halo_ = false;
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> fill_;
  std::size_t first_outside_ = 0;
};

}  // namespace ghostfsi::parallel
