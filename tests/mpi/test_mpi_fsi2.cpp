// Coarse Turek-Hron FSI2 (dx = 0.01, 0.02 s with the inflow ramped up in 0.01 s so that
// particles cross both openings) decomposed against the serial solver: inlet and outlet
// buffers, a deformable bar whose internal forces are split by METIS, moving ghost walls whose
// segment forces come from particles on several ranks. Run with mpirun -np 1, 2, 3.
// (dx = 0.02 loses a particle through a wall at 0.05 s in the serial solver already.)
//
// Particles are spawned at the inlet in array order, so their ids differ from the serial
// run's once the ranks' orders differ: the comparison is of what the benchmark measures (the
// bar's tip, the fluid's force on the obstacle) and of the fluid's totals. As in still water,
// the ghost walls' discrete branches turn round-off into jumps (tests/mpi/test_mpi_fluid.cpp),
// so the bound is the serial solver's own difference when its particles' initial order is
// reversed, measured here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "case/case.hpp"
#include "ghostfsi/parallel/communicator.hpp"
#include "integrator/simulation.hpp"
#include "mpi_test_support.hpp"

namespace ghostfsi {
namespace {

using testing::single;
using testing::world;

struct Measures {
  double tip_ux = 0.0, tip_uy = 0.0;  // m, probe A
  double fx = 0.0, fy = 0.0;          // N/m, fluid on every wall segment
  double kinetic_energy = 0.0, momentum_x = 0.0, n_fluid = 0.0;
  double residual = 0.0;
  double mass_in = 0.0, mass_out = 0.0;  // kg/m through the inlet and outlet planes
};

Measures run(const Case& c, const parallel::Communicator& comm, bool reverse = false) {
  Simulation sim(c, comm);
  if (reverse) testing::reverse_particle_order(sim);
  sim.initialise();
  while (!sim.finished()) sim.step();
  Measures m;
  int probe = -1;
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    if (c.probes[k].name == "A") probe = sim.structure_probe(k);
  }
  EXPECT_GE(probe, 0);
  const auto u = sim.structure()->displacement_at(probe);
  m.tip_ux = u[0];
  m.tip_uy = u[1];
  for (double f : sim.segment_force_x()) m.fx += f;  // the same on every rank (summed)
  for (double f : sim.segment_force_y()) m.fy += f;
  m.kinetic_energy = sim.kinetic_energy();
  m.momentum_x = sim.momentum()[0];
  m.n_fluid = comm.sum(static_cast<double>(sim.fluid().n_owned));
  m.residual = sim.momentum_residual_max();
  m.mass_in = comm.sum(sim.open_boundaries().counters().mass_in);
  m.mass_out = comm.sum(sim.open_boundaries().counters().mass_out);
  return m;
}

void print(const char* label, const Measures& m) {
  std::printf(
      "%s: tip (%.9g, %.9g) m, force (%.9g, %.9g) N/m, KE %.9g J/m, px %.9g, %g particles, "
      "momentum residual %.3g, mass in %.6g out %.6g kg/m\n",
      label, m.tip_ux, m.tip_uy, m.fx, m.fy, m.kinetic_energy, m.momentum_x, m.n_fluid, m.residual,
      m.mass_in, m.mass_out);
}

TEST(MpiFsi2, CoarseStartUpMatchesSerialAndConservesMomentumAcrossRanks) {
  const Case c = load_case_file(
      std::string(GHOSTFSI_SOURCE_DIR) + "/cases/turek_hron_fsi2.toml",
      {"fluid.dx=0.01", "time.t_end=0.02", "inlet.ramp_time=0.01", "analysis.flux_t_from=0.0"});
  const Measures d = run(c, world());
  // Every rank's fluid loses what its segments gain: the residual is global and at round-off
  // (serial FSI2 at dx = 0.01: 6.5e-15; the test bound of tests/integrator/test_fsi2.cpp).
  EXPECT_LT(d.residual, 1e-12);
  if (!world().is_root()) return;
  const Measures s = run(c, single());
  const Measures r = run(c, single(), true);
  char label[64];
  std::snprintf(label, sizeof label, "[np %d] decomposed", world().size());
  print(label, d);
  print("serial", s);
  print("serial, reversed order", r);
  EXPECT_EQ(d.n_fluid, s.n_fluid);  // the same particles entered and left
  EXPECT_GT(s.mass_in, 0.0);        // and some did
  EXPECT_EQ(d.mass_in, s.mass_in);  // whole particles of equal mass: exact sums
  EXPECT_EQ(d.mass_out, s.mass_out);
  if (world().size() == 1) {
    EXPECT_EQ(d.tip_uy, s.tip_uy);  // one rank: the serial code path, bit for bit
    EXPECT_EQ(d.fx, s.fx);
    EXPECT_EQ(d.kinetic_energy, s.kinetic_energy);
  }
  auto within = [](double a, double b, double self, double scale, const char* what) {
    // Twice the serial solver's own order sensitivity, and never more than 1e-3 of the scale.
    EXPECT_LE(std::abs(a - b), std::max(2.0 * self, 1e-12 * scale)) << what;
    EXPECT_LE(std::abs(a - b), 1e-3 * scale) << what;
  };
  const double tip = std::hypot(s.tip_ux, s.tip_uy);
  const double force = std::hypot(s.fx, s.fy);
  within(d.tip_uy, s.tip_uy, std::abs(r.tip_uy - s.tip_uy), tip, "tip uy");
  within(d.tip_ux, s.tip_ux, std::abs(r.tip_ux - s.tip_ux), tip, "tip ux");
  within(d.fx, s.fx, std::abs(r.fx - s.fx), force, "force x");
  within(d.fy, s.fy, std::abs(r.fy - s.fy), force, "force y");
  within(d.kinetic_energy, s.kinetic_energy, std::abs(r.kinetic_energy - s.kinetic_energy),
         s.kinetic_energy, "kinetic energy");
}

}  // namespace
}  // namespace ghostfsi

