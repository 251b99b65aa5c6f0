// The wetted boundary segments of the structure as the ghost pass sees them: endpoints and
// node velocities on the current configuration, binned into the fluid's cell grid (a segment
// goes into every cell its bounding box touches), with the slip condition of its body.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fem/structure.hpp"
#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"

namespace ghostfsi::boundary {

enum class Slip : std::uint8_t { no_slip, free_slip };

class WallSegments {
 public:
  // Most segments the 3 x 3 cells around a point may hold (checked at binning by the caller).
  static constexpr int kMaxAround = 128;

  // slip_of_body[b]: the condition on body b's segments. join_rigid_runs: a rigid body's
  // segments carry its index as their join key, so that its straight runs make their ghosts
  // as one piece (kernels::on_one_straight_run); a deformable body's never do, since its
  // segments are parallel only until it bends.
  void update(const fem::Structure& st, const std::vector<Slip>& slip_of_body,
              bool join_rigid_runs);
  // Bins the segments into the grid's cells. The segments of fixed bodies are binned at the
  // first call only; later calls re-bin the moving ones (deformable or with a prescribed
  // motion), so a step pays for what moves.
  void bin(const parallel::CellGrid& grid);

  [[nodiscard]] const std::vector<kernels::GhostSegment>& segments() const { return segs_; }
  [[nodiscard]] std::size_t size() const { return segs_.size(); }
  [[nodiscard]] Slip slip(int s) const { return slip_[s]; }
  [[nodiscard]] int body(int s) const { return body_[s]; }
  // Acceleration of segment s's wall at parameter t from a to b (its nodes' as the structure
  // last gave them, interpolated like the velocity), and whether any segment accelerates.
  [[nodiscard]] kernels::Vec2 acceleration_at(int s, double t) const {
    const auto& a = accel_[s];
    return {(1.0 - t) * a[0] + t * a[2], (1.0 - t) * a[1] + t * a[3]};
  }
  [[nodiscard]] bool accelerates() const { return accelerates_; }
  // Whether segment s's nodes accelerate at all (most walls are fixed).
  [[nodiscard]] bool accelerates(int s) const {
    const auto& a = accel_[s];
    return a[0] != 0.0 || a[1] != 0.0 || a[2] != 0.0 || a[3] != 0.0;
  }
  // True when a segment lies in the 3 x 3 cells around `cell`: only those particles pay.
  [[nodiscard]] bool near_wall(int cell) const { return near_[cell] != 0; }
  // The most segment entries in the 3 x 3 cells around any cell (an upper bound on what
  // segments_around returns), from the last bin().
  [[nodiscard]] int max_segments_around() const { return max_around_; }

  // The candidates (19) of a point in cell (ix, iy): segments of the neighbouring cells,
  // moved by their periodic shift, each once. False if there are more than the list holds.
  bool gather(const parallel::CellGrid& grid, int ix, int iy, kernels::Vec2 xi, double R,
              kernels::CandidateList& out) const;

  // Every segment of the 3 x 3 cells around (ix, iy), moved by its periodic shift, whatever
  // way it faces: the walls a pair of particles there could see each other through.
  // Returns -1 if there are more than `capacity`.
  int segments_around(const parallel::CellGrid& grid, int ix, int iy, kernels::GhostSegment* out,
                      int capacity) const;
  // The same segments in the same order, as visit(k, shift) with k an index into segments()
  // and shift its periodic shift; a visit returning false stops the walk (false returned).
  template <class Visit>
  bool visit_segments_around(const parallel::CellGrid& grid, int ix, int iy, Visit&& visit) const;

  // Marks the segments that the line between two of the binned points (x, y: owned and halo)
  // could cross, for the line-of-sight test of the pass about to run on those points. Such a
  // line crosses a segment only between two points strictly on either side of its line
  // (line_of_sight.hpp), and both lie within `reach` of the segment. So a segment with points
  // within reach on one side only (a channel wall, seen from its fluid) cuts no pair, and
  // leaving it out of the test changes no answer. A point within round-off of the line counts
  // on both sides. With a periodic direction every segment is marked: images are not looked at.
  // The points are found through their cells, so points that moved since the grid binned them
  // need `slack`, a bound on how far (the density correction runs after the drift: one cell).
  // The marks are a cache of the points' positions, hence const: each pass marks before it
  // asks.
  void mark_two_sided(const parallel::CellGrid& grid, const double* x, const double* y,
                      double reach, double slack = 0.0) const;
  [[nodiscard]] bool two_sided(int s) const { return two_sided_[s] != 0; }
  // True when a marked segment lies in the 3 x 3 cells around `cell`.
  [[nodiscard]] bool near_two_sided(int cell) const { return near_two_sided_[cell] != 0; }

 private:
  std::vector<kernels::GhostSegment> segs_;
  std::vector<Slip> slip_;
  std::vector<int> body_;
  std::vector<std::uint8_t> moves_;           // per segment: its body moves
  std::vector<std::array<double, 4>> accel_;  // per segment: ax, ay of node a, then of node b
  bool accelerates_ = false;
  // Compressed rows: the segments of each cell in increasing index, the fixed and the moving
  // apart; segments_around merges them, so the candidates come in the order of one list.
  // The cells a segment's bounding box touches, clamped to the grid: it is listed in each.
  struct CellBox {
    int i0, i1, j0, j1;
  };
  struct Bins {
    std::vector<std::uint32_t> start, items, fill;
    // Bins the fixed or the moving segments and writes their boxes.
    void build(const parallel::CellGrid& grid, const std::vector<kernels::GhostSegment>& segs,
               const std::vector<std::uint8_t>& moves, bool moving, std::vector<CellBox>& boxes);
  };
  static CellBox cell_box(const parallel::CellGrid& grid, const kernels::GhostSegment& s);
  std::vector<CellBox> boxes_;  // per segment, from the last bin
  Bins fixed_, moving_;
  bool fixed_binned_ = false;
  std::vector<int> fixed_around_, around_;  // entries in the 3 x 3 cells around each cell
  std::vector<std::uint8_t> near_;
  int max_around_ = 0;
  mutable std::vector<std::uint8_t> two_sided_, near_two_sided_;  // from mark_two_sided
};

template <class Visit>
bool WallSegments::visit_segments_around(const parallel::CellGrid& grid, int ix, int iy,
                                         Visit&& visit) const {
  parallel::CellGrid::ShiftedCell cells[9];
  const int n = grid.neighbour_cells(ix, iy, cells);
  int ci[9], cj[9];
  for (int q = 0; q < n; ++q) {
    ci[q] = cells[q].cell % grid.nx();
    cj[q] = cells[q].cell / grid.nx();
  }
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
      if (!seen && !visit(k, shift)) return false;
    }
  }
  return true;
}

}  // namespace ghostfsi::boundary
