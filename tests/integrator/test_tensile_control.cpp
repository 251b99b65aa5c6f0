// The tensile instability control (fluid.tensile_control, src/sph/fluid_model.hpp): at a
// uniform negative pressure the fluid feels no pressure force, however disordered, while the
// walls still take the pressure (26) as without the control. The difference form
// (fluid.pressure_term = "difference") does the same at a positive pressure too, and
// fluid.sum_at_walls = true makes it do so only where no wall is in a particle's support.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "integrator/simulation.hpp"
#include "sph/physics_dispatch.hpp"

namespace {

using ghostfsi::Simulation;

constexpr double kP = -100.0;  // Pa, everywhere

// The Poiseuille channel at rest, no body force, every particle at p and displaced from
// its lattice site by up to 0.15 dx (a fixed sequence), so that sum_j m_j grad W_ij is not zero.
Simulation disordered_channel(double p, const std::vector<std::string>& form) {
  std::vector<std::string> sets{"fluid.p0=" + std::to_string(p), "fluid.body_force=[0.0, 0.0]"};
  sets.insert(sets.end(), form.begin(), form.end());
  const auto c =
      ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/poiseuille.toml", sets);
  Simulation sim(c);
  auto& f = sim.fluid();
  const double dx = c.fluid.dx;
  std::uint32_t state = 12345u;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state) / 4294967296.0 - 0.5;  // in [-0.5, 0.5)
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x[i] += 0.3 * dx * next();
    f.y[i] += 0.3 * dx * next();
  }
  sim.initialise();
  return sim;
}

double largest_acceleration(const Simulation& sim) {
  const auto& f = sim.fluid();
  double a = 0.0;
  for (std::size_t i = 0; i < f.n_owned; ++i) a = std::max(a, std::hypot(f.ax[i], f.ay[i]));
  return a;
}

// The segments take the sum (26) in both channels: the same loads, bit for bit.
void expect_the_same_wall_load(const Simulation& with, const Simulation& without) {
  ASSERT_EQ(with.segment_force_y().size(), without.segment_force_y().size());
  for (std::size_t s = 0; s < with.segment_force_y().size(); ++s)
    EXPECT_EQ(with.segment_force_y()[s], without.segment_force_y()[s]) << "segment " << s;
}

// The uniform pressure |p| of both channels moves no particle of `with` (each pair term is
// p_j - p_i = 0, with the fluid and with the ghosts alike) but does move those of `without`
// (the pair sums push or pull the disordered particles about), and the segments take the sum
// (26) in both.
void expect_no_pressure_force_but_the_same_wall_load(const Simulation& with,
                                                     const Simulation& without, double p) {
  const auto& c = with.scene_case();
  // What a pressure difference |p| across one spacing would give.
  const double scale = std::abs(p) / (c.fluid.rho0 * c.fluid.dx);
  EXPECT_GT(largest_acceleration(without), 1e-2 * scale);
  EXPECT_LT(largest_acceleration(with), 1e-10 * scale);
  expect_the_same_wall_load(with, without);
}

TEST(TensileControl, UniformNegativePressurePullsNoParticleButStillLoadsTheWalls) {
  const Simulation with = disordered_channel(kP, {"fluid.tensile_control=true"});
  const Simulation without = disordered_channel(kP, {"fluid.tensile_control=false"});
  expect_no_pressure_force_but_the_same_wall_load(with, without, kP);
  // The plates feel the suction: the lower plate is pulled up by |kP| over its length, within
  // the ghosts' quadrature (M0 within 2 %, issue 4) and the disorder.
  const auto& c = with.scene_case();
  double lower = 0.0;
  for (const auto& seg : with.walls().segments()) {
    if (seg.a.y < 0.5 * (c.domain.y_min + c.domain.y_max))
      lower += with.segment_force_y()[static_cast<std::size_t>(seg.id)];
  }
  const double length = c.domain.x_max - c.domain.x_min;
  EXPECT_NEAR(lower / (-kP * length), 1.0, 0.05) << "lower plate fy = " << lower << " N/m";
}

TEST(PressureTerm, UniformPositivePressurePushesNoParticleWithTheDifference) {
  const Simulation with = disordered_channel(-kP, {"fluid.pressure_term=\"difference\""});
  const Simulation without = disordered_channel(-kP, {"fluid.pressure_term=\"sum\""});
  expect_no_pressure_force_but_the_same_wall_load(with, without, -kP);
}

