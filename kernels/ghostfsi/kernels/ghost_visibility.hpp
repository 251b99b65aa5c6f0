// Which part of each candidate segment particle i actually sees (section 5.1; DESIGN.md
// "visibility"). The paper divides the truncated support disc among the segments but does
// not say what happens where one segment hides another (a concave corner, a thin plate, the
// tip of a bar). Here every direction out of x_i belongs to the nearest candidate only, so
// the subareas built on the visible pieces never overlap and tile the blocked part of the
// disc exactly.
//
// Seen from x_i each candidate, clipped to the disc, spans an angular interval shorter than
// pi (the particle is strictly in front of it). All interval ends, the pairwise crossings of
// candidates and the cut at +-pi are sorted; inside each sub-interval the nearest segment
// cannot change, so the ray at its mid-angle decides it.
#pragma once

#include <algorithm>

#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"

namespace ghostfsi::kernels {

// Candidates of a sound boundary do not cross (they meet at shared nodes, which are interval
// ends anyway); crossings come from bodies in contact or a tangled mesh, a few at a time.
inline constexpr int kMaxCrossings = 32;
// Every candidate gives two interval ends, plus the crossings and -pi and pi.
inline constexpr int kMaxBreakpoints = 2 * kMaxCandidates + kMaxCrossings + 2;
// Consecutive breakpoints bound the sub-intervals, and each visible piece is at least one.
inline constexpr int kMaxPieces = kMaxBreakpoints - 1;

// A point on the circle counts as on it within this fraction of R: the clip of a segment to
// the circle lands there to round-off, and the quadrilateral then degenerates (Fig. 3).
inline constexpr double kOnCircleTolerance = 1e-12;

// The part of candidate `segment` that x_i sees: P1 at angle theta1, P2 at theta2, counter-
// clockwise as seen from x_i, 0 < theta2 - theta1 < pi. theta1 lies in [-pi, pi]; theta2 may
// exceed pi when the piece straddles the cut at -pi/pi.
struct VisiblePiece {
  int segment;  // index into the candidate list
  Vec2 p1, p2;
  double theta1, theta2;
  bool p1_on_circle, p2_on_circle;
};

using PieceList = FixedList<VisiblePiece, kMaxPieces>;

// A candidate clipped to the disc and seen from x_i. Going A -> B the particle, on the
// right, sees the segment turn clockwise, so the B end has the smaller angle `lo`.
struct AngularInterval {
  double lo, hi;  // atan2 angles of the clipped B-side and A-side ends, in [-pi, pi]
  Vec2 p_lo, p_hi;
  bool wraps;  // hi < lo: the interval contains the cut at +-pi
};

// Clips the segment to the open disc |y - x_i| < R: parameters [t0, t1] of A + t (B - A).
// Returns false if nothing of it is inside (the candidate test makes that a tangent touch).
inline bool clip_to_disc(const GhostSegment& s, Vec2 xi, double R, double& t0, double& t1) {
  const Vec2 d = s.b - s.a;
  const Vec2 f = s.a - xi;
  const double a = norm2(d);
  const double half_b = dot(f, d);
  const double c = norm2(f) - R * R;
  const double disc = half_b * half_b - a * c;
  if (disc <= 0.0) return false;
  // Stable roots: q = -(half_b + sign(half_b) sqrt(disc)), roots q/a and c/q.
  const double sq = std::sqrt(disc);
  const double q = half_b >= 0.0 ? -(half_b + sq) : -(half_b - sq);
  double r1 = q / a;
  double r2 = q != 0.0 ? c / q : -r1;
  if (r1 > r2) std::swap(r1, r2);
  t0 = std::max(0.0, r1);
  t1 = std::min(1.0, r2);
  return t0 < t1;
}

inline AngularInterval angular_interval(const GhostSegment& s, Vec2 xi, double t0, double t1) {
  const Vec2 d = s.b - s.a;
  AngularInterval iv;
  // An unclipped end is the node itself, bit for bit, so two segments sharing a node give
  // the same breakpoint angle there and their pieces meet without a sliver.
  iv.p_hi = t0 == 0.0 ? s.a : s.a + t0 * d;
  iv.p_lo = t1 == 1.0 ? s.b : s.a + t1 * d;
  iv.hi = std::atan2(iv.p_hi.y - xi.y, iv.p_hi.x - xi.x);
  iv.lo = std::atan2(iv.p_lo.y - xi.y, iv.p_lo.x - xi.x);
  iv.wraps = iv.hi < iv.lo;
  return iv;
}

// theta strictly inside the interval; theta in [-pi, pi].
inline bool interval_contains(const AngularInterval& iv, double theta) {
  return iv.wraps ? (theta > iv.lo || theta < iv.hi) : (theta > iv.lo && theta < iv.hi);
}

// Whether two intervals share more than an end (then the segments may cross in between).
inline bool intervals_overlap(const AngularInterval& u, const AngularInterval& v) {
  // Unwrap both onto [lo, lo + span] and compare modulo 2 pi.
  const double su = u.wraps ? u.hi - u.lo + 2.0 * pi : u.hi - u.lo;
  const double sv = v.wraps ? v.hi - v.lo + 2.0 * pi : v.hi - v.lo;
  double d = v.lo - u.lo;  // start of v relative to u, in [0, 2 pi)
  if (d < 0.0) d += 2.0 * pi;
  return d < su || d + sv > 2.0 * pi;
}

// Distance along the ray x_i + s e to the segment's line.
inline double ray_distance(const GhostSegment& s, Vec2 xi, Vec2 e) {
  const Vec2 d = s.b - s.a;
  return cross(s.a - xi, d) / cross(e, d);
}

// Angle (seen from x_i) where two clipped candidates cross, if they do.
inline bool crossing_angle(const GhostSegment& s, double s0, double s1, const GhostSegment& u,
                           double u0, double u1, Vec2 xi, double& theta) {
  const Vec2 ds = s.b - s.a, du = u.b - u.a;
  const double den = cross(ds, du);
  if (den == 0.0) return false;  // parallel: one hides the other everywhere they overlap
  const Vec2 w = u.a - s.a;
  const double ts = cross(w, du) / den;
  const double tu = cross(w, ds) / den;
  if (ts < s0 || ts > s1 || tu < u0 || tu > u1) return false;
  const Vec2 p = s.a + ts * ds;
  theta = std::atan2(p.y - xi.y, p.x - xi.x);
  return true;
}

// End of a visible piece at breakpoint angle theta on candidate c: the clipped node itself
// where theta is one of c's own interval ends, else the hit of the ray at theta.
inline Vec2 piece_end(const GhostSegment& c, const AngularInterval& iv, Vec2 xi, double theta) {
  if (theta == iv.lo) return iv.p_lo;
  if (theta == iv.hi) return iv.p_hi;
  const Vec2 e = unit_at(theta);
  return xi + ray_distance(c, xi, e) * e;
}

inline bool on_circle(Vec2 p, Vec2 xi, double R) {
  return norm(p - xi) >= R * (1.0 - kOnCircleTolerance);
}

// The visible pieces of the candidates for particle x_i with support radius R, sorted by
// theta1. Every candidate must satisfy is_candidate(). The pieces fit by construction; more
// than kMaxCrossings crossings are reported (and no pieces given).
inline GhostStatus visible_pieces(const CandidateList& cands, Vec2 xi, double R, PieceList& out) {
  out.clear();
  const int n = cands.size();
  std::array<AngularInterval, kMaxCandidates> iv;
  std::array<double, kMaxCandidates> t0, t1;
  std::array<bool, kMaxCandidates> inside;
  std::array<double, kMaxBreakpoints> breaks;
  int nb = 0;
  breaks[nb++] = -pi;
  breaks[nb++] = pi;
  for (int k = 0; k < n; ++k) {
    inside[k] = clip_to_disc(cands[k], xi, R, t0[k], t1[k]);
    if (!inside[k]) continue;
    iv[k] = angular_interval(cands[k], xi, t0[k], t1[k]);
    breaks[nb++] = iv[k].lo;
    breaks[nb++] = iv[k].hi;
  }
  // Crossing candidates (bodies in contact, a bad mesh) swap the nearest inside an interval.
  // Only pairs whose intervals overlap can cross in front of x_i, which skips nearly all.
  int crossings = 0;
  for (int k = 0; k < n; ++k) {
    if (!inside[k]) continue;
    for (int m = k + 1; m < n; ++m) {
      if (!inside[m] || !intervals_overlap(iv[k], iv[m])) continue;
      double theta;
      if (crossing_angle(cands[k], t0[k], t1[k], cands[m], t0[m], t1[m], xi, theta)) {
        if (++crossings > kMaxCrossings) return GhostStatus::too_many_crossings;
        breaks[nb++] = theta;
      }
    }
  }
  std::sort(breaks.begin(), breaks.begin() + nb);

  for (int b = 0; b + 1 < nb; ++b) {
    const double lo = breaks[b], hi = breaks[b + 1];
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    // The ray is drawn only when a second candidate lies across it. Along a straight wall most
    // rays cross one candidate only, and their sines and cosines were most of this loop.
    Vec2 e{0.0, 0.0};
    bool drawn = false;
    int nearest = -1;
    double s_min = 0.0;
    for (int k = 0; k < n; ++k) {
      if (!inside[k] || !interval_contains(iv[k], mid)) continue;
      if (nearest < 0) {
        nearest = k;
        continue;
      }
      if (!drawn) {
        e = unit_at(mid);
        s_min = ray_distance(cands[nearest], xi, e);
        drawn = true;
      }
      const double s = ray_distance(cands[k], xi, e);
      if (s < s_min) nearest = k, s_min = s;
    }
    if (nearest < 0) continue;  // open direction: fluid out to the circle
    if (!out.empty()) {
      VisiblePiece& last = out[out.size() - 1];
      if (last.segment == nearest && last.theta2 == lo) {
        // Only a hidden segment's end lies between: one piece, so no extra subarea cut.
        last.theta2 = hi;
        last.p2 = piece_end(cands[nearest], iv[nearest], xi, hi);
        continue;
      }
    }
    VisiblePiece p;
    p.segment = nearest;
    p.theta1 = lo;
    p.theta2 = hi;
    p.p1 = piece_end(cands[nearest], iv[nearest], xi, lo);
    p.p2 = piece_end(cands[nearest], iv[nearest], xi, hi);
    (void)out.push(p);  // cannot fail: at most one piece per sub-interval
  }
  // A segment straddling the cut was split there; join it so it is one piece, kept last so
  // the list stays sorted by theta1.
  if (out.size() >= 2) {
    const VisiblePiece& first = out[0];
    VisiblePiece& last = out[out.size() - 1];
    if (first.segment == last.segment && first.theta1 == -pi && last.theta2 == pi) {
      last.theta2 = first.theta2 + 2.0 * pi;
      last.p2 = first.p2;
      for (int k = 1; k < out.size(); ++k) out[k - 1] = out[k];
      out.resize_down(out.size() - 1);
    }
  }
  for (VisiblePiece& p : out) {
    p.p1_on_circle = on_circle(p.p1, xi, R);
    p.p2_on_circle = on_circle(p.p2, xi, R);
  }
  return GhostStatus::ok;
}

}  // namespace ghostfsi::kernels
