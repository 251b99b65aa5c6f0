// Straight runs (GhostSegment::join): a rigid wall's parallel neighbouring segments make their
// ghosts as one piece. On a straight wall cut at random the ghosts must then be those of the
// uncut wall, each given to the segment under its foot point; corners, other bodies and
// segments without a key must be left exactly as they were.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "ghost_reference.hpp"
#include "ghost_set.hpp"
#include "ghostfsi/kernels/ghost_particles.hpp"

namespace {

using namespace ghostfsi::kernels;
using namespace ghost_test;

// The ghosts and the candidates they index.
std::vector<Ghost> ghosts_of(const std::vector<GhostSegment>& segs, Vec2 xi, double a_cr,
                             CandidateList& cands) {
  GhostSet s = ghosts_for(segs, xi, kR, a_cr);
  cands = s.cands;
  return s.ghosts;
}

std::vector<GhostSegment> with_join(std::vector<GhostSegment> segs, int key) {
  for (auto& s : segs) s.join = key;
  return segs;
}

// Joined, a randomly cut straight wall is one piece, the uncut wall's (to round-off), so its
// subarea is cut into the same shapes. (The ghosts themselves can differ where the
// subdivision meets two edges of equal length, a tie that round-off decides.) Each ghost goes
// to the segment under its foot point.
TEST(GhostStraightRuns, JoinedRandomCutsAreTheUncutWallsPieceWithGhostsOnTheSegmentUnder) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> shift(-3.0, 3.0);
  double worst = 0.0, worst_foot = 0.0;
  int scenes = 0, joined = 0;
  // -pi/2 turns the floor into a wall on the particle's left, seen across the cut at +-pi.
  for (double angle : {0.0, kPi / 6.0, -0.5 * kPi, 0.5 * kPi, kPi, -2.0}) {
    for (double f : {1e-6, 0.05, 0.2, 0.5, 0.8, 0.97}) {
      const Vec2 offset{shift(rng), shift(rng)};
      const auto cut =
          rotated(with_join(random_wall(kL, 0.3 * kDx, 3.0 * kDx, rng), 0), angle, offset);
      const auto whole = rotated(polyline({{kL, 0.0}, {-kL, 0.0}}), angle, offset);
      const Vec2 xi = rotate({0.37, f * kR}, angle) + offset;
      CandidateList cut_cands, whole_cands;
      PieceList cut_pieces, whole_pieces;
      RunList cut_runs, whole_runs;
      const auto g = ghosts_of(cut, xi, 0.1, cut_cands);
      (void)ghosts_of(whole, xi, 0.1, whole_cands);
      ASSERT_EQ(visible_pieces(cut_cands, xi, kR, cut_pieces), GhostStatus::ok);
      ASSERT_EQ(visible_pieces(whole_cands, xi, kR, whole_pieces), GhostStatus::ok);
      straight_runs(cut_pieces, cut_cands, cut_runs);
      straight_runs(whole_pieces, whole_cands, whole_runs);
      ASSERT_EQ(cut_runs.size(), 1) << angle << " " << f;
      ASSERT_EQ(whole_runs.size(), 1);
      const VisiblePiece &a = cut_runs[0].piece, &b = whole_runs[0].piece;
      EXPECT_EQ(cut_runs[0].count, cut_pieces.size());
      EXPECT_NEAR(a.theta1, b.theta1, 1e-13);
      EXPECT_NEAR(a.theta2, b.theta2, 1e-13);
      EXPECT_EQ(a.p1_on_circle, b.p1_on_circle);
      EXPECT_EQ(a.p2_on_circle, b.p2_on_circle);
      worst = std::fmax(worst, std::fmax(norm(a.p1 - b.p1), norm(a.p2 - b.p2)));
      joined += cut_pieces.size() > 1 ? 1 : 0;
      double area = 0.0;
      for (const Ghost& k : g) {
        area += k.vol;
        // The foot point of the ghost on its own segment, unclamped: inside it.
        const GhostSegment& s = cut_cands[k.segment];
        const double t = dot(k.x - s.a, s.b - s.a) / norm2(s.b - s.a);
        const double past = (t < 0.0 ? -t : (t > 1.0 ? t - 1.0 : 0.0)) * norm(s.b - s.a);
        worst_foot = std::fmax(worst_foot, past);
        EXPECT_NEAR(k.t_foot, t, 1e-12);
      }
      const double d = f * kR;
      EXPECT_NEAR(area / (kR * kR * std::acos(d / kR) - d * std::sqrt(kR * kR - d * d)), 1.0,
                  1e-12);
      ++scenes;
    }
  }
  EXPECT_LT(worst, 1e-12 * kR);
  EXPECT_LT(worst_foot, 1e-12 * kR);
  EXPECT_GT(joined, scenes / 2);  // most scenes do cut the wall inside the disc
  std::printf(
      "[ghost] straight runs: %d randomly cut walls (%d with several pieces), worst end point "
      "off the uncut wall's %.2e R, worst foot past its segment %.2e R\n",
      scenes, joined, worst / kR, worst_foot / kR);
}

