// Ghost particles of one fluid particle (section 5.2, eqs. 20-22 and 25): visible pieces ->
// subareas -> subdivision -> one ghost per final shape at its centroid with its area as
// volume. Density (23)/(28), mass (24) and pressure are the ghost pass's business; here the
// geometry and the no-slip velocity rule.
//
// How many ghosts one particle can get, provably: a shape of area a gives at most
// max(1, 8 a / A_cr) ghosts (by induction over the splits: triangle children are a/2; an
// arch's children are its chord triangle, at least 2/pi of it, and two half-arches, each at
// least 1/8 of it, so no split of a shape above A_cr leaves more than 8 ghosts per A_cr).
// The shapes of one particle are at most kMaxRoots = 5 per piece and tile at most the disc, so
//   ghosts <= 5 pieces + 8 pi R^2 / A_cr,
// which ghost_count_bound() gives. For h = 1.3 dx (R = 2.6 dx) and A_cr = 0.1 dx^2 this is
// 5 pieces + 1699, far above what tests/ghost measures (src/boundary/GHOST_NOTES.md). Size
// per-thread ghost buffers from the bound once at scene build; a too small one is reported, not
// cut.
#pragma once

#include <cmath>

#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/kernels/ghost_subareas.hpp"
#include "ghostfsi/kernels/ghost_visibility.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"

