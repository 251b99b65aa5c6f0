// Time integration: energy of an undamped cantilever, thread-count independence, body force
// and sub-cycling.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "fem/meshers.hpp"
#include "fem/selection.hpp"
#include "fem/structure.hpp"

namespace ghostfsi::fem {
namespace {

StructureSpec cantilever(int nx, int ny,
                         MaterialModel model = MaterialModel::kSaintVenantKirchhoff) {
  StructureSpec spec;
  BodySpec b;
  b.name = "beam";
  b.mesh = rectangle_mesh({0.0, 0.0}, 1.0, 0.1, nx, ny);
  b.material = {model, 1000.0, 1e6, 0.3};
  b.clamped = nodes_in_group(b.mesh, "left");
  spec.bodies.push_back(std::move(b));
  return spec;
}

// Initial velocity v_y = v0 (x/L)^2, close to the first bending mode.
void kick(Structure& s, double v0) {
  std::vector<double> vx(s.num_nodes(), 0.0), vy(s.num_nodes(), 0.0);
  for (int i = 0; i < s.num_nodes(); ++i) vy[i] = v0 * s.x0()[i] * s.x0()[i];
  s.set_velocity(vx, vy);
}

TEST(Dynamics, UndampedCantileverConservesEnergyOverTenPeriods) {
  // 26 000 small steps: one thread, because a barrier per step on a shared, loaded 2-core
  // machine costs more than the 40 elements (thread agreement has its own test).
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  Structure s(cantilever(20, 2));
  kick(s, 0.5);
  const double e0 = s.kinetic_energy() + s.strain_energy();
  const int probe = s.add_point_probe(1.0, 0.05);
  // Count periods by upward zero crossings of the tip velocity sign via displacement.
  const double dt = 2e-3;
  double t = 0.0, drift = 0.0, prev = 0.0;
  int crossings = 0;
  while (crossings < 11 && t < 40.0) {
    s.advance(dt, t);
    t += dt;
    const double e = s.kinetic_energy() + s.strain_energy();
    drift = std::max(drift, std::abs(e - e0) / e0);
    const double uy = s.displacement_at(probe)[1];
    if (prev < 0.0 && uy >= 0.0) ++crossings;
    prev = uy;
  }
  omp_set_num_threads(saved);
  EXPECT_GE(crossings, 10) << "ten whole periods";
  EXPECT_LT(drift, 0.005);
  RecordProperty("energy_drift", std::to_string(drift));
  std::printf("max relative energy drift over %d periods: %.3e (t = %.2f s)\n", crossings - 1,
              drift, t);
}

// Pure bending of a cantilever one element thick, relaxed to its static state by damping.
double pure_bending_tip(bool enhanced) {
  StructureSpec spec;
  spec.damping = 6.4;  // about 2 omega_1: near-critical for the first mode
  BodySpec b;
  b.name = "beam";
  b.mesh = rectangle_mesh({0.0, -0.05}, 1.0, 0.1, 4, 1);
  b.material = {MaterialModel::kLinearElastic, 1000.0, 1e6, 0.3};
  b.clamped = nodes_in_group(b.mesh, "left");
  b.enhanced_strain = enhanced;
  spec.bodies.push_back(std::move(b));
  Structure s(spec);
  const double M = 1.0;  // N m per unit depth; linear traction -> +-M/h on the two end nodes
  for (int k = 0; k < 1500; ++k) {
    std::fill(s.fext_x().begin(), s.fext_x().end(), 0.0);
    s.fext_x()[4] = -M / 0.1;  // bottom right
    s.fext_x()[9] = M / 0.1;   // top right
    s.advance(0.01, 0.01 * k);
  }
  return 0.5 * (s.y()[4] - s.y0()[4] + s.y()[9] - s.y0()[9]);
}

TEST(Dynamics, EnhancedQuadIsExactInPureBendingOneElementThick) {
  // Beam theory, exact for pure bending: v(L) = M L^2 / (2 E' I), E' = E / (1 - nu^2).
  const double EI = 1e6 / (1.0 - 0.09) * 0.1 * 0.1 * 0.1 / 12.0;
  const double exact = -1.0 / (2.0 * EI);  // the couple bends the tip downwards
  const double q1e4 = pure_bending_tip(true), q4 = pure_bending_tip(false);
  EXPECT_NEAR(q1e4, exact, 1e-6 * std::abs(exact));
  // The fully integrated bilinear quad locks: far too stiff (the reason for Q1/E4).
  EXPECT_LT(std::abs(q4), 0.5 * std::abs(exact));
  std::printf("pure bending tip / exact: Q1/E4 %.8f, Q4 %.4f\n", q1e4 / exact, q4 / exact);
}

// A neo-Hookean square spun once about its centre; returns {px, py, L / L0 - 1, W / K}.
std::array<double, 4> spin_one_turn(bool enhanced) {
  StructureSpec spec;
  BodySpec b;
  b.name = "square";
  b.mesh = rectangle_mesh({-0.5, -0.5}, 1.0, 1.0, 4, 4);
  b.material = {MaterialModel::kNeoHookean, 1000.0, 1e5, 0.3};
  b.enhanced_strain = enhanced;
  spec.bodies.push_back(std::move(b));
  Structure s(spec);
  const double omega = 2.0;
  std::vector<double> vx(s.num_nodes()), vy(s.num_nodes());
  for (int i = 0; i < s.num_nodes(); ++i) {
    vx[i] = -omega * s.y0()[i];
    vy[i] = omega * s.x0()[i];
  }
  s.set_velocity(vx, vy);
  auto momenta = [&s]() {
    std::array<double, 3> p{0.0, 0.0, 0.0};
    for (int i = 0; i < s.num_nodes(); ++i) {
      p[0] += s.mass()[i] * s.vx()[i];
      p[1] += s.mass()[i] * s.vy()[i];
      p[2] += s.mass()[i] * (s.x()[i] * s.vy()[i] - s.y()[i] * s.vx()[i]);
    }
    return p;
  };
  const double L0 = momenta()[2];
  s.advance(2 * M_PI / omega, 0.0);
  const auto p = momenta();
  return {p[0], p[1], p[2] / L0 - 1.0, s.strain_energy() / s.kinetic_energy()};
}

TEST(Dynamics, FreeSpinningBodyKeepsMomentumAndAngularMomentum) {
  // Objective internal forces exert no net force or torque, and velocity Verlet conserves
  // both exactly: plain Q4 keeps L to round-off. Q1/E4 condenses its enhanced parameters by
  // one Newton step per time step, which leaves a tiny torque: L drifts by 1.4e-6 per turn.
  const auto q1e4 = spin_one_turn(true), q4 = spin_one_turn(false);
  for (const auto& r : {q1e4, q4}) {
    EXPECT_NEAR(r[0], 0.0, 1e-10);
    EXPECT_NEAR(r[1], 0.0, 1e-10);
    EXPECT_LT(r[3], 0.05);  // centrifugal stretch only
  }
  EXPECT_LT(std::abs(q4[2]), 1e-9);
  EXPECT_LT(std::abs(q1e4[2]), 1e-5);
  std::printf("angular momentum change over one turn: Q1/E4 %.2e, Q4 %.2e\n", q1e4[2], q4[2]);
}

TEST(Dynamics, OneAndTwoThreadsAgreeToRoundOff) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Structure s(cantilever(16, 4, MaterialModel::kNeoHookean));
    s.set_min_parallel_elements(0);  // 64 elements: force the threaded path
    kick(s, 2.0);
    for (int k = 0; k < 50; ++k) s.advance(1e-3, k * 1e-3);
    return std::make_pair(s.x(), s.y());
  };
  const int saved = omp_get_max_threads();
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(saved);
  double diff = 0.0, disp = 0.0;
  for (std::size_t i = 0; i < one.first.size(); ++i) {
    diff = std::max(
        {diff, std::abs(one.first[i] - two.first[i]), std::abs(one.second[i] - two.second[i])});
    disp = std::max(disp, std::abs(one.second[i]));
  }
  EXPECT_LT(diff, 1e-13 * std::max(1.0, disp));
}

