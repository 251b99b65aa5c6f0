// Mirror particles of the multiple boundary tangent construction on segments: above a flat
// wall they are exactly the reflections of the particle's sources (its neighbours and itself)
// that land in its support; at corners every image has one owner, so the support is not
// filled twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "boundary/mirror_pass.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"

namespace {

using namespace ghostfsi::kernels;
using ghostfsi::boundary::boundary_tangents;
using ghostfsi::boundary::corner_image;
using ghostfsi::boundary::hidden;
using ghostfsi::boundary::keep_visible_candidates;
using ghostfsi::boundary::mirror_image;
using ghostfsi::boundary::MirrorImage;
using ghostfsi::boundary::TangentList;

constexpr double kDx = 0.1;
constexpr double kH = 1.3 * kDx;

// The polyline p0 -> p1 -> ... cut into pieces of length about `len`, fluid on its right.
std::vector<GhostSegment> chain(const std::vector<Vec2>& pts, double len) {
  std::vector<GhostSegment> out;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::lround(norm(pts[k + 1] - pts[k]) / len)));
    for (int q = 0; q < n; ++q) {
      const Vec2 a = pts[k] + (static_cast<double>(q) / n) * (pts[k + 1] - pts[k]);
      const Vec2 b = pts[k] + (static_cast<double>(q + 1) / n) * (pts[k + 1] - pts[k]);
      out.push_back({a, b, {0, 0}, {0, 0}, static_cast<std::int32_t>(out.size())});
    }
  }
  return out;
}

// Lattice sites (p + 1/2, q + 1/2) dx inside `inside`.
template <class Inside>
std::vector<Vec2> lattice(int lo, int hi, Inside inside) {
  std::vector<Vec2> pts;
  for (int q = lo; q < hi; ++q) {
    for (int p = lo; p < hi; ++p) {
      const Vec2 x{(p + 0.5) * kDx, (q + 0.5) * kDx};
      if (inside(x)) pts.push_back(x);
    }
  }
  return pts;
}

struct Mirrors {
  std::vector<MirrorImage> images;
  CandidateList cands;
};

// Every mirror particle of xi from the sources within R (xi among them), as the pass makes them.
Mirrors mirrors_of(Vec2 xi, const std::vector<Vec2>& fluid, const std::vector<GhostSegment>& w) {
  const double R = CubicSpline(kH).support_radius();
  Mirrors m;
  EXPECT_EQ(select_candidates(w.data(), static_cast<int>(w.size()), xi, R, m.cands),
            GhostStatus::ok);
  const ghostfsi::boundary::WallsAround around{w.data(), static_cast<int>(w.size())};
  keep_visible_candidates(around, xi, m.cands);  // as the pass
  TangentList tangents;
  int tangent_of[kMaxCandidates];
  boundary_tangents(m.cands, xi, tangents, tangent_of);
  for (const Vec2& xj : fluid) {
    if (norm2(xj - xi) >= R * R || hidden(around, xi, xj)) continue;  // as the pass
    MirrorImage im;
    for (int t = 0; t < tangents.size(); ++t) {
      if (mirror_image(xi, xj, R * R, m.cands, tangents, tangent_of, t, around, im))
        m.images.push_back(im);
    }
    for (int t1 = 0; t1 < tangents.size(); ++t1) {
      for (int t2 = t1 + 1; t2 < tangents.size(); ++t2) {
        if (corner_image(xi, xj, R * R, m.cands, tangents, tangent_of, t1, t2, around, im))
          m.images.push_back(im);
      }
    }
  }
  return m;
}

bool same_points(std::vector<Vec2> a, std::vector<Vec2> b) {
  auto less = [](Vec2 u, Vec2 v) { return u.x != v.x ? u.x < v.x : u.y < v.y; };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (norm(a[k] - b[k]) > 1e-14) return false;
  }
  return true;
}

TEST(MirrorParticles, FlatWallGivesExactlyTheReflectedNeighbours) {
  // Floor y = 0 from x = 2 to x = -2 (fluid above), in elements of dx; lattice above it.
  const auto floor = chain({{2.0, 0.0}, {-2.0, 0.0}}, kDx);
  const auto fluid = lattice(-15, 15, [](Vec2 x) { return x.y > 0.0; });
  const double R = CubicSpline(kH).support_radius();
  for (int row = 0; row < 3; ++row) {
    const Vec2 xi{0.05, (row + 0.5) * kDx};  // distance d = (row + 1/2) dx from the wall
    const Mirrors m = mirrors_of(xi, fluid, floor);
    TangentList tangents;
    int tangent_of[kMaxCandidates];
    boundary_tangents(m.cands, xi, tangents, tangent_of);
    EXPECT_EQ(tangents.size(), 1) << "one flat wall, one tangent";
    std::vector<Vec2> expected, got;
    for (const Vec2& xj : fluid) {
      const Vec2 refl{xj.x, -xj.y};
      if (norm2(xj - xi) < R * R && norm2(refl - xi) < R * R) expected.push_back(refl);
    }
    for (const auto& im : m.images) {
      got.push_back(im.x);
      // Its force goes to the element it lies behind.
      const GhostSegment& s = m.cands[im.segment];
      EXPECT_LE(std::min(s.a.x, s.b.x), im.x.x + 1e-15);
      EXPECT_GE(std::max(s.a.x, s.b.x), im.x.x - 1e-15);
    }
    EXPECT_TRUE(same_points(expected, got)) << "row " << row;
    if (row == 0) {
      EXPECT_EQ(got.size(), 8u);
    }  // 5 + 3 images in the two rows within 2h
    if (row == 2) {
      EXPECT_TRUE(got.empty());
    }  // d = 2.5 dx: no image within 2h = 2.6 dx
  }
}