// Where a particle's support reaches a plate, it takes the sum with its fluid neighbours and
// its ghosts, bit for bit; where it does not, the difference, and no force. The plates' loads
// are the sum's.
TEST(PressureTerm, DifferenceAwayFromWallsIsTheSumWhereTheSupportReachesAWall) {
  const Simulation with =
      disordered_channel(-kP, {"fluid.pressure_term=\"difference\"", "fluid.sum_at_walls=true"});
  const Simulation without = disordered_channel(-kP, {"fluid.pressure_term=\"sum\""});
  const auto& c = with.scene_case();
  const double R = ghostfsi::sph::with_kernel(c.fluid.kernel, c.fluid.h(),
                                              [](const auto& k) { return k.support_radius(); });
  double lower = -INFINITY, upper = INFINITY;  // the plates' wetted lines
  const double mid = 0.5 * (c.domain.y_min + c.domain.y_max);
  for (const auto& seg : with.walls().segments()) {
    if (seg.a.y < mid)
      lower = std::max(lower, seg.a.y);
    else
      upper = std::min(upper, seg.a.y);
  }
  const auto& f = with.fluid();
  const auto& g = without.fluid();
  const double scale = -kP / (c.fluid.rho0 * c.fluid.dx);
  int near = 0, far = 0;
  for (std::size_t i = 0; i < f.n_owned; ++i) {
    ASSERT_EQ(f.id[i], g.id[i]);
    const double d = std::min(f.y[i] - lower, upper - f.y[i]);
    if (d < R * (1.0 - 1e-9)) {
      ++near;
      EXPECT_EQ(f.ax[i], g.ax[i]) << "particle " << f.id[i] << " at " << d / R << " R";
      EXPECT_EQ(f.ay[i], g.ay[i]) << "particle " << f.id[i] << " at " << d / R << " R";
    } else if (d > R * (1.0 + 1e-9)) {
      ++far;
      EXPECT_LT(std::hypot(f.ax[i], f.ay[i]), 1e-10 * scale) << "particle " << f.id[i];
    }
  }
  EXPECT_GT(near, 0);
  EXPECT_GT(far, near);
  expect_the_same_wall_load(with, without);
}

// Under a uniform positive pressure the sum's pair terms act like a repulsive pair potential,
// which gives the particles a shear stiffness: a weak shear wave does not decay viscously but
// stops and springs back, as in an elastic solid. The difference has no such stiffness.
constexpr double kNu = 0.01;  // m^2/s
constexpr double kA = 0.01;   // m/s: a shear 100 times weaker than sqrt(p0 / rho0)

// u = kA sin(2 pi y) in cases/shear_layer.toml's periodic unit square at p0 = 1 Pa, rho0 = 1.
Simulation shear_wave(const std::string& term) {
  const auto c =
      ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/shear_layer.toml",
                               {"fluid.dx=0.02", "fluid.nu=" + std::to_string(kNu), "fluid.p0=1.0",
                                "fluid.pressure_term=\"" + term + "\""});
  Simulation sim(c);
  auto& f = sim.fluid();
  for (std::size_t i = 0; i < f.size(); ++i) f.vx[i] = kA * std::sin(2.0 * M_PI * f.y[i]);
  sim.initialise();
  return sim;
}

// The wave's amplitude, 2 mean(u sin(2 pi y)), over the exact viscous one at t_end.
double amplitude_over_viscous(Simulation& sim, double t_end) {
  while (sim.time() < t_end) sim.step();
  const auto& f = sim.fluid();
  double a = 0.0;
  for (std::size_t i = 0; i < f.n_owned; ++i) a += f.vx[i] * std::sin(2.0 * M_PI * f.y[i]);
  a *= 2.0 / static_cast<double>(f.n_owned);
  return a / (kA * std::exp(-4.0 * M_PI * M_PI * kNu * sim.time()));
}

// Measured (21 Dec, 50 particles per wavelength, t = 0.5 s): 0.6508 with the sum, 1.0006 with
// the difference. The difference's bound is the viscous term's own error, which Taylor-Green
// puts below 0.5 % at twice this resolution; the sum's lies half way to its measured value.
TEST(PressureTerm, WeakShearUnderPressureDecaysViscouslyOnlyWithTheDifference) {
  Simulation sum = shear_wave("sum");
  Simulation difference = shear_wave("difference");
  EXPECT_LT(amplitude_over_viscous(sum, 0.5), 0.8);
  EXPECT_NEAR(amplitude_over_viscous(difference, 0.5), 1.0, 0.01);
}

}  // namespace
