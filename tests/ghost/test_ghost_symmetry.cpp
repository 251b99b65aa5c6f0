// Mirror symmetry of the ghost construction: a mirrored scene gets mirrored ghosts, and a
// particle above a straight wall gets ghosts whose kernel gradient has no component along the
// wall. Where a scene's symmetry makes two diagonals or two edges equal, round-off used to pick
// one of them (ghost_subareas.hpp, kTieTolerance; GHOST_NOTES.md, "Ties").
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

struct KernelSums {
  double m0 = 0.0, gx = 0.0, gy = 0.0;  // sum VOL W and sum VOL grad_i W
  double scale = 0.0;                   // sum VOL |grad_i W|, for relative errors
};

KernelSums sums_of(const std::vector<GhostSegment>& segs, Vec2 xi, double a_cr) {
  const CubicSpline k(0.5 * kR);
  KernelSums s;
  for (const Ghost& g : ghosts_for(segs, xi, kR, a_cr).ghosts) {
    const Vec2 r = xi - g.x;
    const double d = norm(r);
    const double f = k.f(d, 1.0 / d) * g.vol;
    s.m0 += k.w(d) * g.vol;
    s.gx += r.x * f;
    s.gy += r.y * f;
    s.scale += d * std::fabs(f);
  }
  return s;
}

// x -> -x, with each segment reversed so that its fluid stays on its right.
std::vector<GhostSegment> mirrored(std::vector<GhostSegment> segs) {
  for (auto& s : segs) {
    const Vec2 a{-s.b.x, s.b.y}, b{-s.a.x, s.a.y};
    s.a = a;
    s.b = b;
  }
  return segs;
}

TEST(GhostSymmetry, MirroredScenesGetMirroredGhosts) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0), angle(-kPi, kPi);
  double worst = 0.0;
  int scenes = 0;
  for (int n = 0; n < 60; ++n) {
    std::vector<GhostSegment> segs;
    if (n % 3 == 0) {  // a wall cut at random, turned
      segs = rotated(random_wall(kL, 0.3, 3.0, rng), angle(rng));
    } else if (n % 3 == 1) {  // a concave corner
      segs = rotated(polyline({{kL, 0.0}, {0.0, 0.0}, {0.0, kL}}), angle(rng));
    } else {  // a V-notch of 60 degrees
      const Vec2 e = rotate({kL, 0.0}, kPi / 3.0);
      segs = rotated(polyline({{kL, 0.0}, {0.0, 0.0}, e}), angle(rng));
    }
    const Vec2 xi{0.9 * kR * u(rng), 0.9 * kR * u(rng)};
    CandidateList probe;
    if (select_candidates(segs.data(), static_cast<int>(segs.size()), xi, kR, probe) !=
            GhostStatus::ok ||
        probe.empty())
      continue;
    for (double a_cr : {0.1, 0.01}) {
      const KernelSums s = sums_of(segs, xi, a_cr);
      const KernelSums m = sums_of(mirrored(segs), {-xi.x, xi.y}, a_cr);
      const double e = std::fmax(std::fabs(m.gx + s.gx), std::fabs(m.gy - s.gy)) / s.scale;
      EXPECT_LT(e, 1e-12) << n;
      EXPECT_NEAR(m.m0, s.m0, 1e-12 * s.m0) << n;
      worst = std::fmax(worst, e);
    }
    ++scenes;
  }
  EXPECT_GT(scenes, 30);
  std::printf("[ghost] %d mirrored scenes: worst |grad W sum - mirror| %.2e of sum |grad W|\n",
              scenes, worst);
}

// The particle above the middle of one long segment sees a symmetric trapezoid, whose
// diagonals are equal: cut along one of them, every particle along a wall leaned the same way.
TEST(GhostSymmetry, StraightWallGivesNoKernelGradientAlongIt) {
  double worst = 0.0;
  for (double angle : {0.0, kPi / 6.0, -0.5 * kPi, kPi, 2.5}) {
    const auto wall = rotated(polyline({{kL, 0.0}, {-kL, 0.0}}), angle);
    const Vec2 t = rotate({1.0, 0.0}, angle);
    for (int i = 1; i <= 51; ++i) {  // d = 0.05 ... 2.55 < R
      const double d = 0.05 * i;
      for (double a_cr : {0.1, 0.03, 0.01}) {
        const KernelSums s = sums_of(wall, rotate({0.0, d}, angle), a_cr);
        if (s.scale == 0.0) continue;  // d within round-off of R: slivers where W vanishes
        const double along = std::fabs(s.gx * t.x + s.gy * t.y) / s.scale;
        EXPECT_LT(along, 1e-12) << angle << " " << d << " " << a_cr;
        worst = std::fmax(worst, along);
      }
    }
  }
  std::printf("[ghost] straight wall: worst kernel gradient along it %.2e of sum |grad W|\n",
              worst);
}

}  // namespace