// Zeroth moment (17) of the particle and its fluid and mirror neighbours on a unit lattice.
double m0(Vec2 xi, const std::vector<Vec2>& fluid, const Mirrors& m) {
  const CubicSpline k(kH);
  const double vol = kDx * kDx;
  double s = 0.0;
  for (const Vec2& xj : fluid) {
    const double r = norm(xj - xi);
    if (r < k.support_radius()) s += k.w(r) * vol;
  }
  for (const auto& im : m.images) s += k.w(norm(im.x - xi)) * vol;
  return s;
}

TEST(MirrorParticles, ConvexCornerIsNotFilledTwice) {
  // A square body's upper right corner at the origin (body counter-clockwise: fluid outside).
  const auto body = chain({{0.0, -2.0}, {0.0, 0.0}, {-2.0, 0.0}}, kDx);
  const auto fluid = lattice(-20, 20, [](Vec2 x) { return x.x > 0.0 || x.y > 0.0; });
  const auto flat = lattice(-20, 20, [](Vec2 x) { return x.y > 0.0; });
  const auto floor = chain({{2.0, 0.0}, {-2.0, 0.0}}, kDx);
  const Vec2 xi{0.05, 0.05};
  const Mirrors corner = mirrors_of(xi, fluid, body);
  // Each image lies beyond the body on one side of the diagonal; none repeats.
  for (std::size_t a = 0; a < corner.images.size(); ++a) {
    EXPECT_TRUE(corner.images[a].x.x < 0.0 && corner.images[a].x.y < 0.0);
    for (std::size_t b = a + 1; b < corner.images.size(); ++b) {
      EXPECT_GT(norm(corner.images[a].x - corner.images[b].x), 1e-12);
    }
  }
  // The support is as full as beside a flat wall: without an owner per image the body's
  // quadrant would be counted from both faces and M0 would exceed 1 by its share.
  const double m0_flat = m0(xi, flat, mirrors_of(xi, flat, floor));
  EXPECT_NEAR(m0(xi, fluid, corner), m0_flat, 0.02);
  EXPECT_NEAR(m0_flat, 1.0, 0.02);
}

TEST(MirrorParticles, TankCornerIsFilledOnceByDoubleReflection) {
  // Tank corner at the origin, walls clockwise around the fluid: floor leftwards, wall upwards.
  const auto tank = chain({{2.0, 0.0}, {0.0, 0.0}, {0.0, 2.0}}, kDx);
  const auto fluid = lattice(0, 20, [](Vec2) { return true; });
  const Vec2 xi{0.15, 0.05};
  const Mirrors m = mirrors_of(xi, fluid, tank);
  TangentList tangents;
  int tangent_of[kMaxCandidates];
  boundary_tangents(m.cands, xi, tangents, tangent_of);
  EXPECT_EQ(tangents.size(), 2);
  int left = 0, bottom = 0, diagonal = 0;
  std::vector<Vec2> got, expected;
  for (const auto& im : m.images) {
    const double d = signed_distance_to_line(m.cands[im.segment], im.x);
    EXPECT_LT(d, 0.0) << "behind the segment its force goes to";
    (im.x.x < 0.0 ? (im.x.y < 0.0 ? diagonal : left) : bottom) += 1;
    got.push_back(im.x);
  }
  EXPECT_GT(left, 0);
  EXPECT_GT(bottom, 0);
  EXPECT_GT(diagonal, 0);
  // At a right corner the images continue the lattice: each site beyond the walls once.
  const double R = CubicSpline(kH).support_radius();
  for (const Vec2& x : lattice(-20, 20, [](Vec2 x) { return x.x < 0.0 || x.y < 0.0; })) {
    if (norm2(x - xi) < R * R) expected.push_back(x);
  }
  EXPECT_TRUE(same_points(expected, got));
  const auto full = lattice(-20, 20, [](Vec2) { return true; });
  EXPECT_NEAR(m0(xi, fluid, m), m0(xi, full, Mirrors{}), 1e-14);
}

