// The decomposed time loop (fluid slabs with halo and migration, replicated walls with their
// segment forces summed over the ranks) against the serial solver run on rank 0 in the same
// program, particle by particle (matched by id). Run with mpirun -np 1, 2, 3.
//
// What the decomposition changes is the order of summation: a rank's cell holds its own
// particles first and the halo copies after them, particles that migrated come last in their
// cell, and segment and internal forces are summed rank by rank. One rank is the serial code
// path and must agree bit for bit. On more ranks each pair sum differs by a few ulps, and the
// bounds below are round-off that has grown linearly over the steps (1e-12 relative for a few
// hundred steps, with a measured 4e-16).
//
// The ghost walls used to add something else: the ghost geometry has discrete branches, and on
// the lattice of still water some were met with ties (two equal diagonals, two equal longest
// edges), so an ulp decided how a particle's subarea was cut. The serial solver then departed
// from itself by 1e-4 m/s when only its particles' initial order was changed (measured 18 Dec:
// 1e-15 dx at 0.005 s, then 1.6e-7 dx and 2.9e-5 m/s at 0.0075 s, 1.5e-4 m/s at 0.015 s).
// Since the ties are decided by the geometry (session 22, src/boundary/GHOST_NOTES.md, "Ties")
// it stays within 4e-14 m/s of itself to 0.3 s, and so does the decomposition: still water is
// compared to round-off at 0.005 s and at 0.3 s, the latter beside the serial solver's own
// order sensitivity.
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

// id, x, y, vx, vy, rho of every owned particle, gathered to rank 0 and sorted by id.
constexpr int kFields = 6;
std::vector<double> gathered_state(const sph::FluidState& s, const parallel::Communicator& c) {
  std::vector<double> local, all;
  for (std::size_t i = 0; i < s.n_owned; ++i) {
    for (double v : {static_cast<double>(s.id[i]), s.x[i], s.y[i], s.vx[i], s.vy[i], s.rho[i]})
      local.push_back(v);
  }
  std::vector<int> counts;
  c.gather(local, all, counts);
  std::vector<std::size_t> idx(all.size() / kFields);
  for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  std::sort(idx.begin(), idx.end(),
            [&](std::size_t a, std::size_t b) { return all[a * kFields] < all[b * kFields]; });
  std::vector<double> sorted;
  for (std::size_t k : idx)
    sorted.insert(sorted.end(), all.begin() + k * kFields, all.begin() + (k + 1) * kFields);
  return sorted;
}

struct Differences {
  double position = 0.0;  // max |x_a - x_b| / dx
  double velocity = 0.0;  // max |v_a - v_b| (m/s)
  double v_max = 0.0;     // max |v| of the reference (m/s)
  double density = 0.0;   // max |rho_a - rho_b| / rho0
};

Differences differences(const std::vector<double>& a, const std::vector<double>& b, const Case& c) {
  Differences out;
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size()) return out;
  for (std::size_t k = 0; k < b.size(); k += kFields) {
    EXPECT_EQ(a[k], b[k]) << "particle ids differ";
    out.v_max = std::max(out.v_max, std::hypot(b[k + 3], b[k + 4]));
    out.position = std::max(out.position, std::hypot(a[k + 1] - b[k + 1], a[k + 2] - b[k + 2]));
    out.velocity = std::max(out.velocity, std::hypot(a[k + 3] - b[k + 3], a[k + 4] - b[k + 4]));
    out.density = std::max(out.density, std::abs(a[k + 5] - b[k + 5]));
  }
  out.position /= c.fluid.dx;
  out.density /= c.fluid.rho0;
  return out;
}

void run_to_end(Simulation& sim) {
  sim.initialise();
  while (!sim.finished()) sim.step();
}

Case repo_case(const std::string& file, const std::vector<std::string>& set) {
  return load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/" + file, set);
}

// Runs the case decomposed on all ranks and serially on rank 0: the differences on rank 0
// (zeros elsewhere).
Differences compare_with_serial(const Case& c, const char* label) {
  Simulation dist(c, world());
  run_to_end(dist);
  const auto d = gathered_state(dist.fluid(), world());
  const auto p_dist = dist.momentum();
  const double ke_dist = dist.kinetic_energy();
  const auto steps = dist.steps();
  if (!world().is_root()) return {};
  Simulation ref(c, single());
  run_to_end(ref);
  EXPECT_EQ(steps, ref.steps());
  const Differences out = differences(d, gathered_state(ref.fluid(), single()), c);
  const auto p_ref = ref.momentum();
  std::printf(
      "[np %d] %s: %zu particles, %lld steps; max difference: position %.3g dx, velocity %.3g "
      "m/s (%.3g of max |v|), density %.3g rho0; momentum (%.6g, %.6g) vs (%.6g, %.6g) kg m/s, "
      "kinetic energy %.3g relative\n",
      world().size(), label, d.size() / kFields, static_cast<long long>(steps), out.position,
      out.velocity, out.velocity / out.v_max, out.density, p_dist[0], p_dist[1], p_ref[0], p_ref[1],
      std::abs(ke_dist - ref.kinetic_energy()) / ref.kinetic_energy());
  if (world().size() == 1) {
    EXPECT_EQ(out.position, 0.0);  // one rank: the serial code path
    EXPECT_EQ(out.velocity, 0.0);
    EXPECT_EQ(out.density, 0.0);
  }
  return out;
}

