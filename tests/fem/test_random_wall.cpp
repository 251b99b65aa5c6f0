// channel_wall with elements of random lengths (issue 4): the cuts stay within their bounds,
// add up to the wall, repeat with the seed, and the wetted face keeps the fluid on its left.
#include <gtest/gtest.h>

#include <cmath>

#include "case/case_error.hpp"
#include "case/reader.hpp"
#include "fem/meshers.hpp"
#include "fem/segments.hpp"
#include "fem/structure.hpp"
#include "fem/structure_case.hpp"

namespace ghostfsi::fem {
namespace {

constexpr double kDx = 2.5e-5;  // the particle spacing of poiseuille_rotated.toml

TEST(RandomWall, CutsWithinBoundsAndExactTotal) {
  // Lengths that end just above segment_max, just above 2 segment_min and on a whole number
  // of pieces exercise the truncated last draws.
  for (const double length : {12.0e-3, 1.0e-3, 3.01 * kDx, 0.61 * kDx, 0.3 * kDx, 2.0 * kDx}) {
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      const auto cuts = random_cuts(length, 0.3 * kDx, 3.0 * kDx, seed);
      ASSERT_GE(cuts.size(), 2u);
      EXPECT_EQ(cuts.front(), 0.0);
      EXPECT_EQ(cuts.back(), length);  // exact: the last cut is the length itself
      for (std::size_t k = 1; k < cuts.size(); ++k) {
        const double piece = cuts[k] - cuts[k - 1];
        // Bounds to round-off of the positions (the pieces are differences of sums).
        EXPECT_GE(piece, 0.3 * kDx * (1.0 - 1e-9)) << "length " << length << " seed " << seed;
        EXPECT_LE(piece, 3.0 * kDx * (1.0 + 1e-9)) << "length " << length << " seed " << seed;
      }
    }
  }
}

TEST(RandomWall, SameSeedSameCutsOtherSeedOtherCuts) {
  const auto a = random_cuts(12.0e-3, 0.3 * kDx, 3.0 * kDx, 7);
  const auto b = random_cuts(12.0e-3, 0.3 * kDx, 3.0 * kDx, 7);
  const auto c = random_cuts(12.0e-3, 0.3 * kDx, 3.0 * kDx, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The lengths spread over the range: a mean near 1.65 dx over ~290 pieces, and both ends
  // of the range visited (uniform draws: 10 % of them below 0.57 dx, 10 % above 2.73 dx).
  const double mean = 12.0e-3 / static_cast<double>(a.size() - 1);
  EXPECT_NEAR(mean / kDx, 1.65, 0.15);
  double shortest = 1.0, longest = 0.0;
  for (std::size_t k = 1; k < a.size(); ++k) {
    shortest = std::min(shortest, a[k] - a[k - 1]);
    longest = std::max(longest, a[k] - a[k - 1]);
  }
  EXPECT_LT(shortest, 0.5 * kDx);
  EXPECT_GT(longest, 2.8 * kDx);
}

TEST(RandomWall, BadBoundsAreRejected) {
  EXPECT_THROW((void)random_cuts(1.0, 0.0, 1.0, 0), std::invalid_argument);
  EXPECT_THROW((void)random_cuts(1.0, 0.3, 0.5, 0), std::invalid_argument);  // max < 2 min
  EXPECT_THROW((void)random_cuts(0.1, 0.3, 1.0, 0), std::invalid_argument);  // wall < min
}

// A 30 deg wall: its wetted group is the face on p0 -> p1, element by element, every wetted
// segment's normal points to the left of p0 -> p1 (into the fluid), the body lies on the right, and
// the nodes on the face sit at the cuts.
TEST(RandomWall, RotatedWallWettedFaceAndOrientation) {
  const double c = std::cos(M_PI / 6.0), s = std::sin(M_PI / 6.0);
  const std::array<double, 2> p0{0.1, 0.2};
  const double len = 1.0e-3;
  const std::array<double, 2> p1{p0[0] + len * c, p0[1] + len * s};
  const auto cuts = random_cuts(len, 0.3 * kDx, 3.0 * kDx, 3);
  const Mesh m = channel_wall_mesh(p0, p1, 1.0e-4, cuts, 2);
  ASSERT_EQ(m.quads.size(), 2 * (cuts.size() - 1));
  const auto segs = wetted_segments(m, "wetted", 0, 0);
  ASSERT_EQ(segs.size(), cuts.size() - 1);
  double total = 0.0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const auto& sg = segs[k];
    // Element k, from cut k+1 back to cut k: the body's boundary runs counter-clockwise, so
    // its top face goes p1 -> p0.
    const double ua = (m.x[sg.a] - p0[0]) * c + (m.y[sg.a] - p0[1]) * s;
    const double ub = (m.x[sg.b] - p0[0]) * c + (m.y[sg.b] - p0[1]) * s;
    EXPECT_NEAR(ua, cuts[k + 1], 1e-15);
    EXPECT_NEAR(ub, cuts[k], 1e-15);
    // On the line p0 -> p1.
    EXPECT_NEAR(-(m.x[sg.a] - p0[0]) * s + (m.y[sg.a] - p0[1]) * c, 0.0, 1e-15);
    const auto n = segment_normal(sg, m.x, m.y);
    // The left normal of p0 -> p1, to the round-off of node positions ~0.2 m over a piece
    // of 7.5e-6 m (1e-16 x 0.2 / 7.5e-6 ~ 3e-12).
    EXPECT_NEAR(n[0], -s, 1e-10);
    EXPECT_NEAR(n[1], c, 1e-10);
    total += segment_length(sg, m.x, m.y);
  }
  EXPECT_NEAR(total, len, 1e-15);
  // The body is on the right of p0 -> p1: every node at v <= 0 in the wall frame.
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    EXPECT_LE(-(m.x[i] - p0[0]) * s + (m.y[i] - p0[1]) * c, 1e-15);
  }
}

