// Ghost geometry, piece by piece: the normal convention, the candidate test (19), clipping,
// the arch formulas behind (21), the subdivision of Fig. 4 and its capacity proof, the
// failure modes, and the bounded Takeda velocity (25).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ghost_reference.hpp"
#include "ghostfsi/kernels/ghost_particles.hpp"

namespace {

using namespace ghostfsi::kernels;
using ghost_test::kPi;
using ghost_test::polyline;

GhostSegment seg(Vec2 a, Vec2 b) {
  return {a, b, {0.0, 0.0}, {0.0, 0.0}, 0};
}

TEST(GhostNormal, CounterClockwiseBodyHasOutwardNormals) {
  // Unit square body, counter-clockwise: every normal points away from its centre.
  const auto body = polyline({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0, true);
  for (const auto& s : body) {
    const Vec2 n = fluid_normal(s);
    const Vec2 mid = 0.5 * (s.a + s.b);
    EXPECT_GT(dot(n, mid - Vec2{0.5, 0.5}), 0.0);
    EXPECT_NEAR(norm(n), 1.0, 1e-15);
  }
  EXPECT_DOUBLE_EQ(fluid_normal(body[0]).y, -1.0);  // bottom edge, left to right: down
}

TEST(GhostNormal, ClockwiseTankHasInwardNormals) {
  const auto tank = polyline({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 0, true);
  for (const auto& s : tank) {
    const Vec2 mid = 0.5 * (s.a + s.b);
    EXPECT_LT(dot(fluid_normal(s), mid - Vec2{0.5, 0.5}), 0.0);
  }
}

TEST(GhostCandidate, FacingAndCuttingTheCircle) {
  const double R = 1.0;
  const GhostSegment floor = seg({2, 0}, {-2, 0});  // normal +y
  EXPECT_TRUE(is_candidate(floor, {0, 0.5}, R));
  EXPECT_FALSE(is_candidate(floor, {0, -0.5}, R));  // behind it
  EXPECT_FALSE(is_candidate(floor, {0, 1.0}, R));   // touches the circle only
  EXPECT_FALSE(is_candidate(floor, {0, 0.0}, R));   // on its line: not in front
  EXPECT_TRUE(is_candidate(floor, {0, 1e-12}, R));
  // Its line is close but the segment itself is out of reach: distance to the segment counts.
  const GhostSegment shortseg = seg({3, 0}, {2, 0});
  EXPECT_FALSE(is_candidate(shortseg, {0, 0.1}, R));
  EXPECT_TRUE(is_candidate(shortseg, {1.5, 0.1}, R));
}

TEST(GhostCandidate, SelectReportsOverflowInsteadOfTruncating) {
  std::vector<GhostSegment> many;
  for (int k = 0; k < kMaxCandidates + 1; ++k) {
    const double x0 = -0.9 + 1.8 * k / (kMaxCandidates + 1);
    const double x1 = -0.9 + 1.8 * (k + 1) / (kMaxCandidates + 1);
    many.push_back({{x1, 0}, {x0, 0}, {0, 0}, {0, 0}, k});
  }
  CandidateList c;
  EXPECT_EQ(select_candidates(many.data(), kMaxCandidates, {0, 0.3}, 1.0, c), GhostStatus::ok);
  EXPECT_EQ(c.size(), kMaxCandidates);
  EXPECT_EQ(select_candidates(many.data(), kMaxCandidates + 1, {0, 0.3}, 1.0, c),
            GhostStatus::too_many_candidates);
}

TEST(GhostVisibility, ClipToDiscEndsOnTheCircle) {
  const GhostSegment floor = seg({2, -0.6}, {-2, -0.6});
  double t0, t1;
  ASSERT_TRUE(clip_to_disc(floor, {0, 0}, 1.0, t0, t1));
  const Vec2 d = floor.b - floor.a;
  EXPECT_NEAR(norm(floor.a + t0 * d), 1.0, 1e-15);
  EXPECT_NEAR(norm(floor.a + t1 * d), 1.0, 1e-15);
  EXPECT_FALSE(clip_to_disc(seg({2, -1.0}, {-2, -1.0}), {0, 0}, 1.0, t0, t1));
  // Fully inside: unclipped, the nodes themselves.
  ASSERT_TRUE(clip_to_disc(seg({0.3, -0.5}, {-0.2, -0.5}), {0, 0}, 1.0, t0, t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 1.0);
}

TEST(GhostVisibility, PieceIsCounterClockwiseAndOnCircleFlagsFollowTheClip) {
  CandidateList c;
  ASSERT_TRUE(c.push(seg({0.5, -0.5}, {-3, -0.5})));  // B end clipped by the circle
  PieceList p;
  ASSERT_EQ(visible_pieces(c, {0, 0}, 1.0, p), GhostStatus::ok);
  ASSERT_EQ(p.size(), 1);
  EXPECT_LT(p[0].theta1, p[0].theta2);
  EXPECT_TRUE(p[0].p1_on_circle);   // B side, clipped
  EXPECT_FALSE(p[0].p2_on_circle);  // node A inside the disc
  EXPECT_EQ(p[0].p2.x, 0.5);
  EXPECT_EQ(p[0].p2.y, -0.5);
}

// n segments through one point in front of the particle, all facing it: n(n-1)/2 crossings.
CandidateList star(int n) {
  CandidateList c;
  for (int k = 0; k < n; ++k) {
    const double a = -1.0 + 2.0 * k / (n - 1);  // directions within +-57 degrees of -x
    const Vec2 u{-std::cos(a), -std::sin(a)};
    EXPECT_TRUE(c.push(seg(Vec2{0.1, -0.6} - 0.5 * u, Vec2{0.1, -0.6} + 0.5 * u)));
  }
  return c;
}

TEST(GhostVisibility, CrossingSegmentsAreResolvedAndTooManyReported) {
  PieceList p;
  CandidateList ok = star(8);  // 28 crossings
  for (const auto& s : ok) ASSERT_TRUE(is_candidate(s, {0, 0}, 1.0));
  ASSERT_EQ(visible_pieces(ok, {0, 0}, 1.0, p), GhostStatus::ok);
  // Nearest first: the pieces change segment at the common point, so more pieces than
  // segments would give without crossings, and they stay disjoint and sorted.
  for (int k = 1; k < p.size(); ++k) EXPECT_LE(p[k - 1].theta2, p[k].theta1);
  EXPECT_EQ(visible_pieces(star(9), {0, 0}, 1.0, p), GhostStatus::too_many_crossings);
  FixedList<Ghost, 64> g;
  EXPECT_EQ(make_ghosts({0, 0}, 1.0, 0.1, star(9), g).status, GhostStatus::too_many_crossings);
}

TEST(GhostArch, AreaAndCentroidMatchQuadrature) {
  const double R = 1.7;
  for (double phi : {1e-3, 0.01, 0.3, 1.0, 2.0, 3.0, kPi}) {
    // Arch symmetric about +x: the chord at x = R cos(phi/2); integrate strips in x.
    const double x0 = R * std::cos(0.5 * phi);
    const int n = 200000;
    double a = 0.0, mx = 0.0;
    for (int k = 0; k < n; ++k) {
      const double x = x0 + (R - x0) * (k + 0.5) / n;
      const double hgt = 2.0 * std::sqrt(std::fmax(0.0, R * R - x * x));
      a += hgt * (R - x0) / n;
      mx += x * hgt * (R - x0) / n;
    }
    EXPECT_NEAR(arch_area(R, phi) / a, 1.0, 1e-6) << phi;
    EXPECT_NEAR(arch_centroid_distance(R, phi) / (mx / a), 1.0, 1e-6) << phi;
    const Vec2 c = arch_centroid({1, 2}, R, 0.25, phi);
    const Vec2 e = unit_at(0.25 + 0.5 * phi);
    EXPECT_NEAR(cross(e, c - Vec2{1, 2}), 0.0, 1e-14);  // on the bisector
  }
}

TEST(GhostArch, SmallOpeningsHaveNoCancellation) {
  // Series and direct difference agree where the direct one is accurate (phi near 1), and
  // the series holds phi^3/6 (1 - phi^2/20) for small openings, where the direct one cannot.
  EXPECT_NEAR(phi_minus_sin(0.9999999) / (0.9999999 - std::sin(0.9999999)), 1.0, 1e-15);
  EXPECT_NEAR(phi_minus_sin(1.0) / (1.0 - std::sin(1.0)), 1.0, 1e-15);
  for (double phi : {1e-8, 1e-6, 1e-4, 1e-2, 0.3}) {
    const double p2 = phi * phi;
    const double series = phi * p2 / 6.0 * (1.0 - p2 / 20.0 + p2 * p2 / 840.0);
    EXPECT_NEAR(phi_minus_sin(phi) / series, 1.0, 1e-15 + std::pow(phi, 6) / 50000.0) << phi;
    const double d = arch_centroid_distance(1.0, phi);
    EXPECT_LE(d, 1.0);
    EXPECT_GT(d, 1.0 - phi * phi);
  }
  EXPECT_NEAR(chord_triangle_area(1.0, 1e-5), 0.5 * std::pow(1e-5, 3) / 8.0, 1e-27);
}

TEST(GhostSubdivision, ChildrenAreAtMostThreeQuartersAndConserveArea) {
  const double R = 2.0;
  double worst_tri = 0.0, worst_arch = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const double phi = kPi * k / 2000.0;
    Subarea a1, a2, t;
    split_arch(make_arch({0, 0}, R, -0.3, phi), {0, 0}, R, a1, a2, t);
    const double parent = arch_area(R, phi);
    worst_tri = std::fmax(worst_tri, t.area / parent);
    worst_arch = std::fmax(worst_arch, a1.area / parent);
    EXPECT_GE(a1.area / parent, 0.125);  // used by ghost_count_bound()
    EXPECT_GE(t.area / parent, 2.0 / kPi - 1e-12);
    EXPECT_NEAR((a1.area + a2.area + t.area) / parent, 1.0, 1e-14);
    // The vertex form cancels for flat triangles (eps / phi^2); the closed form does not.
    EXPECT_NEAR(t.area / triangle_area(t.a, t.b, t.c), 1.0, 1e-14 + 1e-15 / (phi * phi));
  }
  EXPECT_LE(worst_tri, kMaxChildAreaFraction);
  EXPECT_LE(worst_arch, 0.19);
  EXPECT_GT(worst_tri, 0.749);  // the bound is tight as phi -> 0

  Subarea c1, c2;
  const Subarea tri = make_triangle({0, 0}, {4, 0}, {1, 1});
  split_triangle(tri, {0.0, 0.0}, c1, c2);
  EXPECT_NEAR(triangle_area(c1.a, c1.b, c1.c), 1.0, 1e-15);
  EXPECT_NEAR(triangle_area(c2.a, c2.b, c2.c), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(c1.b.x, 2.0);  // midpoint of the longest edge (0,0)-(4,0)
}

TEST(GhostSubdivision, EveryShapeBelowCriticalAreaAndAreaKept) {
  const double R = 2.6, a_cr = 0.1;
  RootList roots;
  ASSERT_TRUE(roots.push(make_triangle({0.3, -1.0}, {-0.7, -1.1}, {-1.5, -2.0})));
  ASSERT_TRUE(roots.push(make_arch({0, 0}, R, -2.5, 2.2)));
  double total = 0.0;
  int n = 0;
  auto emit = [&](const Subarea& s) {
    EXPECT_LE(s.area, a_cr);
    EXPECT_GT(s.area, 0.0);
    total += s.area;
    ++n;
    return true;
  };
  ASSERT_EQ(subdivide(roots, {0, 0}, R, a_cr, emit), GhostStatus::ok);
  EXPECT_NEAR(total / (roots[0].area + roots[1].area), 1.0, 1e-13);
  EXPECT_LE(n, ghost_count_bound(R, a_cr, 1));
}

// The regime the capacity is proven for, at its extreme: dx = h/2 (R = 4 dx), ratio 0.01,
// a particle touching the wall so its one piece is a full half disc.
TEST(GhostSubdivision, StackCapacitySufficesForTheProvenRegime) {
  const double dx = 1.0, R = 4.0 * dx, a_cr = critical_area(dx * dx, 0.01);
  const double half_disc = 0.5 * kPi * R * R;
  const int depth = subdivision_depth_bound(half_disc, a_cr);
  EXPECT_EQ(depth, 28);
  EXPECT_LE(subdivision_stack_bound(depth), kSubdivisionStack);

  CandidateList c;
  ASSERT_TRUE(c.push(seg({10, 0}, {-10, 0})));
  std::vector<Ghost> buf(static_cast<std::size_t>(ghost_count_bound(R, a_cr, 1)));
  GhostSink sink{buf.data(), static_cast<int>(buf.size()), 0};
  const GhostResult r = make_ghosts({0, 1e-12}, R, a_cr, c, sink);
  ASSERT_EQ(r.status, GhostStatus::ok);
  EXPECT_LE(r.max_stack, subdivision_stack_bound(depth));
  double total = 0.0;
  for (int k = 0; k < sink.size; ++k) total += buf[k].vol;
  EXPECT_NEAR(total / half_disc, 1.0, 1e-9);
  std::printf(
      "[ghost] extreme regime (R = 4 dx, ratio 0.01, half disc): %d ghosts, stack %d of %d\n",
      sink.size, r.max_stack, kSubdivisionStack);
}

TEST(GhostSubdivision, FailsLoudlyPastItsCapacity) {
  CandidateList c;
  ASSERT_TRUE(c.push(seg({10, 0}, {-10, 0})));
  std::vector<Ghost> big(1000);
  GhostSink sink{big.data(), static_cast<int>(big.size()), 0};
  // A critical area far below the proven regime needs a deeper stack than there is.
  EXPECT_EQ(make_ghosts({0, 0.5}, 2.6, 1e-30, c, sink).status,
            GhostStatus::subdivision_stack_overflow);
  FixedList<Ghost, 8> few;
  EXPECT_EQ(make_ghosts({0, 0.5}, 2.6, 0.1, c, few).status, GhostStatus::too_many_ghosts);
  EXPECT_EQ(few.size(), 8);
}

TEST(GhostParticle, GhostsLieBeyondTheirSegmentWithFootPoints) {
  CandidateList c;
  ASSERT_TRUE(c.push({{1.0, 0}, {-1.0, 0}, {0, 0}, {0, 0}, 7}));
  FixedList<Ghost, 2048> g;
  ASSERT_EQ(make_ghosts({0.2, 0.5}, 2.6, 0.1, c, g).status, GhostStatus::ok);
  ASSERT_GT(g.size(), 0);
  for (const Ghost& k : g) {
    EXPECT_EQ(k.segment, 0);
    EXPECT_NEAR(k.d2, -k.x.y, 1e-15);  // wall y = 0, ghosts below it
    const double t_expected = std::fmin(1.0, std::fmax(0.0, (1.0 - k.x.x) / 2.0));
    EXPECT_NEAR(k.t_foot, t_expected, 1e-15);
  }
}

TEST(GhostVelocity, TakedaRuleAndItsBound) {
  const Vec2 vi{1.0, 0.5}, vm{0.2, -0.1};
  // Inside the bound: exactly (25).
  const Vec2 v = takeda_no_slip_velocity(vi, vm, 1.0, 0.3);
  EXPECT_DOUBLE_EQ(v.x, (vm.x - vi.x) * 0.3 + vm.x);
  EXPECT_DOUBLE_EQ(v.y, (vm.y - vi.y) * 0.3 + vm.y);
  // Past it: the ratio d2/d1 is held at beta_max - 1, i.e. v_i - v_k = beta_max (v_i - v_M).
  const Vec2 b = takeda_no_slip_velocity(vi, vm, 0.1, 2.0);
  EXPECT_NEAR(vi.x - b.x, kTakedaBetaMax * (vi.x - vm.x), 1e-15);
  EXPECT_NEAR(vi.y - b.y, kTakedaBetaMax * (vi.y - vm.y), 1e-15);
  // A wall moving with the fluid gives the wall velocity whatever the distances.
  const Vec2 same = takeda_no_slip_velocity(vm, vm, 0.01, 5.0);
  EXPECT_EQ(same.x, vm.x);
  EXPECT_EQ(same.y, vm.y);
}

TEST(GhostVelocity, ParticleTouchingTheWallStaysFinite) {
  const Vec2 vi{3.0, -2.0}, vm{0.0, 0.0};
  for (double d1 : {0.0, 1e-300, 1e-12}) {
    for (double d2 : {0.0, 1e-3, 2.6}) {
      const Vec2 v = takeda_no_slip_velocity(vi, vm, d1, d2);
      ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y)) << d1 << " " << d2;
      EXPECT_LE(norm(v - vm), (kTakedaBetaMax - 1.0) * norm(vi - vm) + 1e-15);
    }
  }
  // The wall velocity at the foot point, linear between the nodes.
  const GhostSegment s{{0, 0}, {1, 0}, {1.0, 0.0}, {3.0, 2.0}, 0};
  EXPECT_DOUBLE_EQ(wall_velocity_at(s, 0.25).x, 1.5);
  EXPECT_DOUBLE_EQ(wall_velocity_at(s, 0.25).y, 0.5);
}

}  // namespace
