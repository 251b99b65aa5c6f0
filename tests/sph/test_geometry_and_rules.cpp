// Geometry as data (shapes with rotation) and the sound-speed rule (11).
#include <gtest/gtest.h>

#include <cmath>

#include "case/case.hpp"
#include "case/reader.hpp"
#include "geometry/shape.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "sph/initial_state.hpp"

namespace {

using namespace ghostfsi::geometry;

TEST(Shapes, RectangleCircleAndPolygonContainment) {
  const Shape r = make_rectangle(0.0, 0.0, 2.0, 1.0);
  EXPECT_TRUE(r.contains(1.0, 0.5));
  EXPECT_FALSE(r.contains(2.5, 0.5));
  EXPECT_DOUBLE_EQ(r.area(), 2.0);
  const Shape c = make_circle({1.0, 1.0}, 0.5);
  EXPECT_TRUE(c.contains(1.2, 1.2));
  EXPECT_FALSE(c.contains(1.4, 1.4));
  // A clockwise triangle is normalised to counter-clockwise.
  const Shape t = make_polygon({{0.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}});
  EXPECT_DOUBLE_EQ(t.area(), 0.5);
  EXPECT_TRUE(t.contains(0.2, 0.2));
  EXPECT_FALSE(t.contains(0.6, 0.6));
}

TEST(Shapes, RotationAboutAPivotAndTranslation) {
  const Shape r = transformed(make_rectangle(0.0, 0.0, 2.0, 0.2), M_PI / 2, {0.0, 0.0}, {1.0, 0.0});
  // The bar now points up from (1, 0).
  EXPECT_TRUE(r.contains(0.9, 1.5));
  EXPECT_FALSE(r.contains(1.5, 0.1));
  EXPECT_NEAR(r.area(), 0.4, 1e-12);
  const Box b = r.bounding_box();
  EXPECT_NEAR(b.x_min, 0.8, 1e-12);
  EXPECT_NEAR(b.y_max, 2.0, 1e-12);
}

// lattice = "shape": a channel rotated by 30 deg about its corner is filled in rows parallel to
// its sides, dx/2 from them, with the same particle count as unrotated; a second region on the
// domain's lattice keeps its points outside the first.
TEST(Lattice, ShapeLatticeFollowsTheRotation) {
  const std::string text = R"([case]
name = "lat"
[domain]
x_min = -1.0
x_max = 2.0
y_min = -1.0
y_max = 2.0
[fluid]
rho0 = 1000.0
c0 = 1.0
dx = 0.05
[time]
t_end = 1.0
[[fluid.region]]
shape = "rectangle"
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 0.2
angle_deg = 30.0
pivot = [0.0, 0.0]
lattice = "shape"
[[fluid.region]]
shape = "rectangle"
x_min = -1.0
x_max = 2.0
y_min = -1.0
y_max = 0.0
)";
  const auto c = ghostfsi::load_case(ghostfsi::CaseDocument::from_text(text, "lat.toml"));
  const auto st = ghostfsi::sph::make_initial_state(c);
  const double cs = std::cos(M_PI / 6.0), sn = std::sin(M_PI / 6.0);
  std::size_t in_channel = 0;
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    const double u = cs * st.x[i] + sn * st.y[i], v = -sn * st.x[i] + cs * st.y[i];
    if (u > 0.0 && u < 1.0 && v > 0.0 && v < 0.2) {
      ++in_channel;
      // On the lattice (i + 1/2) dx of the channel frame, to round-off.
      EXPECT_NEAR(std::remainder(u / 0.05 - 0.5, 1.0), 0.0, 1e-9);
      EXPECT_NEAR(std::remainder(v / 0.05 - 0.5, 1.0), 0.0, 1e-9);
    } else {
      EXPECT_LT(st.y[i], 0.0);  // the second region's points lie below y = 0
    }
  }
  // 20 x 4 points, less those the first region shares with... none: the second region is
  // y < 0, and the channel's points all have y > 0 (rotation by +30 deg about the corner).
  EXPECT_EQ(in_channel, 80u);
  EXPECT_EQ(st.x.size(), 80u + 60u * 20u);  // the box below: 3 m x 1 m at dx = 0.05
}

TEST(SoundSpeed, MorrisRuleTakesTheLargestScale) {
  using ghostfsi::kernels::sound_speed_morris;
  // Poiseuille of Morris et al. (1997): V = 2.5e-5, nu = 1e-6, L0 = 1e-3, F = 2e-4, delta = 0.01:
  // V^2 = 6.25e-10, nu V / L0 = 2.5e-8, F L0 = 2e-7 -> the body force dominates.
  EXPECT_NEAR(sound_speed_morris(1.0, 0.01, 2.5e-5, 1e-6, 1e-3, 2e-4), std::sqrt(2e-7 / 0.01),
              1e-15);
  // Inertia-dominated: U = 1, nu = 0.01, L0 = 1: c^2 = 1 / delta -> c = 10 for delta = 0.01.
  EXPECT_NEAR(sound_speed_morris(1.0, 0.01, 1.0, 0.01, 1.0, 0.0), 10.0, 1e-12);
  EXPECT_NEAR(sound_speed_morris(4.0, 0.01, 1.0, 0.01, 1.0, 0.0), 20.0, 1e-12);
}

TEST(Eos, PressureAndDensityAreInverse) {
  using namespace ghostfsi::kernels;
  const double rho = density_from_pressure(1234.5, 1000.0, 625.0, 100.0);
  EXPECT_NEAR(pressure_from_density(rho, 1000.0, 625.0, 100.0), 1234.5, 1e-9);
  EXPECT_DOUBLE_EQ(pressure_from_density(1000.0, 1000.0, 625.0, 100.0), 100.0);
}

}  // namespace