// The serial solver against itself with its particles' initial order reversed: the same
// physics summed in another order, which is all the decomposition changes (rank 0 only).
Differences serial_order_sensitivity(const Case& c) {
  Simulation a(c, single()), b(c, single());
  testing::reverse_particle_order(b);
  run_to_end(a);
  run_to_end(b);
  const Differences self =
      differences(gathered_state(b.fluid(), single()), gathered_state(a.fluid(), single()), c);
  std::printf(
      "serial vs serial in reversed order: position %.3g dx, velocity %.3g m/s (%.3g of max "
      "|v|), density %.3g rho0\n",
      self.position, self.velocity, self.velocity / self.v_max, self.density);
  return self;
}

void expect_round_off(const Differences& d) {
  EXPECT_LE(d.position, 1e-13);
  EXPECT_LE(d.velocity, 1e-12 * d.v_max);
  EXPECT_LE(d.density, 1e-14);
}

TEST(MpiFluid, StillWaterMatchesSerialToRoundOff) {
  const Case c = repo_case("cases/still_water.toml", {"time.t_end=0.005"});
  expect_round_off(compare_with_serial(c, "still water to 0.005 s"));
}

// 769 steps: round-off grows, so the bound is the serial solver's own difference when its
// particles come in reverse order, which must be there (not zero) and be round-off. Measured
// (session 22, np 2): 3.8e-14 dx and 4.8e-14 m/s decomposed, 3.1e-14 dx and 3.9e-14 m/s
// reversed, 3e-12 of the largest speed; with the ties of before it was 1e-4 m/s, 1e-2 of it.
TEST(MpiFluid, StillWaterStaysWithinTheSerialSolversOwnOrderSensitivity) {
  const Case c = repo_case("cases/still_water.toml", {"time.t_end=0.3"});
  const Differences d = compare_with_serial(c, "still water to 0.3 s");
  if (!world().is_root()) return;
  const Differences self = serial_order_sensitivity(c);
  EXPECT_GT(self.velocity, 0.0);                 // the order does change the sums
  EXPECT_LE(self.velocity, 1e-10 * self.v_max);  // and only at round-off: no tie amplifies it
  EXPECT_LE(d.velocity, 5.0 * self.velocity);
  EXPECT_LE(d.position, 5.0 * self.position);
}

TEST(MpiFluid, TaylorGreenWithMigrationMatchesSerialToRoundOff) {
  // No walls, particles at up to 1 m/s: in 0.1 s they travel 5 dx and many cross slab edges
  // (both periodic ones included), with the density filter and the displacement (12) on.
  const Case c = repo_case("cases/taylor_green.toml", {"fluid.dx=0.02", "time.t_end=0.1"});
  const Differences d = compare_with_serial(c, "Taylor-Green 50^2 to 0.1 s");
  if (!world().is_root()) return;
  // The acoustic terms amplify round-off (p = p0 + c0^2 (rho - rho0), c0 = 10 U): the serial
  // solver in reversed order departs from itself by 9.2e-11 dx, 2.6e-11 of max |v| and
  // 1.8e-12 rho0 here; the ranks (2.8e-11, 7.4e-12, 4e-13 at np 2) stay below that.
  const Differences self = serial_order_sensitivity(c);
  EXPECT_LE(d.position, std::min(1e-9, 2.0 * self.position));
  EXPECT_LE(d.velocity, std::min(1e-9, 2.0 * self.velocity / self.v_max) * d.v_max);
  EXPECT_LE(d.density, std::min(1e-10, 2.0 * self.density));
}

TEST(MpiFluid, PoiseuilleMatchesSerialToRoundOff) {
  // Periodic in x: on 2 ranks both neighbours are one rank, on 3 the slabs (3.3 dx) are
  // narrower than two supports, so the halo reaches across whole slabs.
  const Case c = repo_case("cases/poiseuille.toml", {"time.t_end=0.0225"});
  expect_round_off(compare_with_serial(c, "Poiseuille to 0.0225 s"));
}

}  // namespace
}  // namespace ghostfsi
