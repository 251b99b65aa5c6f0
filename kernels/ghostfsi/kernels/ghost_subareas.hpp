// The subarea of a visible piece and its subdivision into ghost-sized shapes (section 5.2,
// Figs. 3-4). The subarea of piece P1P2 at angles theta1, theta2 is the part of the support
// disc beyond the piece inside the cone from x_i through P1 and P2: the quadrilateral
// P1 P2 Q2 Q1 with Q = x_i + R e(theta), cut into two triangles (one when an end lies on the
// circle; four, along both diagonals, when they are equal), plus the arch between the chord Q1Q2
// and the arc. Summed over the pieces this is sector minus triangle x_i P1 P2, so the subareas tile
// the blocked part of the disc.
//
// Subdivision stack capacity, and why it suffices. Every child is at most 3/4 of its
// parent's area: a triangle halves at the midpoint of its longest edge; an arch of opening
// phi gives two arches of phi/2 (each below 0.19 of it) and the chord triangle Q1 Qm Q2,
// whose share (2 sin(phi/2) - sin phi) / (phi - sin phi) falls from 3/4 at phi -> 0 to 2/pi
// at phi = pi (both checked in tests/ghost). A piece spans less than pi, so each root shape
// is smaller than the half disc pi R^2 / 2. A shape at depth k has area <= (3/4)^k A_root and
// exists only if its parent, at most (3/4)^(k-1) A_root, exceeded A_cr; hence the depth is at
// most D = floor(log(A_root / A_cr) / log(4/3)) + 1. The depth-first stack holds at most the
// 4 remaining roots (of kMaxRoots), 2 pending siblings per level above the deepest and the 3
// children just pushed: 2 D + 5 entries. For R = 2h with dx >= h/2 (R <= 4 dx) and
// A_cr >= 0.01 dx^2, A_root / A_cr <= 8 pi / 0.01 = 2513, D <= 28 and the stack needs <= 61
// of its 64 entries.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "ghostfsi/kernels/ghost_geometry.hpp"
#include "ghostfsi/kernels/ghost_visibility.hpp"