namespace ghostfsi::kernels {

struct Ghost {
  Vec2 x;         // position: centroid of its triangle (20) or arch (21)
  double vol;     // VOL_k = area of its shape (22)
  double d2;      // distance of the ghost beyond its segment's line, d2 of (25)
  double t_foot;  // foot point M = A + t_foot (B - A) of the ghost on its segment, in [0, 1]
  int segment;    // index into the candidate list it was built from
};

// Where ghosts go: caller-owned storage of fixed capacity (a FixedList on the stack, or a
// per-thread buffer sized once from ghost_count_bound()).
struct GhostSink {
  Ghost* data;
  int capacity;
  int size;
};

template <int N>
GhostSink sink_of(FixedList<Ghost, N>& list) {
  list.clear();
  return {list.begin(), N, 0};
}

struct GhostResult {
  GhostStatus status;
  int pieces;     // visible pieces
  int max_stack;  // deepest subdivision stack use (<= kSubdivisionStack)
};

// A_cr = ratio A_i with A_i = dx^2 the particle area; the paper uses ratio 0.1.
inline double critical_area(double particle_area, double ratio = 0.1) {
  return ratio * particle_area;
}

inline int ghost_count_bound(double R, double a_cr, int pieces) {
  return kMaxRoots * pieces + static_cast<int>(std::ceil(8.0 * pi * R * R / a_cr));
}

// A segment as the ghosts of one piece need it, with its two divisions done once.
struct SegmentFrame {
  Vec2 a, d;        // node A and B - A
  double inv_len;   // 1 / |B - A|
  double inv_len2;  // 1 / |B - A|^2
};

inline SegmentFrame frame_of(const GhostSegment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = norm2(d);
  return {s.a, d, 1.0 / std::sqrt(len2), 1.0 / len2};
}

// The ghost of a final shape at x (its centroid) with volume vol: where it sits relative to its
// segment. Every point of a subarea is beyond the segment's line (it lies on rays from x_i past
// the segment), so d2 >= 0 up to round-off, clamped. The foot point of a ghost behind a clipped
// or partly hidden segment can fall past a node; it is clamped to the segment, whose end
// velocity is then the wall velocity there.
inline Ghost ghost_at(Vec2 x, double vol, const SegmentFrame& f, int segment) {
  Ghost g;
  g.x = x;
  g.vol = vol;
  const Vec2 r = g.x - f.a;
  const double beyond = cross(f.d, r) * f.inv_len;  // -(n . r), n = (d.y, -d.x) / |d|
  g.d2 = beyond > 0.0 ? beyond : 0.0;
  const double t = dot(r, f.d) * f.inv_len2;
  g.t_foot = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  g.segment = segment;
  return g;
}

inline Ghost ghost_of(const Subarea& s, Vec2 xi, double R, const SegmentFrame& f, int segment) {
  return ghost_at(shape_centroid(s, xi, R), s.area, f, segment);
}

// Piece k runs on into the piece after it, cyclically (a run can straddle the cut at +-pi,
// where the piece kept last continues into the first, 2 pi further on): contiguous in angle
// and on one straight run of segments (on_one_straight_run).
inline bool joins_next(const PieceList& pieces, const CandidateList& cands, int k) {
  const int n = pieces.size();
  const int j = k + 1 < n ? k + 1 : 0;
  if (j == k) return false;
  const double next_theta1 = j > k ? pieces[j].theta1 : pieces[j].theta1 + 2.0 * pi;
  return pieces[k].theta2 == next_theta1 &&
         on_one_straight_run(cands[pieces[k].segment], cands[pieces[j].segment]);
}

// A straight run of visible pieces taken as one: `piece` spans from the P1 of pieces[first]
// to the P2 of the last of its `count` pieces (cyclically, 2 pi further on past the cut), and
// its segment is the first's. count = 1: a piece on its own, as visible_pieces gave it.
struct PieceRun {
  VisiblePiece piece;
  int first, count;
};
using RunList = FixedList<PieceRun, kMaxPieces>;

// The pieces gathered into straight runs. A run starts at a piece its predecessor does not
// run into; if every piece ran on (a closed chain cannot: a straight run spans less than pi),
// each is taken on its own. Without join keys this is the pieces themselves, in their order.
inline void straight_runs(const PieceList& pieces, const CandidateList& cands, RunList& out) {
  out.clear();
  const int n = pieces.size();
  int start = 0;
  while (start < n && joins_next(pieces, cands, start > 0 ? start - 1 : n - 1)) ++start;
  const bool cyclic = start == n;
  if (cyclic) start = 0;
  for (int done = 0; done < n;) {
    const int first = (start + done) % n;
    int last = first, count = 1;
    while (!cyclic && count < n && joins_next(pieces, cands, last)) {
      last = (last + 1) % n;
      ++count;
    }
    done += count;
    PieceRun r{pieces[first], first, count};
    if (count > 1) {
      const VisiblePiece& end = pieces[last];
      r.piece.theta2 = last < first ? end.theta2 + 2.0 * pi : end.theta2;
      r.piece.p2 = end.p2;
      r.piece.p2_on_circle = end.p2_on_circle;
    }
    (void)out.push(r);  // cannot fail: no more runs than pieces
  }
}

// The segments of one straight run, for the owner of each ghost: the segment under its foot
// point, or the nearest one where the foot falls past the run's ends. Along the run's direction
// u the segments follow one another, so each is the interval up to its far end `until`.
struct RunSegments {
  FixedList<SegmentFrame, kMaxPieces> frame;
  FixedList<int, kMaxPieces> segment;
  FixedList<double, kMaxPieces> until;
  Vec2 origin{}, u{};
  void assign(const PieceRun& r, const PieceList& pieces, const CandidateList& cands) {
    frame.clear();
    segment.clear();
    until.clear();
    for (int m = 0, k = r.first; m < r.count; ++m, k = (k + 1) % pieces.size()) {
      const GhostSegment& s = cands[pieces[k].segment];
      (void)frame.push(frame_of(s));  // count <= kMaxPieces
      (void)segment.push(pieces[k].segment);
    }
    // Pieces run in increasing angle, from each segment's B end to its A end (A -> B turns
    // clockwise seen from the particle), so u points from B to A of the first segment.
    origin = frame[0].a + frame[0].d;  // its B
    u = (-frame[0].inv_len) * frame[0].d;
    for (int m = 0; m < frame.size(); ++m) (void)until.push(dot(frame[m].a - origin, u));
  }
  [[nodiscard]] int owner_of(Vec2 x) const {
    const double s = dot(x - origin, u);
    int m = 0;
    while (m + 1 < until.size() && s > until[m]) ++m;
    return m;
  }
};

// All ghosts of particle x_i (support radius R, critical area a_cr) from its candidates
// (select_candidates()). On any status but ok the sink holds an incomplete set.
inline GhostResult make_ghosts(Vec2 xi, double R, double a_cr, const CandidateList& cands,
                               GhostSink& sink) {
  GhostResult res{GhostStatus::ok, 0, 0};
  sink.size = 0;
  PieceList pieces;
  res.status = visible_pieces(cands, xi, R, pieces);
  if (res.status != GhostStatus::ok) return res;
  res.pieces = pieces.size();
  RunList runs;
  straight_runs(pieces, cands, runs);
  RootList roots;
  RunSegments members;
  DirectionMemo memo;
  for (const PieceRun& r : runs) {
    const VisiblePiece& p = r.piece;
    fundamental_shapes(p, xi, R, roots, memo);
    if (r.count == 1) {
      const SegmentFrame frame = frame_of(cands[p.segment]);
      auto emit = [&](const Subarea& s) {
        if (sink.size == sink.capacity) return false;
        sink.data[sink.size++] = ghost_of(s, xi, R, frame, p.segment);
        return true;
      };
      res.status = subdivide(roots, xi, R, a_cr, emit, &res.max_stack);
    } else {
      members.assign(r, pieces, cands);
      auto emit = [&](const Subarea& s) {
        if (sink.size == sink.capacity) return false;
        const Vec2 x = shape_centroid(s, xi, R);
        const int m = members.owner_of(x);
        sink.data[sink.size++] = ghost_at(x, s.area, members.frame[m], members.segment[m]);
        return true;
      };
      res.status = subdivide(roots, xi, R, a_cr, emit, &res.max_stack);
    }
    if (res.status != GhostStatus::ok) return res;
  }
  return res;
}

template <int N>
GhostResult make_ghosts(Vec2 xi, double R, double a_cr, const CandidateList& cands,
                        FixedList<Ghost, N>& ghosts) {
  GhostSink sink = sink_of(ghosts);
  const GhostResult res = make_ghosts(xi, R, a_cr, cands, sink);
  ghosts.resize_down(sink.size);
  return res;
}

// Velocity of the wall at the foot point M: linear between the nodes.
inline Vec2 wall_velocity_at(const GhostSegment& s, double t) {
  return (1.0 - t) * s.va + t * s.vb;
}

// Largest ratio of ghost to fluid relative velocity, beta_max of Morris et al. (1997).
inline constexpr double kTakedaBetaMax = 1.5;

// No-slip ghost velocity after Takeda et al. (25), v_k = v_M + (v_M - v_i) d2/d1, with the
// ratio bounded: v_k = v_M + (v_M - v_i) min(d2/d1, beta_max - 1). Written as Morris et al.
// (1997) do, v_i - v_k = beta (v_i - v_M) with beta = min(1 + d2/d1, beta_max): the ghost
// mirrors the fluid's velocity relative to the wall, but never by more than beta_max - 1
// times it, because d2/d1 grows without bound as the particle reaches the wall (d1 -> 0)
// while the ghosts stay up to 2h deep, and an unbounded ratio gives a viscous force that
// blows up. The comparison avoids the division, so d1 = 0 (and d2 = 0) stays finite.
inline Vec2 takeda_no_slip_velocity(Vec2 vi, Vec2 vm, double d1, double d2,
                                    double beta_max = kTakedaBetaMax) {
  const double cap = beta_max - 1.0;
  const double ratio = d2 < cap * d1 ? d2 / d1 : cap;
  return vm + ratio * (vm - vi);
}

}  // namespace ghostfsi::kernels
