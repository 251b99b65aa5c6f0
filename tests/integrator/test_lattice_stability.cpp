// A square lattice under a uniform pressure, against the linear theory of
// benchmarks/lattice_stability. Still water at dx = 0.025 m goes unstable from its bottom corners
// with every wall treatment (README, "Walls"): a grid-scale transverse motion, the same at half
// the step. The theory says that the cubic spline's square lattice cannot hold a positive
// pressure at h/dx = 1.25 (a transverse mode near k = (0.77, 0.77) pi/dx grows) and can at
// h/dx = 1.2-1.22. These tests check that the momentum equation (7) does what the theory says:
// a mode seeded at k = (0.75, 0.75) pi/dx grows at its rate at 1.25 and oscillates at its
// frequency at 1.21, and so it does with the quintic spline at 0.9.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include "../test_support.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "integrator/simulation.hpp"

namespace {

using ghostfsi::Simulation;

constexpr int kCells = 24;  // 24 x 24 particles: k = 0.75 pi / dx is 9 whole waves
constexpr double kDx = 1.0 / kCells;
constexpr double kPOverRho = 4.0;  // m^2/s^2: p0 = 4 Pa at rho0 = 1 kg/m^3

// The amplitude of the transverse mode u = A e cos(k.x0), e = (1, -1)/sqrt(2), over time.
class LatticeMode {
 public:
  explicit LatticeMode(double h_over_dx, const char* kernel = "cubic_spline")
      : sim_(ghostfsi::testing::taylor_green_case(
            {fmt::format("fluid.dx={:.17g}", kDx), fmt::format("fluid.h_over_dx={}", h_over_dx),
             fmt::format("fluid.kernel=\"{}\"", kernel), "fluid.nu=1e-9", "fluid.alpha_pi=0",
             "fluid.density_filter_every=0", "fluid.shifting_beta=0", "fluid.rho0=1.0",
             "fluid.c0=10.0", fmt::format("fluid.p0={}", kPOverRho), "time.t_end=100"})) {
    sim_.initialise();
    auto& f = sim_.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      x0_[f.id[i]] = {f.x[i], f.y[i]};
      const double u = kSeed * shape(f.x[i], f.y[i]);
      f.x[i] += u * kE;
      f.y[i] -= u * kE;
      f.vx[i] = f.vy[i] = f.ax[i] = f.ay[i] = f.drho[i] = f.drho_prev[i] = 0.0;
      f.rho[i] = 1.0;
    }
  }

  Simulation& sim() { return sim_; }

  // A(t) / A(0), the displacement projected on the seeded mode.
  [[nodiscard]] double amplitude() const {
    const auto& f = sim_.fluid();
    double a = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto& p = x0_.at(f.id[i]);
      const double ux = std::remainder(f.x[i] - p[0], 1.0);  // periodic unit box
      const double uy = std::remainder(f.y[i] - p[1], 1.0);
      a += (ux - uy) * kE * shape(p[0], p[1]);
    }
    return a * 2.0 / static_cast<double>(f.size()) / kSeed;
  }

 private:
  static constexpr double kE = M_SQRT1_2;
  static constexpr double kSeed = 1e-4 * kDx;  // m: linear to 1e-8
  static double shape(double x, double y) { return std::cos(0.75 * M_PI / kDx * (x + y)); }

  Simulation sim_;
  std::unordered_map<std::int64_t, std::array<double, 2>> x0_;
};

// The rate and frequency are `benchmarks/lattice_stability --kernel cubic_spline --h-over-dx
// "1.21 1.25" --k "0.75 0.75" --p-over-rho 4 --dx 0.041666666666666664`. What the theory leaves
// out is of order (A/dx)^2 = 1e-8, (gamma dt)^2 = 7e-5 and the first half kick, which starts from
// a zero acceleration (0.4 % of A at the end); 2 % covers these with room.
TEST(LatticeStability, SquareLatticeUnderPressureGrowsAtTheTheorysRateAtHOverDx125) {
  const double gamma = 6.4072;  // 1/s
  LatticeMode mode(1.25);
  while (mode.sim().time() < 0.5) mode.sim().step();
  const double t = mode.sim().time();
  const double measured = std::acosh(mode.amplitude()) / t;  // A = A0 cosh(gamma t)
  EXPECT_NEAR(measured, gamma, 0.02 * gamma) << "A(t)/A0 = " << mode.amplitude() << " at " << t;
}