// A round nose of many short segments, like the airfoil's leading edge: every tangent's line
// runs on past the nose, and a source reflected across one of them could land in the fluid
// the particle sees. Every image must lie where the walls hide it from the particle, and as a
// convex body has no concave corner, no image may come from a double reflection.
TEST(MirrorParticles, RoundNoseImagesStayHiddenFromTheParticle) {
  const Vec2 c{0.0, 0.0};
  const double R = CubicSpline(kH).support_radius();
  for (const double r : {0.5 * kDx, 1.5 * kDx}) {
    // Counter-clockwise, so the fluid (on the right of each segment) is outside; dx / 5 long.
    const int n = static_cast<int>(std::ceil(2.0 * M_PI * r / (0.2 * kDx)));
    std::vector<Vec2> pts;
    for (int k = 0; k <= n; ++k) {
      const double a = 2.0 * M_PI * k / n;
      pts.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
    }
    const auto body = chain(pts, 1.0);  // one segment per polygon side
    const ghostfsi::boundary::WallsAround around{body.data(), static_cast<int>(body.size())};
    const auto fluid = lattice(-20, 20, [&](Vec2 x) { return norm(x - c) > r; });
    int images = 0, doubles = 0;
    for (const Vec2& xi : fluid) {
      if (norm(xi - c) > r + 1.0 * kDx) continue;
      const Mirrors m = mirrors_of(xi, fluid, body);
      for (const auto& im : m.images) {
        EXPECT_TRUE(hidden(around, xi, im.x))
            << "image at (" << im.x.x << ", " << im.x.y << ") seen from (" << xi.x << ", " << xi.y
            << "), r = " << r;
        ++images;
      }
      TangentList tangents;
      int tangent_of[kMaxCandidates];
      boundary_tangents(m.cands, xi, tangents, tangent_of);
      for (const Vec2& xj : fluid) {
        if (norm2(xj - xi) >= R * R) continue;
        MirrorImage im;
        for (int t1 = 0; t1 < tangents.size(); ++t1) {
          for (int t2 = t1 + 1; t2 < tangents.size(); ++t2)
            doubles +=
                corner_image(xi, xj, R * R, m.cands, tangents, tangent_of, t1, t2, around, im);
        }
      }
    }
    EXPECT_GT(images, 0);
    EXPECT_EQ(doubles, 0) << "r = " << r;
  }
}

// The tip of a 20 degree wedge (the airfoil's trailing edge): below the tip, a particle is in
// front of the upper face's line without seeing that face. No tangent may come from a face the
// particle does not see, and every image's segment is one it sees.
TEST(MirrorParticles, WedgeTipGivesNoTangentOfTheHiddenFace) {
  const double half = 10.0 * M_PI / 180.0;
  const Vec2 tip{0.0, 0.0};
  const Vec2 up{-2.0 * std::cos(half), 2.0 * std::sin(half)};
  const Vec2 down{-2.0 * std::cos(half), -2.0 * std::sin(half)};
  // Fluid on the right of each segment: the upper face towards the tip, the lower away from it.
  auto body = chain({up, tip}, 0.2 * kDx);
  for (const auto& g : chain({tip, down}, 0.2 * kDx)) body.push_back(g);
  for (std::size_t k = 0; k < body.size(); ++k) body[k].id = static_cast<std::int32_t>(k);
  const ghostfsi::boundary::WallsAround around{body.data(), static_cast<int>(body.size())};
  auto inside = [&](Vec2 x) {  // behind both faces' lines and left of the tip
    return x.x < 0.0 && std::abs(x.y) < -x.x * std::tan(half);
  };
  const auto fluid = lattice(-20, 20, [&](Vec2 x) { return !inside(x); });
  const double R = CubicSpline(kH).support_radius();
  int checked = 0;
  for (const Vec2& xi : fluid) {
    if (norm(xi - tip) > R || xi.x > 0.5 * R) continue;
    CandidateList all;
    ASSERT_EQ(select_candidates(body.data(), static_cast<int>(body.size()), xi, R, all),
              GhostStatus::ok);
    const Mirrors m = mirrors_of(xi, fluid, body);
    for (int s = 0; s < m.cands.size(); ++s) {
      const GhostSegment& g = m.cands[s];
      const Vec2 d = g.b - g.a;
      const double u = std::clamp(dot(xi - g.a, d) / norm2(d), 0.0, 1.0);
      EXPECT_FALSE(hidden(around, xi, g.a + u * d)) << "segment " << g.id;
    }
    checked += all.size() - m.cands.size();
    for (const auto& im : m.images) EXPECT_TRUE(hidden(around, xi, im.x));
  }
  EXPECT_GT(checked, 0) << "some particle near the tip had a hidden candidate to drop";
}

}  // namespace
