// Conservation and determinism of the fluid step on the periodic Taylor-Green vortex.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "../test_support.hpp"
#include "integrator/simulation.hpp"

namespace {

using ghostfsi::Simulation;

// Pairwise antisymmetric forces: with no body force the total momentum may change only by
// round-off. The bound 1e-12 of sum m|v| leaves room for 1000 steps of sums over 900 particles
// at 1e-16 each (about 1e-16 * sqrt(900) * 1000 = 3e-12 in the worst case; typically far less).
TEST(Conservation, MomentumOverThousandStepsInAPeriodicBox) {
  Simulation sim(ghostfsi::testing::taylor_green_case(
      {"fluid.dx=0.033333333333333333", "fluid.alpha_pi=0.1", "time.t_end=100"}));
  sim.initialise();
  const auto p0 = sim.momentum();
  const double scale = sim.momentum_scale();
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    const auto p = sim.momentum();
    worst = std::max(worst, std::hypot(p[0] - p0[0], p[1] - p0[1]) / scale);
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(sim.steps(), 1000);
}

// Each particle sums its own neighbours in a fixed order, so the thread count cannot change
// a single bit.
TEST(Determinism, OneAndTwoThreadsAgreeBitForBit) {
  ghostfsi::testing::expect_thread_count_invariant([] {
    Simulation sim(ghostfsi::testing::taylor_green_case({"fluid.dx=0.025", "time.t_end=100"}));
    sim.initialise();
    for (int k = 0; k < 200; ++k) sim.step();
    return sim.fluid();
  });
}

// A standing sound wave four particle spacings long, the shortest the kernel resolves well and
// the fastest mode it carries: w dt is about cfl_acoustic. With no viscosity, artificial
// viscosity, density filter or shifting to damp it, its energy must not grow. The predictor
// that took the density's rate of t_n over the whole step amplified it by 1 + (w dt)^4 / 4 per
// step, 2.3e-3 in energy at w dt = 0.26: 7.5 times the energy after the 1000 steps here; the
// extrapolated rate damps it (Simulation::evaluate_rates).
TEST(Conservation, ShortSoundWaveDoesNotGrowWithoutDamping) {
  // rho0 and c0 are set here, not taken from the case file, because the energy below uses them.
  const double rho0 = 1.0, c0 = 10.0, k = 2.0 * M_PI * 12.0;  // 12 waves in 1 m
  Simulation sim(ghostfsi::testing::taylor_green_case(
      {"fluid.dx=0.02", "fluid.nu=1e-9", "fluid.alpha_pi=0", "fluid.density_filter_every=0",
       "fluid.shifting_beta=0", "time.t_end=100", "fluid.rho0=1.0", "fluid.c0=10.0"}));
  sim.initialise();
  auto& f = sim.fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.vx[i] = f.vy[i] = f.ax[i] = f.ay[i] = f.drho[i] = f.drho_prev[i] = 0.0;
    f.rho[i] = rho0 * (1.0 + 1e-4 * std::sin(k * f.x[i]));
  }
  const auto energy = [&] { return ghostfsi::testing::acoustic_energy(f, rho0, c0); };
  for (int s = 0; s < 20; ++s) sim.step();
  const double e0 = energy();
  for (int s = 0; s < 1000; ++s) sim.step();
  EXPECT_LT(energy(), e0);  // measured: 0.44 e0
}

}  // namespace