void expect_same_bits(const std::vector<Ghost>& a, const std::vector<Ghost>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x.x, b[k].x.x);
    EXPECT_EQ(a[k].x.y, b[k].x.y);
    EXPECT_EQ(a[k].vol, b[k].vol);
    EXPECT_EQ(a[k].t_foot, b[k].t_foot);
    EXPECT_EQ(a[k].segment, b[k].segment);
  }
}

TEST(GhostStraightRuns, CornersOtherBodiesAndUnkeyedSegmentsAreLeftAsTheyWere) {
  const Vec2 xi{0.6, 0.9};
  CandidateList c1, c2;
  // A concave corner, one key: the two walls are not parallel.
  const auto corner = polyline({{-kL, 0.0}, {0.0, 0.0}, {0.0, kL}});  // fluid above, right
  const auto corner_ref = ghosts_of(corner, {0.6, 0.9}, 0.1, c1);
  expect_same_bits(ghosts_of(with_join(corner, 3), xi, 0.1, c2), corner_ref);
  // Two parallel neighbours of different bodies.
  auto two = polyline({{kL, 0.0}, {0.4, 0.0}, {-kL, 0.0}});
  const auto two_ref = ghosts_of(two, xi, 0.1, c1);
  two[0].join = 1;
  two[1].join = 2;
  expect_same_bits(ghosts_of(two, xi, 0.1, c2), two_ref);
  // A kink of 1e-6 rad is a mesh's, not round-off: not joined.
  auto kinked = polyline({{kL, 0.0}, {0.4, 0.0}, {-kL, -1e-6 * (kL + 0.4)}});
  const auto kinked_ref = ghosts_of(kinked, xi, 0.1, c1);
  expect_same_bits(ghosts_of(with_join(kinked, 0), xi, 0.1, c2), kinked_ref);
}

// What joining is for: beside a wall cut at random the ghosts' sum VOL dW/dx changes with where
// the particle sits among the nodes; joined, it is the uncut wall's, which does not depend on x.
TEST(GhostStraightRuns, KernelGradientAlongTheWallNoLongerDependsOnTheNodes) {
  const CubicSpline k(kR / 2.0);
  std::mt19937_64 rng(5);
  const auto cut = random_wall(kL, 0.3 * kDx, 3.0 * kDx, rng);
  const auto whole = polyline({{kL, 0.0}, {-kL, 0.0}});
  auto sum_along = [&](const std::vector<GhostSegment>& wall, Vec2 xi) {
    CandidateList cands;
    double gx = 0.0;
    for (const Ghost& g : ghosts_of(wall, xi, 0.1, cands)) {
      const Vec2 r = xi - g.x;
      gx += g.vol * r.x * k.f(norm(r), 1.0 / norm(r));
    }
    return gx;
  };
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int i = -50; i <= 50; ++i) {
    const Vec2 xi{0.01 * i, 0.5 * kDx};
    const double gx[3] = {sum_along(cut, xi), sum_along(with_join(cut, 0), xi),
                          sum_along(whole, xi)};
    for (int m = 0; m < 3; ++m) lo[m] = std::fmin(lo[m], gx[m]), hi[m] = std::fmax(hi[m], gx[m]);
  }
  const double spread_cut = hi[0] - lo[0], spread_joined = hi[1] - lo[1],
               spread_whole = hi[2] - lo[2];
  std::printf(
      "[ghost] sum VOL dW/dx beside a wall at 0.5 dx, range over x: %.3e cut at random, %.3e "
      "joined, %.3e uncut (1/m)\n",
      spread_cut, spread_joined, spread_whole);
  EXPECT_LE(spread_joined, spread_whole + 1e-12);
  EXPECT_GT(spread_cut, 10.0 * (spread_whole + 1e-12));
}

}  // namespace