StructureSpec parse_text(const std::string& text) {
  const auto doc = CaseDocument::from_text(text, "inline.toml");
  return parse_structure(doc.root().required_table("structure", "the structure"));
}

const char* kWall = R"([structure]
[[structure.body]]
name = "w"
kind = "rigid"
mesh = "channel_wall"
p0 = [0.0, 1.0e-3]
p1 = [0.0, 0.0]
thickness = 1.0e-4
n_across = 1
wetted = true
wetted_group = "wetted"
)";

// An end wall (running down x = 0, fluid at x > 0) from the case keys: same seed, same mesh.
TEST(RandomWall, CaseKeysBuildAnEndWall) {
  const std::string text =
      std::string(kWall) + "segment_min = 7.5e-6\nsegment_max = 7.5e-5\nseed = 4\n";
  const StructureSpec a = parse_text(text), b = parse_text(text);
  EXPECT_EQ(a.bodies[0].mesh.x, b.bodies[0].mesh.x);
  EXPECT_EQ(a.bodies[0].mesh.y, b.bodies[0].mesh.y);
  Structure st(a);
  double total = 0.0;
  for (const auto& sg : st.segments()) {
    const double l = segment_length(sg, st.x(), st.y());
    EXPECT_GE(l, 7.5e-6 * (1.0 - 1e-9));
    EXPECT_LE(l, 7.5e-5 * (1.0 + 1e-9));
    const auto n = segment_normal(sg, st.x(), st.y());
    EXPECT_NEAR(n[0], 1.0, 1e-12);  // into the fluid at x > 0
    total += l;
  }
  EXPECT_NEAR(total, 1.0e-3, 1e-15);
  EXPECT_GT(st.segments().size(), 12u);  // ~24 pieces of 1.65 dx on average
}

void expect_case_error(const std::string& text, const std::string& fragment) {
  try {
    (void)parse_text(text);
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RandomWall, CaseErrorsNameTheKey) {
  const std::string w = kWall;
  expect_case_error(w + "n_along = 4\nsegment_min = 1e-5\nsegment_max = 1e-4\nseed = 1\n",
                    "structure.body[0].n_along");
  expect_case_error(w + "segment_min = 1e-5\nsegment_max = 1.5e-5\nseed = 1\n",
                    "structure.body[0].segment_max");
  expect_case_error(w + "segment_min = 1e-5\nsegment_max = 1e-4\n", "structure.body[0].seed");
  expect_case_error(w + "segment_min = 1e-5\nsegment_max = 1e-4\nseed = -1\n", "seed");
  expect_case_error(w + "segment_max = 1e-4\nseed = 1\n", "structure.body[0].segment_min");
  expect_case_error(w + "segment_min = 2e-3\nsegment_max = 5e-3\nseed = 1\n", "segment_min");
}

}  // namespace
}  // namespace ghostfsi::fem
