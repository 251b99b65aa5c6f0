// The slabs re-cut by particle count (parallel.rebalance_imbalance) as a slug of fluid drifts
// along a periodic box: particles then move to new ranks, not only to the next one. Against
// the serial solver, particle by particle, as tests/mpi/test_mpi_fluid.cpp (no walls, so only
// summation order differs). Run with mpirun -np 2 and 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "case/case.hpp"
#include "case/reader.hpp"
#include "ghostfsi/parallel/communicator.hpp"
#include "integrator/fluid_decomposition.hpp"
#include "integrator/simulation.hpp"

namespace ghostfsi {
namespace {

const parallel::Communicator& world() {
  return parallel::Communicator::world();
}

// A 0.4 m slug in a 1 m periodic box, its back half at 2 m/s catching up with its front half
// at (1.5, 0.3) m/s: in 0.1 s it moves by about half its length and is sheared on the way.
const char* kSlug = R"(
[case]
name = "slug"
[domain]
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 0.4
periodic_x = true
periodic_y = true
[fluid]
rho0 = 1.0
nu = 0.01
c0 = 20.0
dx = 0.02
density_filter_every = 10
[time]
t_end = 0.1
[[fluid.region]]
shape = "rectangle"
x_min = 0.1
x_max = 0.3
y_min = 0.0
y_max = 0.4
initial = "uniform"
velocity = [2.0, 0.0]
[[fluid.region]]
shape = "rectangle"
x_min = 0.3
x_max = 0.5
y_min = 0.0
y_max = 0.4
initial = "uniform"
velocity = [1.5, 0.3]
[parallel]
rebalance_imbalance = 0.05
)";

// id, x, y, vx, vy, rho by id, on rank 0.
std::vector<double> gathered(const Simulation& sim, const parallel::Communicator& c) {
  std::vector<double> local, all;
  const auto& s = sim.fluid();
  for (std::size_t i = 0; i < s.n_owned; ++i)
    local.insert(local.end(),
                 {static_cast<double>(s.id[i]), s.x[i], s.y[i], s.vx[i], s.vy[i], s.rho[i]});
  std::vector<int> counts;
  c.gather(local, all, counts);
  std::vector<double> out(all.size());
  for (std::size_t k = 0; k < all.size(); k += 6) {
    const auto id = static_cast<std::size_t>(all[k]);
    std::copy(all.begin() + k, all.begin() + k + 6, out.begin() + 6 * id);
  }
  return out;
}

TEST(MpiRebalance, DriftingSlugIsReCutAndMatchesSerial) {
  const Case c = load_case(CaseDocument::from_text(kSlug, "slug.toml"));
  Simulation dist(c, world());
  const double cut0 = dist.decomposition().cuts().size() > 1 ? dist.decomposition().cuts()[1] : 0;
  dist.initialise();
  while (!dist.finished()) dist.step();
  const auto d = gathered(dist, world());
  if (world().size() > 1) {
    EXPECT_GT(dist.decomposition().rebalances(), 0);
    EXPECT_NE(dist.decomposition().cuts()[1], cut0);
  }
  if (!world().is_root()) return;
  Simulation ref(c, parallel::Communicator::single());
  ref.initialise();
  while (!ref.finished()) ref.step();
  const auto r = gathered(ref, parallel::Communicator::single());
  ASSERT_EQ(d.size(), r.size());
  double dxm = 0.0, dvm = 0.0, vmax = 0.0;
  for (std::size_t k = 0; k < r.size(); k += 6) {
    ASSERT_EQ(d[k], r[k]);
    dxm = std::max(dxm, std::hypot(d[k + 1] - r[k + 1], d[k + 2] - r[k + 2]));
    dvm = std::max(dvm, std::hypot(d[k + 3] - r[k + 3], d[k + 4] - r[k + 4]));
    vmax = std::max(vmax, std::hypot(r[k + 3], r[k + 4]));
  }
  std::printf(
      "[np %d] slug: %ld re-cuts (first cut %.4g -> %.4g m); max difference position "
      "%.3g dx, velocity %.3g of max |v|\n",
      world().size(), dist.decomposition().rebalances(), cut0,
      world().size() > 1 ? dist.decomposition().cuts()[1] : 0.0, dxm / c.fluid.dx, dvm / vmax);
  // Round-off grown over the steps (measured 2.8e-14 dx and 7.6e-15 at np 2 and 3, with 16 and
  // 51 re-cuts); 1e-9 is the Taylor-Green bound of test_mpi_fluid.cpp.
  EXPECT_LE(dxm / c.fluid.dx, 1e-9);
  EXPECT_LE(dvm / vmax, 1e-9);
}

// Cuts by cost: 1000 particles along [0, 1) m, ten times dearer below x = 0.2 m (a wall's
// ghosts), as Simulation::slab_cost weighs them. Every slab must then cost the mean to within
// one dear particle; the cut by count would give the first of 2 ranks 1.9 times the second.
TEST(MpiRebalance, CutsByCostGiveEqualCosts) {
  const parallel::Communicator& c = world();
  if (c.size() < 2) GTEST_SKIP() << "needs several ranks";
  const int n = 1000;
  auto weight_at = [](double x) { return x < 0.2 ? 10.0 : 1.0; };
  sph::FluidState s;
  s.resize(n);
  for (int k = 0; k < n; ++k) {
    s.x[k] = (k + 0.5) / n;
    s.y[k] = 0.5;
    s.id[k] = k;
  }
  FluidDecomposition d(c, 0.0, 1.0, false, 0.01);
  d.initialise(s);
  std::vector<double> w(s.n_owned);
  for (std::size_t i = 0; i < s.n_owned; ++i) w[i] = weight_at(s.x[i]);
  ASSERT_TRUE(d.rebalance(s, 0.01, w));
  const auto& cuts = d.cuts();
  std::vector<double> cost(c.size(), 0.0);
  double total = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) / n;
    const int r =
        static_cast<int>(std::upper_bound(cuts.begin() + 1, cuts.end() - 1, x) - cuts.begin()) - 1;
    cost[r] += weight_at(x);
    total += weight_at(x);
  }
  for (int r = 0; r < c.size(); ++r)
    EXPECT_NEAR(cost[r], total / c.size(), 10.0) << "slab " << r << " of " << c.size();
  // Once the particles have moved to their new slabs the ranks are balanced: no second re-cut.
  d.migrate(s);
  w.resize(s.n_owned);
  for (std::size_t i = 0; i < s.n_owned; ++i) w[i] = weight_at(s.x[i]);
  EXPECT_FALSE(d.rebalance(s, 0.01, w));
}

}  // namespace
}  // namespace ghostfsi