namespace ghostfsi::kernels {

enum class ShapeKind : std::uint8_t { triangle, arch };

// A fundamental shape (Fig. 3): triangle a b c, or the arch (circular segment) of the
// particle's support circle from angle theta1 over the opening phi, whose chord ends
// Q1 = x_i + R e(theta1), Q2 = x_i + R e(theta1 + phi) are kept in a and b so that a split
// computes only its middle point. area is kept because the arch's closed forms are more
// accurate than re-deriving it from vertices. An arch has no third vertex; c.x holds its
// sin(phi / 2) instead (sin_half()), which its split and its centroid both need and its
// parent's split already took.
struct Subarea {
  ShapeKind kind;
  Vec2 a, b, c;
  double theta1, phi;
  double area;
  [[nodiscard]] double sin_half() const { return c.x; }
};

inline constexpr int kSubdivisionStack = 64;
// Shapes of one piece: the arch and up to four triangles of the quadrilateral.
inline constexpr int kMaxRoots = 5;
using RootList = FixedList<Subarea, kMaxRoots>;
inline constexpr double kMaxChildAreaFraction = 0.75;

// Depth and stack use that the subdivision of one root of area a_root can reach (see top).
inline int subdivision_depth_bound(double a_root, double a_cr) {
  if (a_root <= a_cr) return 0;
  return static_cast<int>(std::floor(std::log(a_root / a_cr) / std::log(1.0 / 0.75))) + 1;
}
inline int subdivision_stack_bound(int depth) {
  return 2 * depth + kMaxRoots;
}

// Relative difference of two squared lengths below which they count as equal. A scene with a
// mirror symmetry (a particle above a straight wall) makes diagonals and edges equal exactly,
// and round-off would then pick one of them: the same one for every particle along the wall,
// so that their ghosts all lean the same way and push the fluid along it (GHOST_NOTES.md,
// "Ties"). Such ties are decided by the geometry instead.
inline constexpr double kTieTolerance = 1e-9;
inline bool nearly_equal(double a2, double b2) {
  return std::fabs(a2 - b2) <= kTieTolerance * (a2 + b2);
}

inline double triangle_area(Vec2 a, Vec2 b, Vec2 c) {
  return 0.5 * std::fabs(cross(b - a, c - a));
}

// phi - sin(phi) without the cancellation of small openings: the direct difference loses
// about 6 eps / phi^2 of itself, so below phi = 1 the Taylor series is summed instead (to
// phi^17; the first term left out is below 5e-17 of the sum there).
inline double phi_minus_sin(double phi) {
  if (phi < 1.0) {
    const double p2 = phi * phi;
    double s = 1.0 / 355687428096000.0;  // 1/17!, innermost of Horner's scheme
    s = 1.0 / 1307674368000.0 - p2 * s;  // 1/15!
    s = 1.0 / 6227020800.0 - p2 * s;     // 1/13!
    s = 1.0 / 39916800.0 - p2 * s;       // 1/11!
    s = 1.0 / 362880.0 - p2 * s;         // 1/9!
    s = 1.0 / 5040.0 - p2 * s;           // 1/7!
    s = 1.0 / 120.0 - p2 * s;            // 1/5!
    s = 1.0 / 6.0 - p2 * s;              // 1/3!
    return phi * p2 * s;
  }
  return phi - std::sin(phi);
}

// Circular segment between chord and arc of opening phi.
inline double arch_area(double R, double phi) {
  return 0.5 * R * R * phi_minus_sin(phi);
}

// Chord triangle Q1 Qm Q2 of an arch of opening phi: R^2/2 (2 sin(phi/2) - sin phi),
// written without cancellation as R^2 sin(phi/2) 2 sin^2(phi/4), given both sines.
inline double chord_triangle_area(double R, double sin_half, double sin_quarter) {
  return R * R * sin_half * 2.0 * sin_quarter * sin_quarter;
}
inline double chord_triangle_area(double R, double phi) {
  return chord_triangle_area(R, std::sin(0.5 * phi), std::sin(0.25 * phi));
}

inline Subarea make_triangle(Vec2 a, Vec2 b, Vec2 c) {
  return {ShapeKind::triangle, a, b, c, 0.0, 0.0, triangle_area(a, b, c)};
}

inline Subarea make_arch(double R, double theta1, double phi, Vec2 q1, Vec2 q2, double sin_half) {
  return {ShapeKind::arch, q1, q2, {sin_half, 0.0}, theta1, phi, arch_area(R, phi)};
}
inline Subarea make_arch(double R, double theta1, double phi, Vec2 q1, Vec2 q2) {
  return make_arch(R, theta1, phi, q1, q2, std::sin(0.5 * phi));
}

inline Subarea make_arch(Vec2 xi, double R, double theta1, double phi) {
  return make_arch(R, theta1, phi, xi + R * unit_at(theta1), xi + R * unit_at(theta1 + phi));
}

// (20)
inline Vec2 triangle_centroid(Vec2 a, Vec2 b, Vec2 c) {
  return {(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
}

// Distance of the circular segment's centroid from the circle centre,
// 4 R sin^3(phi/2) / (3 (phi - sin phi)); tends to R as phi -> 0.
inline double arch_centroid_distance(double R, double phi, double sin_half) {
  const double s = sin_half;
  return 4.0 * R * s * s * s / (3.0 * phi_minus_sin(phi));
}
inline double arch_centroid_distance(double R, double phi) {
  return arch_centroid_distance(R, phi, std::sin(0.5 * phi));
}

// (21): on the bisector of the arch.
inline Vec2 arch_centroid(Vec2 xi, double R, double theta1, double phi, double sin_half) {
  return xi + arch_centroid_distance(R, phi, sin_half) * unit_at(theta1 + 0.5 * phi);
}
inline Vec2 arch_centroid(Vec2 xi, double R, double theta1, double phi) {
  return arch_centroid(xi, R, theta1, phi, std::sin(0.5 * phi));
}

inline Vec2 shape_centroid(const Subarea& s, Vec2 xi, double R) {
  return s.kind == ShapeKind::triangle ? triangle_centroid(s.a, s.b, s.c)
                                       : arch_centroid(xi, R, s.theta1, s.phi, s.sin_half());
}

// The piece's subarea as fundamental shapes: the triangles of the quadrilateral P1 P2 Q2 Q1
// (cut along its shorter diagonal; the one with its P on the circle is empty and left out)
// and the arch. The quadrilateral is convex (it is triangle x_i Q1 Q2 minus x_i P1 P2), so
// either diagonal cuts it into two triangles inside it, and the diagonals cross inside it.
// The last direction asked for, kept: consecutive pieces meet at one angle, so the second
// end of a piece is the first of the next, and its sine and cosine are not taken twice.
struct DirectionMemo {
  double theta = std::numeric_limits<double>::quiet_NaN();
  Vec2 e{0.0, 0.0};
  Vec2 at(double t) {
    if (t != theta) {
      theta = t;
      e = unit_at(t);
    }
    return e;
  }
};

inline void fundamental_shapes(const VisiblePiece& p, Vec2 xi, double R, RootList& out,
                               DirectionMemo& memo) {
  out.clear();
  const double phi = p.theta2 - p.theta1;
  const Vec2 q1 = xi + R * memo.at(p.theta1);
  const Vec2 q2 = xi + R * memo.at(p.theta2);
  const Vec2 p1 = p.p1_on_circle ? q1 : p.p1;
  const Vec2 p2 = p.p2_on_circle ? q2 : p.p2;
  // The quadrilateral P1 P2 Q2 Q1 is cut along its shorter diagonal: a rule that does not
  // depend on the orientation, so a mirrored scene gets mirrored ghosts (a fixed diagonal
  // gave 135 ghosts at a left wall and 121 at the mirror point at a right wall), and the
  // triangles are the less slender pair.
  const double diag_a = norm2(q2 - p1), diag_b = norm2(q1 - p2);
  if (!p.p1_on_circle && !p.p2_on_circle && nearly_equal(diag_a, diag_b)) {
    // Equal diagonals: a trapezoid symmetric about the particle's normal to the wall. Either
    // diagonal would break the symmetry; both cut it into four triangles, mirror images in pairs.
    const Vec2 e = q2 - p1, f = q1 - p2;
    const Vec2 x = p1 + (cross(p2 - p1, f) / cross(e, f)) * e;
    (void)out.push(make_triangle(p1, p2, x));
    (void)out.push(make_triangle(p2, q2, x));
    (void)out.push(make_triangle(q2, q1, x));
    (void)out.push(make_triangle(q1, p1, x));
  } else if (p.p1_on_circle || p.p2_on_circle || diag_a <= diag_b) {
    if (!p.p2_on_circle) (void)out.push(make_triangle(p1, p.p2, q2));
    if (!p.p1_on_circle) (void)out.push(make_triangle(p1, q2, q1));
  } else {
    (void)out.push(make_triangle(p1, p2, q1));
    (void)out.push(make_triangle(p2, q2, q1));
  }
  (void)out.push(make_arch(R, p.theta1, phi, q1, q2));
}

// Edges of a triangle: 0 = a b, 1 = b c, 2 = c a; the next and the one after, cyclically.
inline constexpr int kNextEdge[3] = {1, 2, 0};
inline constexpr int kPrevEdge[3] = {2, 0, 1};

// The edge to split where edge e ties with another for the longest (see split_triangle). Rare
// enough to be kept out of line, so that the split itself stays small and inlined.
[[gnu::noinline, gnu::cold]] inline int edge_of_tie(const Subarea& t, Vec2 xi, const double len[3],
                                                    int e) {
  const bool tied[3] = {nearly_equal(len[0], len[e]), nearly_equal(len[1], len[e]),
                        nearly_equal(len[2], len[e])};
  const double near[3] = {norm2(0.5 * (t.a + t.b) - xi), norm2(0.5 * (t.b + t.c) - xi),
                          norm2(0.5 * (t.c + t.a) - xi)};
  for (int k = 0; k < 3; ++k) {
    if (tied[k] && near[k] < near[e]) e = k;
  }
  int at_nearest = 0, other = e;
  for (int k = 0; k < 3; ++k) {
    if (tied[k] && nearly_equal(near[k], near[e])) {
      ++at_nearest;
    } else {
      other = k;
    }
  }
  return at_nearest == 2 ? other : e;
}

// Fig. 4(a): two triangles at the midpoint of the longest edge. Where two or three edges are
// longest together (nearly_equal), round-off would pick one, and a mirrored triangle would not be
// split as the mirror of its image (kTieTolerance). The geometry picks instead, by a distance the
// mirror keeps: of the longest edges, the one whose midpoint is nearest x_i, where the kernel is
// steepest. Where two of them are nearest together, the triangle is symmetric about a line through
// x_i, and the third edge is split, along that line, into two mirror images. Any median halves
// the area, so the depth and stack bounds above hold whichever edge it is.
// Inlined always: called out of line, its children went through memory and were read back at
// once, the store-forwarding stall subdivide() avoids (bench_ghost's flat wall took 32 % longer).
[[gnu::always_inline]] inline void split_triangle(const Subarea& t, Vec2 xi, Subarea& c1,
                                                  Subarea& c2) {
  const double len[3] = {norm2(t.b - t.a), norm2(t.c - t.b), norm2(t.a - t.c)};
  int e = 0;
  if (len[1] >= len[0] && len[1] >= len[2]) {
    e = 1;
  } else if (len[2] >= len[0] && len[2] >= len[1]) {
    e = 2;
  }
  const double second =
      len[kNextEdge[e]] > len[kPrevEdge[e]] ? len[kNextEdge[e]] : len[kPrevEdge[e]];
  if (nearly_equal(len[e], second)) e = edge_of_tie(t, xi, len, e);
  Vec2 p = t.a, q = t.b, r = t.c;  // the edge p q split, opposite vertex r
  if (e == 1) {
    p = t.b, q = t.c, r = t.a;
  } else if (e == 2) {
    p = t.c, q = t.a, r = t.b;
  }
  const Vec2 m = 0.5 * (p + q);
  const double half = 0.5 * t.area;
  c1 = {ShapeKind::triangle, p, m, r, 0.0, 0.0, half};
  c2 = {ShapeKind::triangle, m, q, r, 0.0, 0.0, half};
}

// Fig. 4(b): two arches of half the opening and the chord triangle Q1 Qm Q2 between them.
// sin(phi/4) is the children's sin of their half opening (0.25 phi = 0.5 (0.5 phi) exactly).
inline void split_arch(const Subarea& s, Vec2 xi, double R, Subarea& a1, Subarea& a2, Subarea& t) {
  const double half = 0.5 * s.phi;
  const double theta_m = s.theta1 + half;
  const Vec2 qm = xi + R * unit_at(theta_m);
  const double sin_quarter = std::sin(0.25 * s.phi);
  a1 = make_arch(R, s.theta1, half, s.a, qm, sin_quarter);
  a2 = make_arch(R, theta_m, half, qm, s.b, sin_quarter);
  t = {ShapeKind::triangle,
       s.a,
       qm,
       s.b,
       0.0,
       0.0,
       chord_triangle_area(R, s.sin_half(), sin_quarter)};
}

// Splits the roots until every shape is at most a_cr and hands each final shape to
// emit(const Subarea&), which returns false when its output is full. max_stack, if given,
// records the deepest stack use (for the capacity tests).
// Depth first, the first child of a split kept in hand rather than pushed and popped at once:
// the same shapes in the same order, without reading back a shape the moment it was stored
// (a stall of the store-to-load forwarding that was a third of this loop's time).
template <class Emit>
GhostStatus subdivide(const RootList& roots, Vec2 xi, double R, double a_cr, Emit&& emit,
                      int* max_stack = nullptr) {
  FixedList<Subarea, kSubdivisionStack> stack;
  for (int k = roots.size() - 1; k >= 0; --k) (void)stack.push(roots[k]);
  int deepest = stack.size();
  while (!stack.empty()) {
    Subarea s = stack.pop();
    while (s.area > a_cr) {
      // The one in hand counts as a stack entry, as when it was pushed.
      if (stack.size() + 3 > kSubdivisionStack) return GhostStatus::subdivision_stack_overflow;
      if (s.kind == ShapeKind::triangle) {
        Subarea c1, c2;
        split_triangle(s, xi, c1, c2);
        (void)stack.push(c2);
        s = c1;
        if (stack.size() + 1 > deepest) deepest = stack.size() + 1;
      } else {
        Subarea a1, a2, t;
        split_arch(s, xi, R, a1, a2, t);
        (void)stack.push(t);
        (void)stack.push(a2);
        s = a1;
        if (stack.size() + 1 > deepest) deepest = stack.size() + 1;
      }
    }
    if (!emit(s)) return GhostStatus::too_many_ghosts;
  }
  if (max_stack != nullptr && deepest > *max_stack) *max_stack = deepest;
  return GhostStatus::ok;
}

}  // namespace ghostfsi::kernels