TEST(Dynamics, FreeBodyFallsExactlyUnderGravity) {
  // Constant acceleration is integrated exactly by central differences: y = y0 - g t^2 / 2.
  StructureSpec spec = cantilever(4, 2);
  spec.bodies[0].clamped.clear();
  spec.gravity = {0.0, -2.0};
  Structure s(spec);
  const double t_end = 0.05;
  s.advance(t_end, 0.0);
  EXPECT_GT(s.last_substeps(), 1);
  for (int i = 0; i < s.num_nodes(); ++i) {
    EXPECT_NEAR(s.y()[i] - s.y0()[i], -0.5 * 2.0 * t_end * t_end, 1e-12);
    EXPECT_NEAR(s.vy()[i], -2.0 * t_end, 1e-12);
  }
}

// Between begin_step and end_step the nodes carry the acceleration of their predicted
// velocity, which the ghost pressure takes: a free body under gravity and nodal forces
// F_i = m_i b (a uniform load, so it does not deform) has g + b, whatever the sub-step count.
TEST(Dynamics, PredictedAccelerationIsGravityPlusForceOverMass) {
  StructureSpec spec = cantilever(4, 2);
  spec.bodies[0].clamped.clear();
  spec.gravity = {0.0, -2.0};
  Structure s(spec);
  for (int i = 0; i < s.num_nodes(); ++i) s.fext_x()[i] = 0.5 * s.mass()[i];
  const double dt = 2.5 * s.critical_dt() / s.safety();
  s.begin_step(dt, 0.0);
  EXPECT_GT(s.last_substeps(), 1);
  for (int i = 0; i < s.num_nodes(); ++i) {
    EXPECT_NEAR(s.ax()[i], 0.5, 1e-9) << i;
    EXPECT_NEAR(s.ay()[i], -2.0, 1e-9) << i;
  }
  s.end_step();
}

