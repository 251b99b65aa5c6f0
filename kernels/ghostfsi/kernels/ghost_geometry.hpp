// Shared pieces of the ghost particle method of Long et al. (2017), sections 5-6: 2-D
// vectors, a fixed-capacity list, the boundary segment with its fluid-side normal, the
// candidate test (19) and the status codes every step returns.
//
// Everything here runs for every near-wall fluid particle every step, so nothing allocates
// on the heap, recurses or calls virtually: lists are std::array with a stated capacity and
// a push that reports overflow instead of truncating.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace ghostfsi::kernels {

struct Vec2 {
  double x, y;
};

inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
// z-component of a x b: positive when b lies counter-clockwise of a.
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm2(Vec2 a) {
  return dot(a, a);
}
inline double norm(Vec2 a) {
  return std::sqrt(dot(a, a));
}
inline Vec2 unit_at(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

// A list on the stack: capacity N fixed at compile time, push reports a full list so a
// caller can fail loudly. Elements are left uninitialised until pushed (no per-call zeroing).
template <class T, int N>
class FixedList {
 public:
  static constexpr int capacity = N;

  [[nodiscard]] bool push(const T& v) {
    if (size_ == N) return false;
    items_[size_++] = v;
    return true;
  }
  [[nodiscard]] T pop() { return items_[--size_]; }
  void clear() { size_ = 0; }
  void resize_down(int n) { size_ = n; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] bool full() const { return size_ == N; }
  T& operator[](int k) { return items_[k]; }
  const T& operator[](int k) const { return items_[k]; }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }

 private:
  std::array<T, N> items_;
  int size_ = 0;
};

// What a step of the ghost construction reports. Anything but ok means the ghosts of this
// particle are incomplete and must not be used: the caller stops the run with the code.
enum class GhostStatus : std::uint8_t {
  ok = 0,
  too_many_candidates,         // more facing segments cut the disc than kMaxCandidates
  too_many_crossings,          // more crossing candidate pairs than kMaxCrossings
  subdivision_stack_overflow,  // cannot happen for the regime proven in ghost_subareas.hpp
  too_many_ghosts,             // the caller's ghost list is too small for this particle
};

inline const char* to_string(GhostStatus s) {
  switch (s) {
    case GhostStatus::ok:
      return "ok";
    case GhostStatus::too_many_candidates:
      return "too many candidate segments";
    case GhostStatus::too_many_crossings:
      return "too many crossing candidate segments";
    case GhostStatus::subdivision_stack_overflow:
      return "subdivision stack overflow";
    case GhostStatus::too_many_ghosts:
      return "too many ghost particles";
  }
  return "unknown";
}

// A wetted boundary segment A -> B with the velocities of its end nodes.
//
// Normal convention: the fluid lies on the RIGHT of A -> B, n = right-hand normal
// (t_y, -t_x) / |t| of t = B - A. So a solid body whose boundary runs counter-clockwise
// (body on the left) has n pointing out of the body into the fluid, and the walls of a
// tank holding the fluid run clockwise around the fluid.
//
// id is the caller's own segment number (FEM edge, global index); the ghost method never
// reads it and hands it back so forces can go to the right nodes (27).
//
// join >= 0 marks a segment whose straight runs may be integrated as one piece: neighbours
// with the same key that share a node and are parallel (on_one_straight_run) get their ghosts
// from the run's subarea, each ghost going to the segment under its foot point. The subareas
// tile the same region either way; what changes is that the quadrature no longer cuts the
// region at every node, whose error a particle sliding along the wall feels as a force that
// changes with its position relative to the nodes (GHOST_NOTES.md, "Straight runs"). -1: never.
struct GhostSegment {
  Vec2 a, b;
  Vec2 va, vb;
  std::int32_t id;
  std::int32_t join = -1;
};

inline Vec2 fluid_normal(const GhostSegment& s) {
  const Vec2 t = s.b - s.a;
  const double inv = 1.0 / norm(t);
  return {t.y * inv, -t.x * inv};
}

// Relative sine of the angle between two segments taken as parallel: far below any mesh's
// intended kink, far above the round-off of nodes placed along one line.
inline constexpr double kParallelTolerance = 1e-9;

// s and q lie on one straight run: the same non-negative join key, a node in common (exactly:
// a mesh's segments read their nodes from one array) with q following s or s following q,
// and parallel to kParallelTolerance.
inline bool on_one_straight_run(const GhostSegment& s, const GhostSegment& q) {
  if (s.join < 0 || s.join != q.join) return false;
  const bool shared = (s.b.x == q.a.x && s.b.y == q.a.y) || (s.a.x == q.b.x && s.a.y == q.b.y);
  if (!shared) return false;
  const Vec2 ds = s.b - s.a, dq = q.b - q.a;
  return dot(ds, dq) > 0.0 && std::fabs(cross(ds, dq)) <= kParallelTolerance * norm(ds) * norm(dq);
}

// Signed distance of x from the segment's line, positive on the fluid side: d1 of (25).
inline double signed_distance_to_line(const GhostSegment& s, Vec2 x) {
  return dot(fluid_normal(s), x - s.a);
}

// Distance from x to the closed segment (not its line).
inline double distance_to_segment(const GhostSegment& s, Vec2 x) {
  const Vec2 d = s.b - s.a;
  double t = dot(x - s.a, d) / norm2(d);
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return norm(x - (s.a + t * d));
}

// (19) with the support test: the segment cuts the support circle of radius R around x_i
// and faces the particle, n_s . (x_i - midpoint) > 0. A particle exactly on the segment's
// line is not in front of it and gets no ghosts from it.
inline bool is_candidate(const GhostSegment& s, Vec2 xi, double R) {
  const Vec2 mid = 0.5 * (s.a + s.b);
  return dot(fluid_normal(s), xi - mid) > 0.0 && distance_to_segment(s, xi) < R;
}

// Room for the facing segments that cut one support disc. A straight chain of segments no
// shorter than l meets the disc in a chord of at most 2R, so it gives at most 2R/l + 2
// candidates, and a corner (two chains) twice that: for h <= 1.3 dx (R <= 2.6 dx) and
// segments no shorter than dx/2, 12 and 24. More is reported, never truncated.
inline constexpr int kMaxCandidates = 32;

using CandidateList = FixedList<GhostSegment, kMaxCandidates>;

// Appends every candidate of segs[0..n) for x_i; too_many_candidates if they do not fit.
inline GhostStatus select_candidates(const GhostSegment* segs, int n, Vec2 xi, double R,
                                     CandidateList& out) {
  out.clear();
  for (int k = 0; k < n; ++k) {
    if (!is_candidate(segs[k], xi, R)) continue;
    if (!out.push(segs[k])) return GhostStatus::too_many_candidates;
  }
  return GhostStatus::ok;
}

}  // namespace ghostfsi::kernels
