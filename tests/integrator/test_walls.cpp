// Ghost particle walls against analytic channel flow (Morris, Fox & Zhu 1997).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "case/case.hpp"
#include "case/reader.hpp"
#include "integrator/simulation.hpp"
#include "io/summary.hpp"

namespace {

// Runs a channel case to its end and returns its velocity L2 errors at t = 0.0225 s (the first
// step past it) and at the end.
struct ChannelErrors {
  double transient, steady;
  std::size_t near_wall;
};
ChannelErrors run_channel(const std::string& name) {
  auto c = ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/" + name + ".toml");
  ghostfsi::Simulation sim(c);
  const auto e = ghostfsi::testing::run_channel_errors(sim);
  return {e.transient, e.final, sim.ghost_workspace().near_wall_particles};
}

// Issue 4's bound: below 1 % with 40 particles across, at t = 0.0225 s and at steady state.
// This commit measures 0.15 % and 0.19 %: what remains is the SPH discretisation of the
// viscous term; a wrong wall velocity (Takeda bound 1.5) gives 1.3 % and 1.9 %.
TEST(Walls, PoiseuilleStartUpWithinOnePercent) {
  const ChannelErrors e = run_channel("poiseuille");
  EXPECT_LT(e.transient, 0.01);
  EXPECT_LT(e.steady, 0.01);
  EXPECT_GT(e.near_wall, 0U);
}

// A sliding upper plate (Couette): the moving wall's velocity reaches the fluid through the
// Takeda ghost velocity (25). Measured 0.14 % (t = 0.0225 s) and 0.04 % (steady).
TEST(Walls, CouetteStartUpWithinOnePercent) {
  const ChannelErrors e = run_channel("couette");
  EXPECT_LT(e.transient, 0.01);
  EXPECT_LT(e.steady, 0.01);
}

// boundary.ghost_pressure = "consistent": a fluid at rest under a uniform pressure (no gravity)
// feels no force next to a straight wall; the paper's symmetric term leaves the lattice-versus-
// ghost quadrature mismatch of sum grad W (0.026/h at the first row) times 2 p / rho. Corners
// (within 2h of two walls) are left out: there the variant cancels only one direction.
TEST(Walls, ConsistentGhostPressureExertsNoForceUnderUniformPressure) {
  auto accel = [](const std::string& form) {
    auto c = ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/still_water.toml",
                                      {"fluid.body_force=[0.0, 0.0]", "fluid.p0=1.0e4",
                                       "boundary.ghost_pressure=\"" + form + "\""});
    ghostfsi::Simulation sim(c);
    sim.initialise();
    double worst = 0.0;
    for (std::size_t i = 0; i < sim.fluid().size(); ++i) {
      // Away from the free surface, whose truncated support is not the walls' business, and
      // from the corners.
      const double x = sim.fluid().x[i], y = sim.fluid().y[i];
      if (y > 1.5 || (y < 0.3 && (x < 0.3 || x > 3.7))) continue;
      worst = std::max(worst, std::hypot(sim.fluid().ax[i], sim.fluid().ay[i]));
    }
    return worst;
  };
  EXPECT_LT(accel("consistent"), 1e-9);
  EXPECT_GT(accel("symmetric"), 1.0);  // m/s^2: 2 p / rho x 0.026 / h = 4 m/s^2 at the first row
}

// boundary.ghost_pressure = "calibrated" (src/boundary/lattice_calibration.hpp), still water at
// t = 0 below the free surface's reach, accelerations with gravity included (m/s^2): the lattice
// beside a straight wall and in a right-angled corner is in equilibrium under a uniform pressure
// and sees the interior's gradient of the hydrostatic one. The paper's term leaves up to 7 m/s^2
// across the first rows, 0.33 m/s^2 along the side walls and 12 m/s^2 in the corners.
TEST(Walls, CalibratedGhostPressureHoldsTheLatticeInEquilibrium) {
  struct Worst {
    double across = 0.0, along = 0.0;  // normal and tangential to the nearest wall
    double corner = 0.0;               // |a| within 0.3 m of two walls
  };
  auto worst = [](const std::string& form, const std::vector<std::string>& more) {
    std::vector<std::string> set = {"boundary.ghost_pressure=\"" + form + "\""};
    set.insert(set.end(), more.begin(), more.end());
    auto c =
        ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/still_water.toml", set);
    ghostfsi::Simulation sim(c);
    sim.initialise();
    Worst w;
    for (std::size_t i = 0; i < sim.fluid().size(); ++i) {
      const double x = sim.fluid().x[i], y = sim.fluid().y[i];
      const bool bottom = y < 0.3, side = x < 0.3 || x > 3.7;
      if (y > 1.5 || (!bottom && !side)) continue;                  // free surface, interior
      const double ax = sim.fluid().ax[i], ay = sim.fluid().ay[i];  // gravity included
      if (bottom && side) {
        w.corner = std::max(w.corner, std::hypot(ax, ay));
        continue;
      }
      w.across = std::max(w.across, std::abs(bottom ? ay : ax));
      w.along = std::max(w.along, std::abs(bottom ? ax : ay));
    }
    std::printf("[walls] %s: worst %.3g across, %.3g along the wall, %.3g in a corner (m/s^2)\n",
                form.c_str(), w.across, w.along, w.corner);
    return w;
  };
  const std::vector<std::string> uniform = {"fluid.body_force=[0.0, 0.0]", "fluid.p0=1.0e4"};
  const Worst cu = worst("calibrated", uniform), su = worst("symmetric", uniform);
  const Worst ch = worst("calibrated", {}), sh = worst("symmetric", {});
  // Measured: 0.23 against 3.8 (uniform), 0.27 against 7.0 across and 0.10 against 0.33 along
  // (hydrostatic); in the corners 0.56 against 6.4 and 1.09 against 12.3. What is left comes
  // from the wall's 0.1 m elements, whose ends the ghosts' subdivision follows while the
  // calibration's walls are uncut; 10 % (across) and half (along) leave room for that and
  // would catch a calibration of the wrong sign or row, or a corner left out (without its
  // table the corners kept 1.78 and 3.35 m/s^2, 28 % of the paper's term's).
  EXPECT_LT(cu.across, 0.1 * su.across);
  EXPECT_LT(ch.across, 0.1 * sh.across);
  EXPECT_LT(ch.along, 0.5 * sh.along);
  EXPECT_LT(cu.corner, 0.15 * su.corner);
  EXPECT_LT(ch.corner, 0.15 * sh.corner);
}

