// The particle lattice's fastest modes (kernels/lattice_spectrum.hpp), and the step bounds they
// set (kernels/time_step.hpp): where the time integrator stops keeping a mode stable.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../test_support.hpp"
#include "ghostfsi/kernels/lattice_spectrum.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "integrator/simulation.hpp"

namespace {

using ghostfsi::kernels::CubicSpline;
using ghostfsi::kernels::QuinticSpline;
using ghostfsi::kernels::WendlandC2;

// Long waves see the lattice's moments: |S(k)| / k tends to M1'_xx = -sum V x^2 F (the
// gradient of a linear field, 1 in the continuum), and L(k) / k^2 to the same moment of (9),
// -sum V 2 x^2 r^2 F / (r^2 + eta^2) / 2. Summed directly here, they differ from the Fourier
// sums at k dx = 0.02 by the sine's and cosine's next terms, (k r)^2 / 6 and / 12 at r < 3h:
// about 3e-4 and 2e-4.
template <class K>
void expect_long_waves_give_the_moments(double h_over_dx) {
  const double dx = 1.0, h = h_over_dx * dx, eta2 = 0.01 * h * h, k = 0.02 / dx;
  const K kernel(h);
  double m1 = 0.0, visc = 0.0;
  ghostfsi::kernels::for_each_lattice_neighbour(
      kernel, dx, [&](double x, double, double r, double F) {
        m1 -= dx * dx * x * x * F;
        visc -= dx * dx * x * x * r * r * F / (r * r + eta2);
      });
  for (const double angle : {0.0, 0.3, M_PI / 4}) {
    const double kx = k * std::cos(angle), ky = k * std::sin(angle);
    EXPECT_NEAR(ghostfsi::kernels::lattice_acoustic_rate(kernel, dx, kx, ky) / k, m1, 5e-4)
        << K::name << " at " << angle;
    EXPECT_NEAR(ghostfsi::kernels::lattice_viscous_rate(kernel, dx, eta2, kx, ky) / (k * k), visc,
                5e-4)
        << K::name << " at " << angle;
  }
  // The lattice is not the continuum: its moments are off 1 by its quadrature error, a few
  // per cent at most for these kernels (README, "Walls").
  EXPECT_NEAR(m1, 1.0, 0.03) << K::name;
  EXPECT_NEAR(visc, 1.0, 0.04) << K::name;
}

TEST(LatticeSpectrum, LongWavesGiveTheLatticeMoments) {
  expect_long_waves_give_the_moments<CubicSpline>(1.25);
  expect_long_waves_give_the_moments<CubicSpline>(1.3);
  expect_long_waves_give_the_moments<QuinticSpline>(0.9);
  expect_long_waves_give_the_moments<WendlandC2>(1.3);
}

// The largest rates lie inside the Brillouin zone and scale with 1/h and 1/h^2.
TEST(LatticeSpectrum, FastestModesScaleWithTheSmoothingLength) {
  const auto a = ghostfsi::kernels::lattice_rates(CubicSpline(1.3), 1.0, 0.01 * 1.3 * 1.3);
  const auto b = ghostfsi::kernels::lattice_rates(CubicSpline(0.013), 0.01, 0.01 * 0.013 * 0.013);
  EXPECT_NEAR(b.acoustic * 0.01, a.acoustic, 1e-9 * a.acoustic);
  EXPECT_NEAR(b.viscous * 1e-4, a.viscous, 1e-9 * a.viscous);
  // Faster than the longest waves by far, slower than the zone's edge in the continuum
  // (k = pi / dx along a diagonal: |k| h = 5.8): the kernel smooths the shortest waves.
  EXPECT_GT(a.acoustic * 1.3, 0.5);
  EXPECT_LT(a.acoustic * 1.3, 5.8);
}

// A plane wave of the periodic Taylor-Green box (dx = 0.02 m, 50 x 50 particles, cubic spline
// at h/dx = 1.3, no damping of any kind), run at a fixed step that puts the mode's own rate at
// omega dt or lambda dt: `rate` is the mode's omega or lambda, 1/s. The energy after 40 steps
// over that after 20, when the least damped of the step's eigenmodes has taken over.
double energy_gain(const std::vector<std::string>& keys, double rate_dt,
                   const std::function<double(const ghostfsi::Case&)>& rate,
                   const std::function<void(ghostfsi::sph::FluidState&)>& start) {
  ghostfsi::Case c = ghostfsi::testing::taylor_green_case(keys);
  c.time.dt_fixed = rate_dt / rate(c);  // past the case checks: the test steps beyond them
  ghostfsi::Simulation sim(c);
  sim.initialise();
  auto& f = sim.fluid();
  start(f);
  const auto energy = [&] {
    return ghostfsi::testing::acoustic_energy(f, c.fluid.rho0, c.fluid.c0);
  };
  for (int s = 0; s < 20; ++s) sim.step();
  const double e0 = energy();
  for (int s = 0; s < 20; ++s) sim.step();
  return energy() / e0;
}

const std::vector<std::string> kUndamped = {
    "fluid.dx=0.02",         "fluid.alpha_pi=0", "fluid.density_filter_every=0",
    "fluid.shifting_beta=0", "fluid.p0=0",       "time.t_end=100"};

// The sound wave of 8 x 8 waves in the box (k dx = 1.005 along both axes), next to the
// lattice's fastest (k dx = 0.94): the density predicted with its extrapolated rate keeps it
// stable up to omega dt = 0.755. One step's amplification: 0.955 at 0.72, 1.120 at 0.80;
// measured over the 20 steps, 0.19 and 104 in energy.
TEST(LatticeSpectrum, SoundWaveIsStableBelowTheIntegratorsBoundAndGrowsAbove) {
  const double k = 2.0 * M_PI * 8.0;
  std::vector<std::string> keys = kUndamped;
  keys.emplace_back("fluid.nu=0");
  const auto omega = [&](const ghostfsi::Case& c) {
    return c.fluid.c0 *
           ghostfsi::kernels::lattice_acoustic_rate(CubicSpline(c.fluid.h()), c.fluid.dx, k, k);
  };
  const auto wave = [&](ghostfsi::sph::FluidState& f) {
    for (std::size_t i = 0; i < f.size(); ++i) {
      f.vx[i] = f.vy[i] = f.ax[i] = f.ay[i] = f.drho[i] = f.drho_prev[i] = 0.0;
      f.rho[i] = 1.0 + 1e-6 * std::cos(k * (f.x[i] + f.y[i]));
    }
  };
  const double stable = energy_gain(keys, 0.72, omega, wave);
  const double unstable = energy_gain(keys, 0.80, omega, wave);
  std::printf("sound wave, energy over 20 steps: x %.3g at omega dt = 0.72, x %.3g at 0.80\n",
              stable, unstable);
  EXPECT_LT(stable, 0.5);     // 0.955^40 = 0.16
  EXPECT_GT(unstable, 30.0);  // 1.120^40 = 93
}

// The shear wave that alternates row by row (k = pi / dx across the flow) is divergence-free on
// the lattice, so (9) alone acts on it: the velocity predicted by Euler keeps it stable up to
// lambda dt = 1. One step's amplification: 0.868 at 0.9, 1.135 at 1.1; measured over the 20
// steps, 0.0053 and 161 in energy.
TEST(LatticeSpectrum, ShearWaveIsStableBelowTheIntegratorsBoundAndGrowsAbove) {
  std::vector<std::string> keys = kUndamped;
  keys.emplace_back("fluid.nu=0.5");  // the sound waves stay at omega dt below 0.11
  const auto lambda = [](const ghostfsi::Case& c) {
    const double h = c.fluid.h();
    return c.fluid.nu * ghostfsi::kernels::lattice_viscous_rate(
                            CubicSpline(h), c.fluid.dx, 0.01 * h * h, 0.0, M_PI / c.fluid.dx);
  };
  const auto wave = [](ghostfsi::sph::FluidState& f) {
    for (std::size_t i = 0; i < f.size(); ++i) {
      const long row = std::lround(f.y[i] / 0.02 - 0.5);
      f.vx[i] = 1e-6 * (row % 2 == 0 ? 1.0 : -1.0);
      f.vy[i] = f.ax[i] = f.ay[i] = f.drho[i] = f.drho_prev[i] = 0.0;
      f.rho[i] = 1.0;
    }
  };
  const double stable = energy_gain(keys, 0.9, lambda, wave);
  const double unstable = energy_gain(keys, 1.1, lambda, wave);
  std::printf("shear wave, energy over 20 steps: x %.3g at lambda dt = 0.9, x %.3g at 1.1\n",
              stable, unstable);
  EXPECT_LT(stable, 0.5);     // 0.868^40 = 3.5e-3
  EXPECT_GT(unstable, 30.0);  // 1.135^40 = 158
}

}  // namespace