TEST(LatticeStability, SquareLatticeUnderPressureOscillatesAtHOverDx121) {
  const double omega = 4.1817;  // 1/s
  LatticeMode mode(1.21);
  double largest = 0.0;
  while (mode.sim().time() < 0.5) {
    mode.sim().step();
    largest = std::max(largest, std::abs(mode.amplitude()));
  }
  const double t = mode.sim().time();
  EXPECT_LT(largest, 1.02);  // A = A0 cos(omega t): it never grows
  EXPECT_NEAR(mode.amplitude(), std::cos(omega * t), 0.02) << "at " << t;
}

// The quintic spline at h/dx = 0.9 holds the same mode with a stiffness 25 times the cubic's at
// 1.21 (`benchmarks/lattice_stability --kernel quintic_spline --h-over-dx 0.9 --k "0.75 0.75"
// --p-over-rho 4 --dx 0.041666666666666664`), and its M1'_xx is 0.9999 where the cubic's is
// 0.9927: the kernel that has both. The tolerance is the 1.21 test's; (omega dt)^2 = 1.2e-3.
TEST(LatticeStability, QuinticLatticeUnderPressureOscillatesAtHOverDx09) {
  const double omega = 37.6389;  // 1/s
  LatticeMode mode(0.9, "quintic_spline");
  double largest = 0.0;
  while (mode.sim().time() < 0.5) {
    mode.sim().step();
    largest = std::max(largest, std::abs(mode.amplitude()));
  }
  const double t = mode.sim().time();
  EXPECT_LT(largest, 1.02);
  EXPECT_NEAR(mode.amplitude(), std::cos(omega * t), 0.02) << "at " << t;
}

// The lattice's gradient moment against the independent sum of benchmarks/lattice_stability
// (0.992662742176158 at h/dx = 1.21, 1.0010461860190494 at 1.25), to round-off.
TEST(LatticeStability, GradientMomentOfTheSquareLattice) {
  const double dx = 0.1;
  EXPECT_NEAR(
      ghostfsi::kernels::lattice_gradient_moment(ghostfsi::kernels::CubicSpline(1.21 * dx), dx),
      0.992662742176158, 1e-12);
  EXPECT_NEAR(
      ghostfsi::kernels::lattice_gradient_moment(ghostfsi::kernels::CubicSpline(1.25 * dx), dx),
      1.0010461860190494, 1e-12);
}

// Still water at h/dx = 1.21, where the lattice is stable but sums the hydrostatic gradient to
// M1'_xx = 0.9927 of it. Started at rho0 g (H - y), the interior (y = 0.5-1.5 m) sinks at
// (1 - M1') g = 0.0720 m/s^2 plus the density's own p / (rho c^2) g = 0.0150 m/s^2 at its mean
// depth of 1 m (p is rho0 g depth, the weight is rho(y) g). Started at the lattice's
// equilibrium it is at rest: what is left is of order (g h / c^2)^2.
TEST(LatticeStability, HydrostaticStartAtTheLatticesEquilibriumHoldsTheInteriorAtRest) {
  const auto interior_ay = [](bool equilibrium) {
    Simulation sim(ghostfsi::load_case_file(
        std::string(GHOSTFSI_SOURCE_DIR) + "/cases/still_water.toml",
        {"fluid.h_over_dx=1.21",
         fmt::format("fluid.region[0].lattice_equilibrium={}", equilibrium ? "true" : "false")}));
    sim.initialise();
    const auto& f = sim.fluid();
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f.x[i] < 1.0 || f.x[i] > 3.0 || f.y[i] < 0.5 || f.y[i] > 1.5) continue;
      sum += f.ay[i];
      ++n;
    }
    return sum / n;
  };
  const double g = 9.81, m1 = 0.992662742176158;
  const double c2 = 80.0 * 80.0, depth = 1.0;
  // The two corrections multiply to 1e-5 g, which the sum leaves out (measured -0.08688 against
  // -0.08702 m/s^2); with the start at equilibrium 5e-8 m/s^2 is left.
  EXPECT_NEAR(interior_ay(false), -((1.0 - m1) + g * depth / c2) * g, 1e-4 * g);
  EXPECT_LT(std::abs(interior_ay(true)), 1e-6 * g);
}

}  // namespace