// Equal and opposite (27): the fluid's momentum change from the walls plus the forces on the
// segments is zero to round-off, in every step; with the calibrated ghost pressure too, whose
// corrections go to the segments like the ghosts' own terms.
class WallsMomentum : public ::testing::TestWithParam<const char*> {};
TEST_P(WallsMomentum, FluidMomentumChangePlusSegmentForcesIsZero) {
  auto c = ghostfsi::load_case_file(
      std::string(GHOSTFSI_SOURCE_DIR) + "/cases/still_water.toml",
      {"time.t_end=0.05", std::string("boundary.ghost_pressure=\"") + GetParam() + "\""});
  ghostfsi::Simulation sim(c);
  sim.initialise();
  const double gx = c.fluid.body_force[0], gy = c.fluid.body_force[1];
  for (int step = 0; step < 50; ++step) {
    const auto& s = sim.fluid();
    double px = 0.0, py = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      px += s.m[i] * (s.ax[i] - gx);
      py += s.m[i] * (s.ay[i] - gy);
      scale += s.m[i] * std::hypot(s.ax[i] - gx, s.ay[i] - gy);
    }
    for (std::size_t k = 0; k < sim.segment_force_x().size(); ++k) {
      px += sim.segment_force_x()[k];
      py += sim.segment_force_y()[k];
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(std::hypot(px, py) / scale, 1e-12) << "step " << step;
    sim.step();
  }
}
INSTANTIATE_TEST_SUITE_P(Walls, WallsMomentum, ::testing::Values("symmetric", "calibrated"));

}  // namespace

namespace {

// Fluid on both sides of a rigid plate thinner than 2h: the pairs across it are cut, so the left
// fluid's rates do not change by a bit when the right fluid is there. Without the line-of-sight
// test the right fluid (moving, at another pressure) would reach through the plate.
std::string plate_case(bool right_fluid) {
  std::string text = R"(
[case]
name = "plate"
[domain]
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 0.5
[fluid]
rho0 = 1000.0
nu = 1.0e-3
c0 = 10.0
p0 = 100.0
dx = 0.02
[time]
t_end = 0.01
[[fluid.region]]
shape = "rectangle"
x_min = 0.0
x_max = 0.495
y_min = 0.0
y_max = 0.5
[structure]
[[structure.body]]
name = "plate"
kind = "rigid"
mesh = "rectangle"
origin = [0.495, -0.1]
lx = 0.01
ly = 0.7
nx = 1
ny = 35
wetted = true
)";
  if (right_fluid) {
    text += R"(
[[fluid.region]]
shape = "rectangle"
x_min = 0.505
x_max = 1.0
y_min = 0.0
y_max = 0.5
initial = "uniform"
velocity = [0.0, 1.0]
)";
  }
  return text;
}