TEST(Dynamics, AdvanceSubCyclesWithCeilOfTheRatio) {
  Structure s(cantilever(10, 2));
  const double dtc = s.critical_dt();
  s.advance(3.5 * dtc, 0.0);
  EXPECT_EQ(s.last_substeps(), 4);
  s.advance(0.5 * dtc, 3.5 * dtc);
  EXPECT_EQ(s.last_substeps(), 1);
  EXPECT_EQ(s.internal_force_passes(), 1 + 5);  // the initial pass, then one per sub-step
}

TEST(Dynamics, CriticalStepMatchesOneDimensionalWaveLimitOnSquares) {
  // Square element side a: dt = a / (c sqrt(2)), the lumped-mass bilinear quad's limit.
  StructureSpec spec = cantilever(10, 1);
  spec.bodies[0].mesh = rectangle_mesh({0.0, 0.0}, 1.0, 0.1, 10, 1);
  spec.safety = 1.0;
  Structure s(spec);
  const Lame l = lame_from_young_poisson(1e6, 0.3);
  const double c = std::sqrt(p_wave_modulus(l) / 1000.0);
  EXPECT_NEAR(s.critical_dt(), 0.1 / (c * std::sqrt(2.0)), 1e-12);
}

TEST(Dynamics, SafetyFactorNearOneIsStable) {
  // The bound is conservative for the enhanced quad too: no growth at 0.98 of it.
  StructureSpec spec = cantilever(20, 4);
  spec.safety = 0.98;
  Structure s(spec);
  kick(s, 0.5);
  const double e0 = s.kinetic_energy() + s.strain_energy();
  for (int k = 0; k < 300; ++k) s.advance(s.critical_dt(), 0.0);
  EXPECT_LT(std::abs(s.kinetic_energy() + s.strain_energy() - e0) / e0, 0.01);
}

TEST(Dynamics, DampingRemovesKineticEnergy) {
  StructureSpec spec = cantilever(10, 2);
  // Near-critical for the first mode (omega_1 ~ 3.2 rad/s); every mode decays at least as
  // fast as exp(-omega_1 t) then.
  spec.damping = 6.4;
  Structure s(spec);
  kick(s, 0.5);
  const double k0 = s.kinetic_energy();
  for (int k = 0; k < 300; ++k) s.advance(0.01, k * 0.01);
  EXPECT_LT(s.kinetic_energy(), 1e-4 * k0);
}

TEST(Dynamics, RigidBodiesBesideDoNotChangeTheDeformableOne) {
  // Same bar, alone and after a large rigid wall in the node numbering: identical motion.
  StructureSpec alone = cantilever(10, 2);
  alone.gravity = {0.0, -9.81};
  StructureSpec scene = alone;
  BodySpec wall;
  wall.name = "wall";
  wall.kind = BodyKind::kRigid;
  wall.mesh = channel_wall_mesh({0.0, -0.5}, {2.5, -0.5}, 0.05, 250, 2);
  scene.bodies.insert(scene.bodies.begin(), wall);
  Structure a(alone), b(scene);
  for (int k = 0; k < 20; ++k) {
    a.advance(1e-3, k * 1e-3);
    b.advance(1e-3, k * 1e-3);
  }
  const int beam = b.body_index("beam");
  for (int i = 0; i < a.num_nodes(); ++i) {
    EXPECT_EQ(a.y()[i], b.y()[b.global_node(beam, i)]);
    EXPECT_EQ(a.x()[i], b.x()[b.global_node(beam, i)]);
  }
  EXPECT_EQ(b.x()[0], b.x0()[0]);  // the wall has not moved
}

TEST(Dynamics, ProbeInterpolatesNodalDisplacement) {
  StructureSpec spec = cantilever(4, 2);
  spec.bodies[0].clamped.clear();
  spec.gravity = {1.0, -3.0};
  Structure s(spec);
  const int p = s.add_point_probe(0.33, 0.07);
  s.advance(0.02, 0.0);
  const auto u = s.displacement_at(p);
  EXPECT_NEAR(u[0], 0.5 * 1.0 * 0.02 * 0.02, 1e-12);
  EXPECT_NEAR(u[1], -0.5 * 3.0 * 0.02 * 0.02, 1e-12);
  EXPECT_THROW(s.add_point_probe(2.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ghostfsi::fem
