// Issue 4, arbitrary boundary: a closed Poiseuille channel rotated by 30 deg whose walls are cut
// into elements of random lengths 0.3-3 dx must come within 1.5 x the error of the same channel
// along x with one element per dx (cases/poiseuille_rotated.toml against poiseuille_closed.toml,
// here coarser and shorter: 20 particles across, 8 widths long, to t = 0.25 s).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "../test_support.hpp"
#include "case/case.hpp"
#include "case/reader.hpp"
#include "integrator/simulation.hpp"

namespace {

constexpr double kWidth = 1.0e-3;   // m
constexpr double kLength = 8.0e-3;  // m
constexpr double kDx = 5.0e-5;      // m: 20 particles across
constexpr double kTEnd = 0.25;      // s
// The ends' disturbance: acoustic front c0 t = 1.12 mm (c0 = 4.472e-3 m/s, rule (11)),
// smeared ahead by viscosity; at 20 across the aligned channel's error in 0.5 mm bins is
// 0.298 % at 2.5-3 mm from an end and 0.288-0.287 % (the periodic channel's) from 3 mm on.
constexpr double kXFrom = 3.25e-3, kXTo = kLength - 3.25e-3;  // m

// The channel of poiseuille_rotated.toml at kDx: rotated by `angle_deg` about its lower-left
// corner at the origin, walls of random elements (0.3-3 dx) or one element per dx.
std::string channel_case(double angle_deg, bool random_elements, const std::string& method) {
  const double th = angle_deg * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  auto at = [&](double u, double v) {
    return fmt::format("[{:.17g}, {:.17g}]", c * u - s * v, s * u + c * v);
  };
  const double t = 1.0e-4, margin = 2.0 * t + 2.0 * kDx;
  const double xs[] = {0.0, c * kLength, c * kLength - s * kWidth, -s * kWidth};
  const double ys[] = {0.0, s * kLength, s * kLength + c * kWidth, c * kWidth};
  std::string text = fmt::format(
      R"([case]
name = "channel"
[domain]
x_min = {}
x_max = {}
y_min = {}
y_max = {}
[fluid]
rho0 = 1000.0
nu = 1.0e-6
body_force = [{:.17g}, {:.17g}]
dx = {}
h_over_dx = 1.3
[fluid.sound_speed]
v_max = 2.5e-5
L0 = 1.0e-3
[time]
t_end = {}
[boundary]
method = "{}"
[[fluid.region]]
shape = "rectangle"
x_min = 0.0
x_max = {}
y_min = 0.0
y_max = {}
angle_deg = {}
pivot = [0.0, 0.0]
lattice = "shape"
[analysis.poiseuille]
width = {}
t_transient = 0.0225
angle = {}
x_from = {}
x_to = {}
[structure]
)",
      *std::min_element(xs, xs + 4) - margin, *std::max_element(xs, xs + 4) + margin,
      *std::min_element(ys, ys + 4) - margin, *std::max_element(ys, ys + 4) + margin, 2.0e-4 * c,
      2.0e-4 * s, kDx, kTEnd, method, kLength, kWidth, angle_deg, kWidth, angle_deg, kXFrom, kXTo);
  // Lower, right end, upper, left end: the fluid on the left of p0 -> p1.
  const double walls[4][4] = {{0.0, 0.0, kLength, 0.0},
                              {kLength, 0.0, kLength, kWidth},
                              {kLength, kWidth, 0.0, kWidth},
                              {0.0, kWidth, 0.0, 0.0}};
  for (int w = 0; w < 4; ++w) {
    const double len = std::hypot(walls[w][2] - walls[w][0], walls[w][3] - walls[w][1]);
    text += fmt::format(
        "[[structure.body]]\nname = \"wall{}\"\nkind = \"rigid\"\nmesh = \"channel_wall\"\n"
        "p0 = {}\np1 = {}\nthickness = {}\nn_across = 1\nwetted = true\n"
        "wetted_group = \"wetted\"\n",
        w, at(walls[w][0], walls[w][1]), at(walls[w][2], walls[w][3]), t);
    text += random_elements ? fmt::format("segment_min = {}\nsegment_max = {}\nseed = {}\n",
                                          0.3 * kDx, 3.0 * kDx, w + 1)
                            : fmt::format("n_along = {}\n", std::lround(len / kDx));
  }
  return text;
}

struct Errors {
  double transient, final;
};
Errors run(double angle_deg, bool random_elements, const std::string& method) {
  const auto c = ghostfsi::load_case(ghostfsi::CaseDocument::from_text(
      channel_case(angle_deg, random_elements, method), "rotated_channel.toml"));
  ghostfsi::Simulation sim(c);
  const auto e = ghostfsi::testing::run_channel_errors(sim);
  return {e.transient, e.final};
}

// Both wall methods work on the segments alone, so both must pass the issue's bound.
void expect_within_one_and_a_half(const std::string& method) {
  const Errors aligned = run(0.0, false, method);
  const Errors rotated = run(30.0, true, method);
  fmt::print(
      "{}: velocity L2 error at t = 0.0225 s / {} s: aligned {:.6g} / {:.6g}, rotated "
      "{:.6g} / {:.6g}\n",
      method, kTEnd, aligned.transient, aligned.final, rotated.transient, rotated.final);
  EXPECT_LE(rotated.transient, 1.5 * aligned.transient);
  EXPECT_LE(rotated.final, 1.5 * aligned.final);
}

TEST(RotatedChannel, GhostRandomElementsAt30DegreesWithinOneAndAHalfTimesTheAligned) {
  expect_within_one_and_a_half("ghost");
}

TEST(RotatedChannel, MirrorRandomElementsAt30DegreesWithinOneAndAHalfTimesTheAligned) {
  expect_within_one_and_a_half("mirror");
}

}  // namespace