// A closed tank of water at rest, walls of rigid elements; `motion` (an inline table or "") and
// the walls' offset (ox, oy) are the tank's, (gx, gy) the fluid's body force.
std::string tank_case(const std::string& motion, double ox, double oy, double gx, double gy) {
  std::string text = fmt::format(R"(
[case]
name = "accelerated_tank"
[domain]
x_min = -0.2
x_max = 1.2
y_min = -0.2
y_max = 1.2
[fluid]
rho0 = 1000.0
nu = 1.0e-3
c0 = 20.0
dx = 0.05
body_force = [{}, {}]
[time]
t_end = 0.01
[[fluid.region]]
shape = "rectangle"
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 0.6
)",
                                 gx, gy);
  const char* walls[3][2] = {{"[0.0, 0.0]", "[1.0, 0.0]"},   // floor, fluid on the left of p0 -> p1
                             {"[0.0, 1.0]", "[0.0, 0.0]"},   // left side
                             {"[1.0, 0.0]", "[1.0, 1.0]"}};  // right side
  for (const auto& w : walls) {
    auto shifted = [&](const char* p) {
      double x = 0.0, y = 0.0;
      std::sscanf(p, "[%lf, %lf]", &x, &y);
      return fmt::format("[{}, {}]", x + ox, y + oy);
    };
    text += fmt::format(R"(
[[structure.body]]
kind = "rigid"
mesh = "channel_wall"
name = "wall_{}"
p0 = {}
p1 = {}
thickness = 0.1
n_along = 20
n_across = 1
wetted = true
wetted_group = "wetted"
{}
)",
                        &w - walls, shifted(w[0]), shifted(w[1]), motion);
  }
  return text;
}

// The ghost pressure with the wall's acceleration, p_k = p_i + rho0 (g - a_wall).(x_k - x_i)
// (issue 4): in the frame of a tank that accelerates at a0, the water feels gravity g - a0, so at
// t = 0 (the tank at rest, accelerating) every particle's acceleration relative to the tank is
// that of the same water in a fixed tank under g - a0: measured 5e-16 of a0. With the paper's
// (29), gravity alone, the particles next to the walls do not follow them: 0.69 of a0 off in the
// first row.
TEST(Walls, AcceleratedTankIsGravityInItsOwnFrame) {
  const double ax_amp = 0.01, ay_amp = 0.02, f = 2.0;  // m, m, Hz
  const double w2 = std::pow(2.0 * M_PI * f, 2);
  const double a0x = ax_amp * w2, a0y = ay_amp * w2;  // m/s^2 at t = 0: 1.6 and 3.2
  auto accelerations = [](const std::string& text, bool wall_acceleration) {
    auto c = ghostfsi::load_case(ghostfsi::CaseDocument::from_text(text, "tank.toml"));
    c.boundary.wall_acceleration = wall_acceleration;
    ghostfsi::Simulation sim(c);
    sim.initialise();
    return std::make_pair(sim.fluid().ax, sim.fluid().ay);
  };
  // The tank starts displaced by -A (d = A sin(2 pi f t - pi/2)), its walls drawn at +A so that
  // at t = 0 they lie at x = 0, 1 and y = 0. The fixed tank is the same at a frequency of 1e-9
  // Hz (an acceleration of 1e-19 m/s^2), so that its walls are placed by the same arithmetic:
  // walls apart by a rounding move the ghosts' subdivision, which is not what this compares.
  auto motion = [&](double freq) {
    return fmt::format(
        "motion = {{ kind = \"sinusoidal\", amplitude = [{}, {}], frequency = {}, phase = {} }}",
        ax_amp, ay_amp, freq, -0.5 * M_PI);
  };
  const auto fixed =
      accelerations(tank_case(motion(1e-9), ax_amp, ay_amp, -a0x, -9.81 - a0y), true);
  for (const bool with : {true, false}) {
    const auto shaken = accelerations(tank_case(motion(f), ax_amp, ay_amp, 0.0, -9.81), with);
    ASSERT_EQ(shaken.first.size(), fixed.first.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < fixed.first.size(); ++i) {
      worst = std::max(worst, std::hypot(shaken.first[i] - a0x - fixed.first[i],
                                         shaken.second[i] - a0y - fixed.second[i]));
    }
    if (with) {
      EXPECT_LT(worst, 1e-9 * std::hypot(a0x, a0y));
    } else {
      EXPECT_GT(worst, 0.1 * std::hypot(a0x, a0y));
    }
  }
}

TEST(Walls, NoFluidPairAcrossAThinPlate) {
  auto left_rates = [](bool right_fluid) {
    auto c = ghostfsi::load_case(
        ghostfsi::CaseDocument::from_text(plate_case(right_fluid), "plate.toml"));
    ghostfsi::Simulation sim(c);
    sim.initialise();
    std::vector<std::array<double, 5>> rates;  // x, y, ax, ay, drho of the left particles
    const auto& s = sim.fluid();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.x[i] < 0.5) rates.push_back({s.x[i], s.y[i], s.ax[i], s.ay[i], s.drho[i]});
    }
    std::sort(rates.begin(), rates.end());
    return rates;
  };
  const auto alone = left_rates(false);
  const auto beside = left_rates(true);
  ASSERT_EQ(alone.size(), beside.size());
  ASSERT_GT(alone.size(), 100U);
  // 2h = 0.052 m: the last left column (x = 0.49) and the first right one (x = 0.51) are 0.02 m
  // apart, well inside each other's support.
  EXPECT_EQ(alone, beside);
}

}  // namespace