namespace ghostfsi {
namespace {

// The open channel (rigid walls, inlet, outlet) at dx = 0.02 with the inflow ramped to 0.5 m/s in
// 0.05 s: by 0.3 s particles have entered at the inlet (rank 0) and left at the outlet (the
// last rank), so spawning, removal and the flux counters all run across ranks.
TEST(MpiOpenChannel, InflowAndOutflowAcrossRanksMatchSerial) {
  const Case c = load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/open_channel.toml",
                                {"fluid.dx=0.02", "time.t_end=0.3", "inlet.mean_velocity=0.5",
                                 "inlet.ramp_time=0.05", "analysis.flux_t_from=0.0"});
  auto measure = [&](const parallel::Communicator& comm, bool reverse) {
    Simulation sim(c, comm);
    if (reverse) testing::reverse_particle_order(sim);
    sim.initialise();
    while (!sim.finished()) sim.step();
    const auto& oc = sim.open_boundaries().counters();
    double v[6] = {oc.mass_in,
                   oc.mass_out,
                   oc.flux_in_integral,
                   oc.flux_out_integral,
                   static_cast<double>(sim.fluid().n_owned),
                   0.0};
    comm.sum(v, 5);
    v[5] = sim.kinetic_energy();
    std::vector<double> out(v, v + 6);
    out.push_back(sim.momentum_residual_max());
    return out;
  };
  const auto d = measure(world(), false);
  if (!world().is_root()) return;
  const auto s = measure(single(), false);
  const auto r = measure(single(), true);
  for (const auto* v : {&d, &s, &r}) {
    std::printf(
        "%s: mass in %.9g out %.9g kg/m, flux integrals %.9g / %.9g kg/m, %g particles, KE "
        "%.9g J/m, residual %.3g\n",
        v == &d ? "decomposed" : (v == &s ? "serial" : "serial, reversed order"), (*v)[0], (*v)[1],
        (*v)[2], (*v)[3], (*v)[4], (*v)[5], (*v)[6]);
  }
  EXPECT_GT(s[0], 0.0);
  EXPECT_GT(s[1], 0.0);
  // Crossings are whole particles of one mass: the same particles, the same sums.
  EXPECT_EQ(d[0], s[0]);
  EXPECT_EQ(d[1], s[1]);
  EXPECT_EQ(d[4], s[4]);
  // The momentum residual is round-off, decomposed and serial alike (the bound of the serial
  // FSI2 test). Until 18 Dec it was 0.052 here in the serial solver too: at dx = 0.02 a lattice
  // row lies on the walls' line, and the line from such a particle to a neighbour can pass
  // through a wall node, where the line-of-sight cut (boundary/line_of_sight.hpp) was decided by
  // round-off, differently from the two sides of the pair. It is decided on one order of the
  // two points now, and the fluid pass takes each pair once.
  EXPECT_LT(s[6], 1e-12);
  EXPECT_LT(d[6], 1e-12);
  for (int k : {2, 3, 5}) {
    // Sums that carry the run's amplified round-off: the serial solver against itself in
    // reversed order differs by 3.5e-5 relative (outflow integral: a particle's order decides
    // the step at which it enters the slab), the decomposition by as much (3.5e-5 out, 7.6e-7
    // in, at np 3). The bound is 1e-4; the bookkeeping itself is checked exactly above (the
    // same particles crossed), and a particle left out of a slab for the whole run would move
    // an integral by about 1.3e-2 (m vx T / w = 0.4 kg/m x 0.5 m/s x 0.3 s / 0.08 m of 58).
    EXPECT_LE(std::abs(d[k] - s[k]), 1e-4 * std::abs(s[k])) << k;
  }
}

}  // namespace
}  // namespace ghostfsi
